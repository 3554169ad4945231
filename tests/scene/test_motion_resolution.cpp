#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/scene/motion_resolution.h"
#include "ompl_infeas/scene/ompl_setup.h"

using namespace ompl_infeas::scene;

namespace
{
    // Largest sphere-centre displacement between q and q + step * direction.
    double largestMove(const Scene &scene, const std::vector<double> &q, const std::vector<double> &dq)
    {
        const SceneView<double> view = scene.view();
        RigidTransform<double> a[kMaxLinks], b[kMaxLinks];
        std::vector<double> q2(q);
        for (std::size_t i = 0; i < q.size(); ++i)
            q2[i] += dq[i];
        forwardKinematics(view, q.data(), a);
        forwardKinematics(view, q2.data(), b);
        double worst = 0.0;
        for (int k = 0; k < view.sphereCount; ++k)
        {
            double ca[3], cb[3];
            sphereCentre(view, a, k, ca);
            sphereCentre(view, b, k, cb);
            worst = std::max(worst, std::hypot(ca[0] - cb[0], ca[1] - cb[1], ca[2] - cb[2]));
        }
        return worst;
    }
}  // namespace

TEST_CASE("the sphere speed bound holds for random motions of every shipped robot", "[scene]")
{
    for (const char *name : {"ur5_6dof_cup", "ur5_5dof_cup", "lwa4d_6dof_shelf", "packbot_5dof_crate", "planar3_post",
                             "point2d_enclosed_goal"})
    {
        const Scene scene = loadScene(std::string(OMPL_INFEAS_SCENE_DIR "/") + name + ".yaml");
        const double bound = sphereSpeedBound(scene.robot);
        INFO(name << ": bound " << bound);
        REQUIRE(bound > 0.0);
        std::mt19937 rng(7);
        double tightest = 0.0;
        for (int trial = 0; trial < 2000; ++trial)
        {
            std::vector<double> q(scene.dimension()), dq(scene.dimension());
            double norm = 0.0;
            for (int i = 0; i < scene.dimension(); ++i)
            {
                q[i] = std::uniform_real_distribution<double>(scene.robot.lower[i], scene.robot.upper[i])(rng);
                dq[i] = std::normal_distribution<double>()(rng);
                norm += dq[i] * dq[i];
            }
            const double step = 1e-4;
            for (double &d : dq)
                d *= step / std::sqrt(norm);
            const double speed = largestMove(scene, q, dq) / step;
            CHECK(speed <= bound * (1.0 + 1e-6));
            tightest = std::max(tightest, speed / bound);
        }
        // Not vacuous: some motion reaches a fair share of the bound.
        CHECK(tightest > 0.3);
    }
}

TEST_CASE("scene setups check motions finely enough that no sphere moves half its radius per step", "[scene]")
{
    auto setup = makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/ur5_5dof_cup.yaml");
    const Scene scene = loadScene(OMPL_INFEAS_SCENE_DIR "/ur5_5dof_cup.yaml");
    const auto si = setup->getSpaceInformation();
    const double step = si->getStateValidityCheckingResolution() * si->getMaximumExtent();
    double smallest = 1e9;
    for (const auto &s : scene.robot.spheres)
        smallest = std::min(smallest, s.radius);
    CHECK(step * sphereSpeedBound(scene.robot) <= 0.5 * smallest * (1.0 + 1e-9));
    // OMPL's default (1% of the extent, 0.14 rad here) would move the hand about 0.1 m per step.
    CHECK(step < 0.01 * si->getMaximumExtent());
}
