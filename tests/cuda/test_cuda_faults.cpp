// Faults on the GPU (the hardening issue): an out-of-memory in the middle of batch
// triangulation gives smaller launches and the same surface; a CUDA error mid-solve ends that
// solve clearly (backend cuda) or moves it to the CPU (backend auto), and the next solve works.
// The faults are injected (cuda/fault_injection.h); each test clears them on every way out.
#include <cstdlib>
#include <memory>
#include <string>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_infeas/cuda/cuda_error.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/fault_injection.h"
#include "ompl_infeas/cuda/subdivider.h"
#include "ompl_infeas/cuda/subdivision_geometry.h"
#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/scene/ompl_setup.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "scene_file.h"

using namespace ompl_infeas;
using test_support::sceneFile;
namespace ob = ompl::base;

namespace
{
    struct ClearFaultsOnExit
    {
        ClearFaultsOnExit()
        {
            cuda::testing::clearFaults();
        }
        ~ClearFaultsOnExit()
        {
            cuda::testing::clearFaults();
        }
    };


    // A closed 3-D RBF surface (two bumps inside a negative bias) and a seed on it.
    struct BumpSurface
    {
        manifold::RbfFunction f;
        Eigen::MatrixXd seeds;
    };

    BumpSurface bumpSurface()
    {
        Eigen::MatrixXd sv(2, 3);
        sv << 0.5, 0.5, 0.5, 0.55, 0.45, 0.5;
        Eigen::VectorXd coefficients(2);
        coefficients << 1.0, 0.5;
        BumpSurface s{manifold::RbfFunction(sv, coefficients, 8.0, -0.6), Eigen::MatrixXd(1, 3)};
        double lo = 0.5, hi = 1.0;
        for (int i = 0; i < 80; ++i)
        {
            const double mid = 0.5 * (lo + hi);
            (s.f.value(Eigen::Vector3d(mid, 0.5, 0.5)) > 0.0 ? lo : hi) = mid;
        }
        s.seeds.row(0) = Eigen::RowVector3d(lo, 0.5, 0.5);
        return s;
    }

    // The bump surface's batch triangulation in the unit cube (lambda 0.02, k 3, small batches)
    // with a device subdivider for it: the out-of-memory tests' set-up.
    struct BumpTrace
    {
        BumpSurface surface = bumpSurface();
        coxeter::CoxeterTriangulation fine =
            coxeter::CoxeterTriangulation::coxeter(3, 0.02, Eigen::Vector3d(0.0011, 0.0023, 0.0007));
        tracing::BoundsBox unit{Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3)};
        cuda::DeviceSubdivider gpu{surface.f.view(), cuda::subdivisionGeometry(fine, 3, unit)};
        tracing::BatchOptions options = smallBatches();

        static tracing::BatchOptions smallBatches()
        {
            tracing::BatchOptions o;
            o.k = 3;
            o.batchSize = 64;
            return o;
        }
        tracing::BatchTriangulation trace() const
        {
            return tracing::batchTriangulate(surface.f, fine, surface.seeds, unit, {}, options);
        }
    };

    // The planner on \e name with \e backend, solved for up to \e seconds.
    struct Solve
    {
        ompl::geometric::SimpleSetupPtr setup;
        std::shared_ptr<InfeasibilityPRM> planner;
    };

    Solve planner(const std::string &name, const std::string &backend)
    {
        auto setup = scene::makeSimpleSetup(sceneFile(name));
        auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
        planner->setBackend(backend);
        setup->setPlanner(planner);
        setup->setup();
        return {setup, planner};
    }

    bool verifiesOnTheCpu(const Solve &s, const std::string &name)
    {
        const auto scene = std::make_shared<const scene::Scene>(scene::loadScene(sceneFile(name)));
        const scene::SceneChecker checker(scene);
        return proof::verifyProof(*s.planner->getProof(), [&checker](const double *q) { return !checker.collides(q); })
            .valid;
    }
}  // namespace

