// Manifold tracing on the GPU against the CPU tracer: the same edges, points (bit for bit), flags
// and counts for N = 2..7, with and without refinement, in one piece or in many small ones with
// growing tables; through the tracing hook, batch triangulation and the edge budget's pilots
// give the CPU's results too; the edge cap, the stop and the memory cap.
#include <random>
#include <string>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "ompl_infeas/cuda/cuda_error.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/tracer.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "ompl_infeas/tracing/edge_budget.h"
#include "bump_rbf.h"
#include "max_dimension.h"
#include "surface_seed.h"

using namespace ompl_infeas;
using test_support::sameBits;

namespace
{
    // Lambda per dimension: thousands to a few hundred thousand edges for the bump surfaces.
    constexpr double kLambda[] = {0.0, 0.0, 0.002, 0.012, 0.03, 0.06, 0.12, 0.2};

    void requireSameTrace(const tracing::TracedManifold &gpu, const tracing::TracedManifold &cpu)
    {
        CHECK(gpu.dimension == cpu.dimension);
        CHECK(gpu.truncated == cpu.truncated);
        CHECK(gpu.edges == cpu.edges);
        CHECK(sameBits(gpu.points, cpu.points));
        CHECK(gpu.leavesBounds == cpu.leavesBounds);
        CHECK(gpu.statistics.seedsLocated == cpu.statistics.seedsLocated);
        CHECK(gpu.statistics.levels == cpu.statistics.levels);
        CHECK(gpu.statistics.edgesTested == cpu.statistics.edgesTested);
        CHECK(gpu.statistics.functionEvaluations == cpu.statistics.functionEvaluations);
        CHECK(gpu.statistics.edgesBeyondBounds == cpu.statistics.edgesBeyondBounds);
    }

    struct Surface
    {
        manifold::RbfFunction function;
        coxeter::CoxeterTriangulation triangulation;
        tracing::BoundsBox box;
        Eigen::MatrixXd seeds;
    };

    // A fresh lumpy surface of \e svs support vectors, cut by the bounds on the last axis, with
    // a random lattice offset and two seeds (the second a copy: its edges are all duplicates).
    Surface freshSurface(int n, int svs, std::mt19937 &rng)
    {
        manifold::RbfFunction f = test_support::lumpyBump(n, svs, rng);
        std::uniform_real_distribution<double> shift(0.0, 0.01);
        Eigen::VectorXd offset(n);
        for (int i = 0; i < n; ++i)
            offset(i) = shift(rng);
        tracing::BoundsBox box{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n)};
        box.upper(n - 1) = 0.6;
        const Eigen::MatrixXd one = test_support::seedAlongFirstAxis(f, n);
        Eigen::MatrixXd seeds(2, n);
        seeds << one, one;
        return {std::move(f), coxeter::CoxeterTriangulation::coxeter(n, kLambda[n], offset), box, seeds};
    }
}  // namespace

TEST_CASE("the GPU tracer finds the CPU tracer's edges and points, bit for bit", "[cuda][tracer]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    std::mt19937 rng(std::random_device{}());
    for (int n = 2; n <= test_support::maxTestDimension(); ++n)
        for (bool refine : {false, true})
        {
            const Surface s = freshSurface(n, 60, rng);
            tracing::TracingOptions options;
            options.refinePoints = refine;
            options.refineTolerance = 1e-12;
            const tracing::TracedManifold cpu = tracing::traceManifold(s.function, s.triangulation, s.seeds, s.box, options);
            cuda::DeviceTracer gpu(s.function.view());
            const tracing::TracedManifold traced = gpu.trace(s.triangulation, s.seeds, s.box, options);
            INFO("n = " << n << (refine ? ", refined" : "") << ": " << cpu.edges.size() << " edges on the CPU, "
                        << traced.edges.size() << " on the GPU in " << gpu.lastLaunches() << " launches");
            REQUIRE(cpu.edges.size() > 300);
            CHECK(cpu.leavesBounds);
            requireSameTrace(traced, cpu);

            // Pieces of 32 frontier edges (the worst case of each: 2^(n+1) - 4 new edges): many
            // launches, tables that double many times.
            gpu.setPieceCapacity(32 * ((std::size_t{1} << (n + 1)) - 4));
            const tracing::TracedManifold pieces = gpu.trace(s.triangulation, s.seeds, s.box, options);
            CHECK(gpu.lastLaunches() > 20);
            requireSameTrace(pieces, cpu);
        }
}

