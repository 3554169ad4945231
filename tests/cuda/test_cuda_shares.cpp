// Several devices' shares of batch triangulation (the `devices` parameter) give one device's
// result: tested here with two and three shares on one GPU, which runs the whole multi-device
// path (one subdivider per share, each called from its own host thread, the joined answers)
// on a machine with a single card.
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "ompl_infeas/cuda/collision_checker.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/subdivision_geometry.h"
#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/planner/device_subdivision.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/scene/ompl_setup.h"
#include "ompl_infeas/scene/scene.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "bump_rbf.h"
#include "max_dimension.h"
#include "surface_seed.h"
#include "scene_file.h"

using namespace ompl_infeas;
using test_support::sceneFile;
using test_support::bump;
using test_support::sameBits;

namespace
{
    struct SharedRun
    {
        tracing::BatchTriangulation traced;
        std::vector<std::uint8_t> verdicts;  // the fused check's, in the order the points came
        std::size_t uncheckedBatches{0};
    };

    // Batch triangulation of \e f with the fine stage over \e devices (one share per entry) and
    // the fused check through \e checker.
    SharedRun runShares(const manifold::RbfFunction &f, const coxeter::CoxeterTriangulation &fine,
                        const tracing::BoundsBox &box, const Eigen::MatrixXd &seeds, int k,
                        const std::vector<int> &devices, cuda::DeviceCollisionChecker &checker,
                        const Eigen::VectorXd &lower, const Eigen::VectorXd &width, std::size_t cap)
    {
        SharedRun run;
        const std::vector<cuda::DeviceCollisionChecker *> checkers(devices.size(), &checker);
        detail::DeviceSubdivision subdivision(f.view(), cuda::subdivisionGeometry(fine, k, box), devices, checkers,
                                              lower.data(), width.data(), cap);
        REQUIRE(subdivision.shares() == devices.size());
        tracing::BatchOptions options;
        options.k = k;
        subdivision.attach(options, 512);
        CHECK(options.batchSize == 512 * devices.size());
        options.afterBatch = [&run](const double *, std::size_t count, const std::uint8_t *collides) {
            if (collides == nullptr)
                ++run.uncheckedBatches;
            else
                run.verdicts.insert(run.verdicts.end(), collides, collides + count);
            return false;
        };
        run.traced = tracing::batchTriangulate(f, fine, seeds, box, {}, options);
        return run;
    }
}  // namespace

TEST_CASE("two and three shares on one GPU give one share's edges, points and fused verdicts",
          "[cuda][subdivide][shares]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    std::mt19937 rng(std::random_device{}());
    const double lambdas[] = {0.0, 0.0, 0.004, 0.03, 0.07, 0.12, 0.2, 0.3};
    for (const char *name : {"planar3_post.yaml", "ur5_5dof_cup.yaml", "lwa4d_6dof_shelf.yaml"})
    {
        const auto scene = scene::loadScene(sceneFile(name));
        const int n = scene.dimension();
        if (n > test_support::maxTestDimension())
            continue;  // OMPL_INFEAS_TEST_MAX_DIM (the sanitizer runs) stops the sweep early
        const Eigen::VectorXd lower = Eigen::Map<const Eigen::VectorXd>(scene.robot.lower.data(), n);
        const Eigen::VectorXd width = Eigen::Map<const Eigen::VectorXd>(scene.robot.upper.data(), n) - lower;
        const manifold::RbfFunction f = bump(n, rng);
        const auto fine = coxeter::CoxeterTriangulation::coxeter(n, lambdas[n], Eigen::VectorXd::Constant(n, 0.003));
        tracing::BoundsBox box{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n)};
        box.upper(n - 1) = 0.6;  // the bounds cut the surface: their flags are joined too
        const Eigen::MatrixXd seeds = test_support::seedAlongFirstAxis(f, n);
        cuda::DeviceCollisionChecker checker(scene, 0);
        const SharedRun one = runShares(f, fine, box, seeds, 2, {0}, checker, lower, width, 0);
        INFO(name << ": " << one.traced.fine.edges.size() << " edges, " << one.traced.statistics.closureRounds
                  << " closure rounds");
        REQUIRE(one.traced.fine.edges.size() > 500);
        CHECK(one.traced.statistics.closureRounds > 0);
        CHECK(one.uncheckedBatches == 0);
        CHECK(one.verdicts.size() == one.traced.fine.edges.size());
        // Two shares, three shares, and two under a cap of a few kilobytes (many launches each).
        for (const auto &[devices, cap] : std::vector<std::pair<std::vector<int>, std::size_t>>{
                 {{0, 0}, 0}, {{0, 0, 0}, 0}, {{0, 0}, 4096}})
        {
            const SharedRun split = runShares(f, fine, box, seeds, 2, devices, checker, lower, width, cap);
            INFO(devices.size() << " shares, cap " << cap);
            CHECK(split.traced.fine.edges == one.traced.fine.edges);
            CHECK(sameBits(split.traced.fine.points, one.traced.fine.points));
            CHECK(split.traced.fine.leavesBounds == one.traced.fine.leavesBounds);
            CHECK(split.traced.fine.statistics.edgesBeyondBounds == one.traced.fine.statistics.edgesBeyondBounds);
            CHECK(split.traced.statistics.coarseSimplices == one.traced.statistics.coarseSimplices);
            CHECK(split.traced.statistics.closureSimplices == one.traced.statistics.closureSimplices);
            CHECK(split.verdicts == one.verdicts);
            CHECK(split.uncheckedBatches == 0);
        }
    }
}

TEST_CASE("the planner proves with its batch triangulation split over two shares of one GPU",
          "[cuda][planner][shares]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    auto setup = scene::makeSimpleSetup(sceneFile("point2d_enclosed_goal.yaml"));
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    REQUIRE(planner->params().setParam("backend", "cuda"));
    REQUIRE(planner->params().setParam("devices", "0,0"));
    setup->setPlanner(planner);
    REQUIRE(setup->solve(120.0) == ompl::base::PlannerStatus::INFEASIBLE);
    CHECK(planner->getLastDeviceError().empty());
    REQUIRE(planner->getProof());
}

TEST_CASE("a devices list naming a device the host lacks is an error at setup", "[cuda][planner][shares]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    const int usable = static_cast<int>(cuda::queryDevices().devices.size());
    auto setup = scene::makeSimpleSetup(sceneFile("point2d_enclosed_goal.yaml"));
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    REQUIRE(planner->params().setParam("devices", "0," + std::to_string(usable)));
    setup->setPlanner(planner);
    try
    {
        setup->setup();
        FAIL("setup accepted device " << usable << " of " << usable);
    }
    catch (const ompl::Exception &e)
    {
        CHECK(std::string(e.what()).find("device " + std::to_string(usable) + " does not exist") != std::string::npos);
    }
}
