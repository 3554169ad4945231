// Batch triangulation's fine stage on the GPU against the CPU's: the same edges and the same
// points, bit for bit, for N = 2..7, in one launch per batch or in many under a small memory cap;
// and the fused check of the crossing points on the device against the CPU checker.
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <random>
#include <vector>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/cuda/collision_checker.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/subdivider.h"
#include "ompl_infeas/cuda/subdivision_geometry.h"
#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "ompl_infeas/scene/scene.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "surface_seed.h"
#include "bump_rbf.h"
#include "max_dimension.h"
#include "random_rbf.h"
#include "scene_file.h"

using namespace ompl_infeas;
using test_support::sceneFile;
using test_support::bump;
using test_support::sameBits;

TEST_CASE("the GPU subdivision finds the CPU's fine edges and points, bit for bit", "[cuda][subdivide]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    std::mt19937 rng(std::random_device{}());
    // lambda and k per dimension keep each surface at thousands to a few hundred thousand edges.
    const double lambdas[] = {0.0, 0.0, 0.004, 0.03, 0.07, 0.12, 0.2, 0.3};
    const int ks[] = {0, 0, 4, 4, 3, 3, 2, 2};
    for (int n = 2; n <= test_support::maxTestDimension(); ++n)
    {
        const manifold::RbfFunction f = bump(n, rng);
        std::uniform_real_distribution<double> shift(0.0, 0.01);
        Eigen::VectorXd offset(n);
        for (int i = 0; i < n; ++i)
            offset(i) = shift(rng);
        const auto fine = coxeter::CoxeterTriangulation::coxeter(n, lambdas[n], offset);
        // The bounds cut the surface on one side, so that the bounds flags are exercised too.
        tracing::BoundsBox box{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n)};
        box.upper(n - 1) = 0.55;
        const Eigen::MatrixXd seeds = test_support::seedAlongFirstAxis(f, n);
        tracing::BatchOptions options;
        options.k = ks[n];
        options.batchSize = 512;
        const tracing::BatchTriangulation cpu = tracing::batchTriangulate(f, fine, seeds, box, {}, options);

        cuda::DeviceSubdivider gpu(f.view(), cuda::subdivisionGeometry(fine, options.k, box));
        std::size_t launches = 0;
        options.subdivideBatch = [&](const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                                     tracing::FineCrossingBatch &out) {
            gpu.subdivide(bases, orders, count, out);
            launches += gpu.lastLaunches();
        };
        // The closure rounds' test on the device too.
        std::size_t closureCalls = 0;
        options.uncoveredBatch = [&](const coxeter::EdgeKey *edges, std::size_t count, const std::int32_t *pb,
                                     const std::uint8_t *po, std::size_t processed, std::vector<std::int32_t> &bases,
                                     std::vector<std::uint8_t> &orders) {
            ++closureCalls;
            gpu.uncovered(edges, count, pb, po, processed, bases, orders);
        };
        const tracing::BatchTriangulation traced = tracing::batchTriangulate(f, fine, seeds, box, {}, options);
        INFO("n = " << n << ": " << cpu.fine.edges.size() << " edges on the CPU, " << traced.fine.edges.size()
                    << " on the GPU, in " << launches << " launches");
        REQUIRE(cpu.fine.edges.size() > 500);
        CHECK(cpu.fine.leavesBounds);
        CHECK(traced.fine.edges == cpu.fine.edges);
        CHECK(sameBits(traced.fine.points, cpu.fine.points));
        CHECK(traced.fine.leavesBounds == cpu.fine.leavesBounds);
        CHECK(traced.fine.statistics.edgesBeyondBounds == cpu.fine.statistics.edgesBeyondBounds);
        CHECK(traced.statistics.coarseSimplices == cpu.statistics.coarseSimplices);
        CHECK(traced.statistics.closureRounds == cpu.statistics.closureRounds);
        CHECK(traced.statistics.closureSimplices == cpu.statistics.closureSimplices);
        CHECK(closureCalls > 0);

        // A cap of a few kilobytes splits every batch into many launches: the same result.
        gpu.setMemoryCap(4096);
        launches = 0;
        const tracing::BatchTriangulation capped = tracing::batchTriangulate(f, fine, seeds, box, {}, options);
        CHECK(launches > traced.statistics.batches);
        CHECK(capped.fine.edges == cpu.fine.edges);
        CHECK(sameBits(capped.fine.points, cpu.fine.points));
    }
}

