// The GPU's values of the learned manifold against the CPU's, bit for bit; batch triangulation
// with the GPU's values against the CPU's; and the planner's CUDA backend end to end.
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_infeas/cuda/cuda_error.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/rbf_evaluator.h"
#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/proof/infeasibility_proof.h"
#include "ompl_infeas/scene/ompl_setup.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "random_rbf.h"
#include "scene_file.h"

using namespace ompl_infeas;
using test_support::sceneFile;

namespace
{
    manifold::RbfFunction randomRbf(int n, int count, unsigned seed)
    {
        std::mt19937 rng(seed);
        return test_support::randomRbf(rng, n, count, 0.37);
    }

    bool bitwiseEqual(double a, double b)
    {
        return std::memcmp(&a, &b, sizeof a) == 0;
    }

    struct ValueComparison
    {
        std::size_t mismatches{0}, signs{0};  // values not bit for bit the CPU's; of those, in sign
    };

    /// \brief \e f on the CPU and on \e gpu at \e count random points of [lo, hi]^n.
    ValueComparison compareValues(const manifold::RbfFunction &f, cuda::DeviceRbfEvaluator &gpu, std::size_t count,
                                  double lo, double hi, std::mt19937 &rng)
    {
        const auto n = static_cast<std::size_t>(f.dimension());
        std::uniform_real_distribution<double> u(lo, hi);
        std::vector<double> points(count * n);
        for (double &x : points)
            x = u(rng);
        std::vector<double> expected(count), got(count, std::nan(""));
        f.values(points.data(), count, expected.data());
        gpu.values(points.data(), count, got.data());
        ValueComparison c;
        for (std::size_t k = 0; k < count; ++k)
        {
            c.mismatches += bitwiseEqual(expected[k], got[k]) ? 0 : 1;
            c.signs += (expected[k] > 0.0) != (got[k] > 0.0) ? 1 : 0;
        }
        return c;
    }
}  // namespace

TEST_CASE("the GPU's values of an RBF manifold equal the CPU's bit for bit", "[cuda][rbf]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    for (const int n : {2, 3, 5, 6})
    {
        const manifold::RbfFunction f = randomRbf(n, 700, 11u + n);
        cuda::DeviceRbfEvaluator gpu(f.view());
        CHECK(gpu.dimension() == n);
        std::mt19937 rng(std::random_device{}());
        const ValueComparison c = compareValues(f, gpu, 200003, -0.1, 1.1, rng);
        INFO("n = " << n << ": " << c.mismatches << " values differ, " << c.signs << " in sign");
        CHECK(c.mismatches == 0);
        CHECK(gpu.lastKernelMilliseconds() > 0.0);
    }
}

TEST_CASE("with local patches the GPU's values still equal the CPU's bit for bit", "[cuda][rbf][subdivide][patches]")
{
    // Patches ride in the same arrays after the support vectors (proof/level_patches.h): the
    // device copies must take every row, and the patches' own width and shape. Wendland's bumps
    // are wide here (radius 0.5), so that most points fall inside some of them.
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    const auto shape = GENERATE(manifold::PatchShape::Gaussian, manifold::PatchShape::Wendland);
    const double patchGamma = shape == manifold::PatchShape::Gaussian ? 250.0 : 4.0;
    for (const int n : {2, 5, 6})
    {
        std::mt19937 rng(31u + n);
        std::uniform_real_distribution<double> u(0.0, 1.0), weight(-0.3, 0.3);
        Eigen::MatrixXd centres(40, n);
        Eigen::VectorXd coefficients(40);
        for (Eigen::Index r = 0; r < centres.rows(); ++r)
        {
            for (int i = 0; i < n; ++i)
                centres(r, i) = u(rng);
            coefficients(r) = weight(rng);
        }
        const manifold::RbfFunction f = randomRbf(n, 300, 17u + n).withPatches(centres, coefficients, patchGamma, shape);
        cuda::DeviceRbfEvaluator gpu(f.view());
        const ValueComparison c = compareValues(f, gpu, 100003, 0.0, 1.0, rng);
        INFO("shape " << static_cast<int>(shape) << ", n = " << n << ": " << c.mismatches << " values differ");
        CHECK(c.mismatches == 0);
    }
}

