// Forward kinematics of the UR5 model against an independent DH product.
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/scene/scene.h"

using namespace ompl_infeas::scene;

namespace
{
    // Standard DH: T = Rz(q) Tz(d) Tx(a) Rx(alpha), with the UR5's published parameters.
    Eigen::Isometry3d dhForward(const double *q)
    {
        const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
        const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
        const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        for (int i = 0; i < 6; ++i)
            T = T * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(a[i], 0, d[i]) *
                Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
        return T;
    }
}  // namespace

TEST_CASE("UR5 forward kinematics equals the DH product at 1000 random configurations", "[scene][kinematics]")
{
    const Scene scene = loadScene(OMPL_INFEAS_TEST_DATA_DIR "/ur5_free.yaml");
    REQUIRE(scene.dimension() == 6);
    const SceneView<double> view = scene.view();
    const int tool = scene.robot.linkIndex("tool0");
    REQUIRE(tool >= 0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-2 * M_PI, 2 * M_PI);
    double worst = 0.0;
    for (int trial = 0; trial < 1000; ++trial)
    {
        double q[6];
        for (double &v : q)
            v = angle(rng);
        RigidTransform<double> poses[kMaxLinks];
        forwardKinematics(view, q, poses);
        const Eigen::Isometry3d expected = dhForward(q);
        for (int i = 0; i < 3; ++i)
        {
            worst = std::max(worst, std::abs(poses[tool].t[i] - expected.translation()(i)));
            for (int j = 0; j < 3; ++j)
                worst = std::max(worst, std::abs(poses[tool].r[3 * i + j] - expected.linear()(i, j)));
        }
    }
    CHECK(worst <= 1e-9);
}

TEST_CASE("prismatic joints translate and fixed joints hold their value", "[scene][kinematics]")
{
    const Scene scene = loadScene(OMPL_INFEAS_SCENE_DIR "/point2d_open_goal.yaml");
    const SceneView<double> view = scene.view();
    const double q[2] = {0.3, -0.7};
    RigidTransform<double> poses[kMaxLinks];
    forwardKinematics(view, q, poses);
    double centre[3];
    sphereCentre(view, poses, 0, centre);
    CHECK(centre[0] == 0.3);
    CHECK(centre[1] == -0.7);
    CHECK(centre[2] == 0.0);
}