TEST_CASE("the GPU subdivision rejects inconsistent geometry by name", "[cuda][subdivide]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    std::mt19937 rng(5);
    const manifold::RbfFunction f = bump(3, rng);
    const auto fine = coxeter::CoxeterTriangulation::coxeter(4, 0.1, Eigen::VectorXd::Zero(4));
    const tracing::BoundsBox box{Eigen::VectorXd::Zero(4), Eigen::VectorXd::Ones(4)};
    CHECK_THROWS_AS(cuda::DeviceSubdivider(f.view(), cuda::subdivisionGeometry(fine, 2, box)), std::invalid_argument);
}

TEST_CASE("the fused check on the device gives the CPU checker's verdicts for every crossing point",
          "[cuda][subdivide]")
{
    if (!cuda::available())
        SKIP("no usable CUDA device: " << cuda::queryDevices().whyNone);
    std::mt19937 rng(std::random_device{}());
    for (const char *name : {"planar3_post.yaml", "ur5_5dof_cup.yaml", "lwa4d_6dof_shelf.yaml"})
    {
        const auto scene = std::make_shared<const scene::Scene>(scene::loadScene(sceneFile(name)));
        const scene::SceneChecker cpu(scene);
        const int n = scene->dimension();
        const Eigen::VectorXd lower = Eigen::Map<const Eigen::VectorXd>(scene->robot.lower.data(), n);
        const Eigen::VectorXd width = Eigen::Map<const Eigen::VectorXd>(scene->robot.upper.data(), n) - lower;
        // A surface around the cube's centre, larger than the cube in the last axis' direction so
        // that some points fall outside [0, 1] (the device must say so through the limits).
        const manifold::RbfFunction f = bump(n, rng);
        const double lambdas[] = {0.0, 0.0, 0.004, 0.03, 0.07, 0.12, 0.2, 0.3};
        const auto fine = coxeter::CoxeterTriangulation::coxeter(n, lambdas[n], Eigen::VectorXd::Constant(n, 0.004));
        tracing::BoundsBox box{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n)};
        const Eigen::MatrixXd seeds = test_support::seedAlongFirstAxis(f, n);
        cuda::DeviceSubdivider gpu(f.view(), cuda::subdivisionGeometry(fine, 2, box));
        cuda::DeviceCollisionChecker checker(*scene);
        gpu.checkPointsWith(&checker, lower.data(), width.data());
        tracing::BatchOptions options;
        options.k = 2;
        options.subdivideBatch = [&](const std::int32_t *b, const std::uint8_t *o, std::size_t count,
                                     tracing::FineCrossingBatch &out) { gpu.subdivide(b, o, count, out); };
        std::size_t points = 0, mismatches = 0, colliding = 0, unchecked = 0;
        options.afterBatch = [&](const double *u, std::size_t count, const std::uint8_t *collides) {
            if (collides == nullptr)
            {
                ++unchecked;
                return false;
            }
            std::vector<double> q(count * static_cast<std::size_t>(n));
            for (std::size_t k = 0; k < count; ++k)
                for (int i = 0; i < n; ++i)
                    q[k * n + i] = lower(i) + u[k * n + i] * width(i);
            std::vector<std::uint8_t> expected(count);
            cpu.checkBatch(q.data(), count, expected.data());
            for (std::size_t k = 0; k < count; ++k)
            {
                mismatches += (expected[k] != 0) != (collides[k] != 0) ? 1 : 0;
                colliding += expected[k] != 0 ? 1 : 0;
            }
            points += count;
            return false;
        };
        const tracing::BatchTriangulation traced = tracing::batchTriangulate(f, fine, seeds, box, {}, options);
        INFO(name << ": " << points << " points, " << colliding << " colliding, " << mismatches << " verdicts differ");
        CHECK(unchecked == 0);
        CHECK(points == traced.fine.edges.size());
        CHECK(points > 500);
        CHECK(colliding > 0);
        CHECK(colliding < points);
        CHECK(mismatches == 0);
    }
    // A checker of another dimension is refused by name.
    const auto planar = scene::loadScene(sceneFile("planar3_post.yaml"));
    cuda::DeviceCollisionChecker checker(planar);
    std::mt19937 rng5(5);
    const manifold::RbfFunction f = bump(4, rng5);
    const auto fine = coxeter::CoxeterTriangulation::coxeter(4, 0.1, Eigen::VectorXd::Zero(4));
    const tracing::BoundsBox box{Eigen::VectorXd::Zero(4), Eigen::VectorXd::Ones(4)};
    cuda::DeviceSubdivider gpu(f.view(), cuda::subdivisionGeometry(fine, 2, box));
    const double zeros[4] = {0, 0, 0, 0};
    CHECK_THROWS_AS(gpu.checkPointsWith(&checker, zeros, zeros), std::invalid_argument);
}