TEST_CASE("batch triangulation with the GPU's values traces the CPU's surface", "[cuda][rbf]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    // A smooth closed RBF surface in 3-D: one positive bump inside a negative bias.
    Eigen::MatrixXd sv(2, 3);
    sv << 0.5, 0.5, 0.5, 0.55, 0.45, 0.5;
    Eigen::VectorXd coefficients(2);
    coefficients << 1.0, 0.5;
    const manifold::RbfFunction f(sv, coefficients, 8.0, -0.6);
    const auto fine = coxeter::CoxeterTriangulation::coxeter(3, 0.02, Eigen::Vector3d(0.0011, 0.0023, 0.0007));
    const tracing::BoundsBox unit{Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3)};
    Eigen::MatrixXd seeds(1, 3);
    // On the surface along x: solve f = 0 by bisection from the centre outwards.
    double lo = 0.5, hi = 1.0;
    for (int i = 0; i < 80; ++i)
    {
        const double mid = 0.5 * (lo + hi);
        (f.value(Eigen::Vector3d(mid, 0.5, 0.5)) > 0.0 ? lo : hi) = mid;
    }
    seeds.row(0) = Eigen::RowVector3d(lo, 0.5, 0.5);
    tracing::BatchOptions options;
    options.k = 3;
    options.batchSize = 64;
    const tracing::BatchTriangulation cpu = tracing::batchTriangulate(f, fine, seeds, unit, {}, options);
    cuda::DeviceRbfEvaluator gpu(f.view());
    std::size_t calls = 0;
    options.evaluateValues = [&](const double *points, std::size_t count, double *values) {
        ++calls;
        gpu.values(points, count, values);
    };
    const tracing::BatchTriangulation traced = tracing::batchTriangulate(f, fine, seeds, unit, {}, options);
    REQUIRE(cpu.fine.edges.size() > 1000);
    CHECK(calls > 0);
    CHECK(traced.fine.edges == cpu.fine.edges);
    CHECK(traced.fine.points == cpu.fine.points);
}

namespace
{
    // The planner with the CUDA backend proves \e name infeasible within \e seconds, and the
    // proof verifies against the scene's CPU checker.
    void proveOnDevice(const std::string &name, double seconds, const std::vector<std::string> &settings)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(1);
        auto setup = scene::makeSimpleSetup(sceneFile(name));
        auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
        planner->setBackend("cuda");
        for (std::size_t i = 0; i + 1 < settings.size(); i += 2)
            REQUIRE(planner->params().setParam(settings[i], settings[i + 1]));
        setup->setPlanner(planner);
        REQUIRE(setup->solve(seconds) == ompl::base::PlannerStatus::INFEASIBLE);
        const auto proof = planner->getProof();
        REQUIRE(proof);
        const auto scene = std::make_shared<const scene::Scene>(scene::loadScene(sceneFile(name)));
        const scene::SceneChecker checker(scene);
        const proof::ProofVerdict verdict =
            proof::verifyProof(*proof, [&checker](const double *q) { return !checker.collides(q); });
        for (const std::string &reason : verdict.reasons)
            UNSCOPED_INFO(reason);
        CHECK(verdict.valid);
    }
}  // namespace

TEST_CASE("the planner's CUDA backend proves the point robot's enclosed goal", "[cuda][rbf][planner]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    proveOnDevice("point2d_enclosed_goal.yaml", 120.0, {});
}

// The end-to-end case: a 5-DoF scene proven infeasible with the GPU's fine stage and
// check (H100, 2026-12-13: 28-64 s with these settings), and the proof verifies on the CPU.
TEST_CASE("the planner's CUDA backend proves the UR5 5-DoF ball scene", "[cuda][planner][5dof]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    proveOnDevice("ur5_5dof_ball.yaml", 300.0, {"inner_samples", "500"});
}