TEST_CASE("an out-of-memory in the middle of batch triangulation: smaller launches, the same surface",
          "[cuda][faults]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    const ClearFaultsOnExit guard;
    BumpTrace bump;
    cuda::DeviceSubdivider &gpu = bump.gpu;
    tracing::BatchOptions &options = bump.options;
    int calls = 0, faultAt = -1;
    bool armed = false;
    std::size_t launches = 0;
    options.subdivideBatch = [&](const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                                 tracing::FineCrossingBatch &out) {
        // The first two device allocations of a batch's launch (one of four simplices or more)
        // fail: the subdivider halves its launch twice and goes on.
        if (++calls >= faultAt && faultAt > 0 && !armed && count >= 4)
        {
            cuda::testing::failAllocations(0, 2);
            armed = true;
        }
        gpu.subdivide(bases, orders, count, out);
        launches += gpu.lastLaunches();
    };
    const tracing::BatchTriangulation clean = bump.trace();
    const std::size_t cleanLaunches = launches;
    REQUIRE(calls > 4);
    REQUIRE(clean.fine.edges.size() > 1000);
    CHECK(cuda::testing::faultsFired() == 0);

    faultAt = calls / 2;
    calls = 0;
    launches = 0;
    armed = false;
    const tracing::BatchTriangulation faulted = bump.trace();
    REQUIRE(armed);
    CHECK(cuda::testing::faultsFired() == 2);
    CHECK(launches > cleanLaunches);
    CHECK(faulted.fine.edges == clean.fine.edges);
    CHECK(faulted.fine.points == clean.fine.points);

    // Out of memory whatever the launch's size: a clear error, and the subdivider still works.
    cuda::testing::clearFaults();
    faultAt = 1;
    calls = 0;
    options.subdivideBatch = [&](const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                                 tracing::FineCrossingBatch &out) {
        if (++calls == faultAt)
            cuda::testing::failAllocations(0, 1000000);
        gpu.subdivide(bases, orders, count, out);
    };
    try
    {
        (void)bump.trace();
        FAIL("every allocation failed, yet batch triangulation returned");
    }
    catch (const cuda::CudaError &e)
    {
        CHECK(e.outOfMemory());
        CHECK_THAT(std::string(e.what()), Catch::Matchers::ContainsSubstring("cudaErrorMemoryAllocation"));
    }
    cuda::testing::clearFaults();
    faultAt = -1;
    CHECK(bump.trace().fine.edges == clean.fine.edges);
}

TEST_CASE("an out-of-memory in the closure test: smaller launches, the same surface", "[cuda][faults]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    const ClearFaultsOnExit guard;
    BumpTrace bump;
    cuda::DeviceSubdivider &gpu = bump.gpu;
    tracing::BatchOptions &options = bump.options;
    options.subdivideBatch = [&gpu](const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                                    tracing::FineCrossingBatch &out) { gpu.subdivide(bases, orders, count, out); };
    // The clean run finds a closure call of one launch over four edges or more, and how many
    // allocations its processed set took (all but the launch's last three: edges, bases,
    // orders). The faulted run fails the first two allocations of that launch.
    int calls = 0, chosen = -1;
    std::size_t setAllocations = 0, launches = 0;
    bool faulting = false, oomEverywhere = false;
    options.uncoveredBatch = [&](const coxeter::EdgeKey *edges, std::size_t count, const std::int32_t *pb,
                                 const std::uint8_t *po, std::size_t processed, std::vector<std::int32_t> &bases,
                                 std::vector<std::uint8_t> &orders) {
        ++calls;
        const std::size_t before = cuda::testing::allocationsSeen();
        if (faulting && calls == chosen)
            cuda::testing::failAllocations(setAllocations, 2);
        if (oomEverywhere)
            cuda::testing::failAllocations(0, 1000000);
        gpu.uncovered(edges, count, pb, po, processed, bases, orders);
        launches += gpu.lastLaunches();
        if (!faulting && chosen < 0 && count >= 4 && gpu.lastLaunches() == 1)
        {
            chosen = calls;
            setAllocations = cuda::testing::allocationsSeen() - before - 3;
        }
    };
    const tracing::BatchTriangulation clean = bump.trace();
    REQUIRE(chosen > 0);
    REQUIRE(clean.statistics.closureRounds > 0);
    const std::size_t cleanLaunches = launches;

    cuda::testing::clearFaults();
    faulting = true;
    calls = 0;
    launches = 0;
    const tracing::BatchTriangulation faulted = bump.trace();
    CHECK(cuda::testing::faultsFired() == 2);
    CHECK(launches > cleanLaunches);  // the quarters of the launch that failed
    CHECK(faulted.fine.edges == clean.fine.edges);
    CHECK(faulted.fine.points == clean.fine.points);
    CHECK(faulted.statistics.closureSimplices == clean.statistics.closureSimplices);

    // No room even for the processed set: a clear error, and the subdivider still works.
    cuda::testing::clearFaults();
    faulting = false;
    oomEverywhere = true;
    try
    {
        (void)bump.trace();
        FAIL("every allocation of the closure test failed, yet batch triangulation returned");
    }
    catch (const cuda::CudaError &e)
    {
        CHECK(e.outOfMemory());
    }
    cuda::testing::clearFaults();
    oomEverywhere = false;
    CHECK(bump.trace().fine.edges == clean.fine.edges);
}