TEST_CASE("through the tracing hook, batch triangulation and the edge budget run on the GPU with the CPU's results",
          "[cuda][tracer]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    std::mt19937 rng(std::random_device{}());
    for (int n : {3, 5})
    {
        if (n > test_support::maxTestDimension())
            continue;
        const Surface s = freshSurface(n, 200, rng);
        cuda::DeviceTracer gpu(s.function.view());
        std::size_t deviceTraces = 0;
        tracing::TracingOptions onDevice;
        onDevice.traceWith = [&](const coxeter::CoxeterTriangulation &t, const Eigen::MatrixXd &seeds,
                                 const tracing::BoundsBox &box, const tracing::TracingOptions &plain) {
            ++deviceTraces;
            return gpu.trace(t, seeds, box, plain);
        };
        const auto fine = coxeter::CoxeterTriangulation::coxeter(n, kLambda[n] / 3.0, s.triangulation.offset());
        tracing::BatchOptions batch;
        batch.k = 3;
        const tracing::BatchTriangulation cpu = tracing::batchTriangulate(s.function, fine, s.seeds, s.box, {}, batch);
        const tracing::BatchTriangulation traced = tracing::batchTriangulate(s.function, fine, s.seeds, s.box, onDevice, batch);
        CHECK(deviceTraces == 1);
        requireSameTrace(traced.coarse, cpu.coarse);
        CHECK(traced.fine.edges == cpu.fine.edges);
        CHECK(sameBits(traced.fine.points, cpu.fine.points));

        const std::size_t budget = n == 3 ? 20000 : 200000;
        const tracing::EdgeBudgetChoice cpuChoice =
            tracing::lambdaWithinEdgeBudget(s.function, s.seeds, s.box, 0.002, budget, 0.2, Eigen::VectorXd::Constant(n, 0.0031), {});
        deviceTraces = 0;
        const tracing::EdgeBudgetChoice gpuChoice =
            tracing::lambdaWithinEdgeBudget(s.function, s.seeds, s.box, 0.002, budget, 0.2, Eigen::VectorXd::Constant(n, 0.0031), onDevice);
        CHECK(deviceTraces > 0);
        CHECK(gpuChoice.lambda == cpuChoice.lambda);
    }
}

TEST_CASE("the GPU tracer honours the edge cap, the stop and the memory cap", "[cuda][tracer]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    std::mt19937 rng(std::random_device{}());
    const Surface s = freshSurface(4, 60, rng);
    cuda::DeviceTracer gpu(s.function.view());
    const tracing::TracedManifold whole = gpu.trace(s.triangulation, s.seeds, s.box);
    REQUIRE(whole.edges.size() > 1000);

    tracing::TracingOptions capped;
    capped.maxEdges = whole.edges.size() / 3;
    const tracing::TracedManifold cut = gpu.trace(s.triangulation, s.seeds, s.box, capped);
    CHECK(cut.truncated);
    CHECK(cut.edges.size() == capped.maxEdges);

    int polls = 0;
    tracing::TracingOptions stopping;
    stopping.shouldStop = [&polls] { return ++polls > 3; };
    const tracing::TracedManifold stopped = gpu.trace(s.triangulation, s.seeds, s.box, stopping);
    CHECK(stopped.truncated);
    CHECK(stopped.edges.size() < whole.edges.size());

    // A cap below the first table growth: a clear error that names the table, not a crash.
    gpu.setMemoryCap(std::size_t{1} << 20);
    try
    {
        (void)gpu.trace(s.triangulation, s.seeds, s.box);
        FAIL("a 1 MiB cap should not hold this trace's tables");
    }
    catch (const cuda::CudaError &e)
    {
        CHECK(e.outOfMemory());
        CHECK_THAT(std::string(e.what()), Catch::Matchers::ContainsSubstring("DeviceTracer: the table of"));
    }
    // The tracer stays usable.
    gpu.setMemoryCap(0);
    CHECK(gpu.trace(s.triangulation, s.seeds, s.box).edges == whole.edges);

    // Dimensions that disagree are refused by name.
    const auto other = coxeter::CoxeterTriangulation::coxeter(3, 0.1, Eigen::VectorXd::Zero(3));
    CHECK_THROWS_AS(gpu.trace(other, s.seeds, s.box), std::invalid_argument);
}
