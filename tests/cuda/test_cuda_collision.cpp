// The fused collision kernel against the CPU reference (scene::SceneChecker) on fresh random
// configurations of every shipped robot scene, inside and outside the limits, with poisoned
// output buffers and a batch capacity that forces several batches.
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/cuda/collision_checker.h"
#include "ompl_infeas/cuda/cuda_error.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "scene_file.h"

using test_support::sceneFile;

TEST_CASE("the collision kernel gives the CPU checker's verdict for every configuration", "[cuda][collision]")
{
    if (!ompl_infeas::cuda::available())
        SKIP("no usable CUDA device: " << ompl_infeas::cuda::queryDevices().whyNone);
    using namespace ompl_infeas;
    for (const char *name : {"ur5_6dof_cup.yaml", "ur5_5dof_cup.yaml", "lwa4d_6dof_shelf.yaml",
                             "packbot_5dof_crate.yaml", "planar3_post.yaml", "point2d_enclosed_goal.yaml"})
    {
        const auto scene = std::make_shared<const scene::Scene>(scene::loadScene(sceneFile(name)));
        const scene::SceneChecker cpu(scene);
        cuda::DeviceCollisionChecker gpu(*scene);
        const int n = scene->dimension();
        const std::size_t count = 300007;  // not a multiple of the block size
        std::mt19937 rng(std::random_device{}());
        std::vector<double> q(count * n);
        for (std::size_t k = 0; k < count; ++k)
            for (int i = 0; i < n; ++i)
            {
                // 5% of the configurations a little outside the limits.
                const double lo = scene->robot.lower[i], hi = scene->robot.upper[i], w = hi - lo;
                const bool outside = k % 20 == 0 && i == static_cast<int>(k % n);
                q[k * n + i] = std::uniform_real_distribution<double>(outside ? hi : lo, outside ? hi + 0.1 * w : hi)(rng);
            }
        std::vector<std::uint8_t> expected(count), got(count, 7);  // 7: poison, never a verdict
        cpu.checkBatch(q.data(), count, expected.data());
        gpu.checkBatch(q.data(), count, got.data());
        std::size_t mismatches = 0, collisions = 0;
        for (std::size_t k = 0; k < count; ++k)
        {
            mismatches += got[k] != expected[k] ? 1 : 0;
            collisions += expected[k];
        }
        INFO(name << ": " << collisions << " of " << count << " collide");
        CHECK(mismatches == 0);
        CHECK(collisions > 0);
        CHECK(collisions < count);
    }
}

TEST_CASE("the collision kernel splits work into batches without changing a verdict", "[cuda][collision]")
{
    if (!ompl_infeas::cuda::available())
        SKIP("no usable CUDA device: " << ompl_infeas::cuda::queryDevices().whyNone);
    using namespace ompl_infeas;
    const auto scene = std::make_shared<const scene::Scene>(scene::loadScene(sceneFile("ur5_6dof_cup.yaml")));
    const scene::SceneChecker cpu(scene);
    cuda::DeviceCollisionChecker gpu(*scene);
    const int n = scene->dimension();
    // More configurations than one batch holds (4,194,304): several batches and a tail.
    const std::size_t count = (std::size_t{1} << 22) + 4099;
    std::mt19937 rng(11);
    std::vector<double> q(count * n);
    for (std::size_t k = 0; k < count; ++k)
        for (int i = 0; i < n; ++i)
            q[k * n + i] = std::uniform_real_distribution<double>(scene->robot.lower[i], scene->robot.upper[i])(rng);
    std::vector<std::uint8_t> expected(count), got(count, 7);
    cpu.checkBatch(q.data(), count, expected.data());
    gpu.checkBatch(q.data(), count, got.data());
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < count; ++k)
        mismatches += got[k] != expected[k] ? 1 : 0;
    CHECK(mismatches == 0);
    CHECK(gpu.lastKernelMilliseconds() > 0.0);
}

TEST_CASE("without a usable device the collision checker is a clear error, not a crash", "[cuda][collision]")
{
    using namespace ompl_infeas;
    const scene::Scene scene = scene::loadScene(sceneFile("point2d_enclosed_goal.yaml"));
    if (cuda::available())
    {
        CHECK_THROWS_AS(cuda::DeviceCollisionChecker(scene, 1000), cuda::CudaError);
        return;
    }
    CHECK_THROWS_AS(cuda::DeviceCollisionChecker(scene), cuda::CudaError);
}