TEST_CASE("a CUDA error mid-solve with backend cuda ends the solve with ABORT; the next solve proves",
          "[cuda][faults][planner]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    const ClearFaultsOnExit guard;
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(1);
    const Solve s = planner("point2d_enclosed_goal.yaml", "cuda");
    cuda::testing::failLaunch(5);
    const ob::PlannerStatus failed = s.setup->solve(120.0);
    CHECK(cuda::testing::faultsFired() == 1);
    CHECK(failed == ob::PlannerStatus::ABORT);
    CHECK_THAT(s.planner->getLastDeviceError(), Catch::Matchers::ContainsSubstring("cudaErrorLaunchFailure"));
    CHECK(std::string(s.planner->getStage()) == "idle");
    CHECK_FALSE(s.setup->haveSolutionPath());

    cuda::testing::clearFaults();
    s.setup->getPlanner()->clear();
    CHECK(s.planner->getLastDeviceError().empty());
    REQUIRE(s.setup->solve(120.0) == ob::PlannerStatus::INFEASIBLE);
    CHECK(cuda::testing::launchesSeen() > 0);  // on the GPU again
    CHECK(s.planner->getLastDeviceError().empty());
    CHECK(verifiesOnTheCpu(s, "point2d_enclosed_goal.yaml"));
}

TEST_CASE("a CUDA error mid-solve with backend auto moves the solve to the CPU; the next solve is on the GPU again",
          "[cuda][faults][planner]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    const ClearFaultsOnExit guard;
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(2);
    const Solve s = planner("point2d_enclosed_goal.yaml", "auto");
    cuda::testing::failLaunch(5);
    REQUIRE(s.setup->solve(120.0) == ob::PlannerStatus::INFEASIBLE);
    CHECK(cuda::testing::faultsFired() == 1);
    CHECK_THAT(s.planner->getLastDeviceError(), Catch::Matchers::ContainsSubstring("cudaErrorLaunchFailure"));
    CHECK(verifiesOnTheCpu(s, "point2d_enclosed_goal.yaml"));

    // Every allocation out of memory for the whole solve: the CPU does all of it, the same way.
    s.setup->getPlanner()->clear();
    cuda::testing::clearFaults();
    cuda::testing::failAllocations(0, 1000000000);
    REQUIRE(s.setup->solve(120.0) == ob::PlannerStatus::INFEASIBLE);
    CHECK(cuda::testing::faultsFired() > 0);
    CHECK_THAT(s.planner->getLastDeviceError(), Catch::Matchers::ContainsSubstring("cudaErrorMemoryAllocation"));
    CHECK(verifiesOnTheCpu(s, "point2d_enclosed_goal.yaml"));

    s.setup->getPlanner()->clear();
    cuda::testing::clearFaults();
    REQUIRE(s.setup->solve(120.0) == ob::PlannerStatus::INFEASIBLE);
    CHECK(s.planner->getLastDeviceError().empty());
    CHECK(cuda::testing::launchesSeen() > 0);
    CHECK(cuda::testing::faultsFired() == 0);
}
