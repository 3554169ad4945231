// Inert joints (scene/inert_joints.h): which joints move no collision geometry, and that holding
// them changes no collision verdict, the property the held-joint proofs rest on.
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/scene/inert_joints.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "temporary_file.h"

using namespace ompl_infeas;
using Catch::Matchers::ContainsSubstring;

namespace
{
    scene::Scene shipped(const std::string &name)
    {
        return scene::loadScene(std::string(OMPL_INFEAS_SCENE_DIR "/") + name + ".yaml");
    }

    std::vector<std::string> inertNames(const scene::Scene &s)
    {
        std::vector<std::string> names;
        for (const int j : scene::inertJoints(s))
            names.push_back(s.robot.jointNames[j]);
        return names;
    }
}  // namespace

TEST_CASE("the shipped scenes' inert joints: the last roll where everything it carries is on its axis",
          "[scene][inert_joints]")
{
    // The ball and hand scenes carry spheres on the tool axis only; a key's two balls lie 0.12
    // off it, and every other joint has a moving joint below it or off-axis spheres.
    const std::map<std::string, std::vector<std::string>> expected = {
        {"ur5_6dof_ball", {"wrist_3_joint"}},     {"ur5_6dof_cup", {"wrist_3_joint"}},
        {"packbot_5dof_ball", {"wrist_roll_joint"}}, {"packbot_5dof_crate", {"wrist_roll_joint"}},
        {"lwa4d_6dof_ball", {"arm_7_joint"}},     {"lwa4d_6dof_shelf", {"arm_7_joint"}},
        {"ur5_6dof_key", {}},                     {"packbot_5dof_key", {}},
        {"lwa4d_6dof_key", {}},                   {"ur5_5dof_ball", {}},
        {"ur5_5dof_cup", {}},                     {"planar3_post", {}},
        {"point2d_enclosed_goal", {}}};
    for (const auto &[name, joints] : expected)
    {
        INFO(name);
        CHECK(inertNames(shipped(name)) == joints);
    }
}

TEST_CASE("a joint is not inert when it carries a sphere off its axis, translates one, or has a joint below",
          "[scene][inert_joints]")
{
    const scene::Scene key = shipped("ur5_6dof_key");
    const scene::JointMotion roll = scene::jointMotion(key, 5);
    CHECK_FALSE(roll.inert);
    CHECK(roll.spheresMoved == 4);
    CHECK(roll.farthestFromAxis > 0.11);
    CHECK_THAT(roll.why, ContainsSubstring("from its axis"));
    const scene::JointMotion wrist2 = scene::jointMotion(shipped("ur5_6dof_ball"), 4);
    CHECK_FALSE(wrist2.inert);
    CHECK_THAT(wrist2.why, ContainsSubstring("another active joint"));
    const scene::JointMotion y = scene::jointMotion(shipped("point2d_enclosed_goal"), 1);
    CHECK_FALSE(y.inert);
    CHECK_THAT(y.why, ContainsSubstring("translates"));
    CHECK_THAT(scene::jointMotion(shipped("point2d_enclosed_goal"), 0).why, ContainsSubstring("another active joint"));
    // An attached sphere 0.03 off the roll axis of the test robot: no longer inert.
    const scene::Scene offset = scene::loadScene(OMPL_INFEAS_TEST_DATA_DIR "/point2d_roll_offset.yaml");
    CHECK(scene::inertJoints(offset).empty());
    CHECK(scene::inertJoints(scene::loadScene(OMPL_INFEAS_TEST_DATA_DIR "/point2d_roll_enclosed.yaml")) ==
          std::vector<int>{2});
}

TEST_CASE("holding inert joints changes no collision verdict and no sphere centre", "[scene][inert_joints]")
{
    for (const std::string name : {"ur5_6dof_ball", "packbot_5dof_crate", "lwa4d_6dof_shelf", "ur5_6dof_cup"})
    {
        INFO(name);
        const auto full = std::make_shared<const scene::Scene>(shipped(name));
        const std::vector<int> inert = scene::inertJoints(*full);
        REQUIRE(inert.size() == 1);
        const auto held = std::make_shared<const scene::Scene>(scene::holdJoints(*full, inert));
        REQUIRE(held->dimension() == full->dimension() - 1);
        CHECK(held->robot.jointNames.size() == static_cast<std::size_t>(held->dimension()));
        const scene::SceneChecker fullChecker(full), heldChecker(held);
        const scene::SceneView<double> fv = full->view(), hv = held->view();
        std::mt19937 rng(7);
        int collisions = 0;
        for (int trial = 0; trial < 4000; ++trial)
        {
            std::vector<double> q(full->dimension()), reduced;
            // Half uniform, half near the goal, inside the enclosure, where most configurations collide.
            for (int i = 0; i < full->dimension(); ++i)
                q[i] = trial % 2 == 0
                           ? std::uniform_real_distribution<double>(full->robot.lower[i], full->robot.upper[i])(rng)
                           : full->goal[i] + std::uniform_real_distribution<double>(-0.15, 0.15)(rng);
            for (int i = 0; i < full->dimension(); ++i)
                if (i != inert[0])
                    reduced.push_back(q[i]);
            const bool collides = fullChecker.collides(q.data());
            collisions += collides ? 1 : 0;
            REQUIRE(collides == heldChecker.collides(reduced.data()));
            scene::RigidTransform<double> pf[scene::kMaxLinks], ph[scene::kMaxLinks];
            scene::forwardKinematics(fv, q.data(), pf);
            scene::forwardKinematics(hv, reduced.data(), ph);
            for (int k = 0; k < fv.sphereCount; ++k)
            {
                double a[3], b[3];
                scene::sphereCentre(fv, pf, k, a);
                scene::sphereCentre(hv, ph, k, b);
                for (int c = 0; c < 3; ++c)
                    REQUIRE(std::abs(a[c] - b[c]) <= 1e-12);
            }
        }
        CHECK(collisions > 400);  // the verdicts compared include collisions, not only free space
        CHECK(collisions < 3600);
    }
}

TEST_CASE("holding joints: start and goal lose the held coordinates; bad requests are named", "[scene][inert_joints]")
{
    const scene::Scene s = scene::loadScene(OMPL_INFEAS_TEST_DATA_DIR "/point2d_roll_enclosed.yaml");
    const scene::Scene held = scene::holdJoints(s, {2});
    CHECK(held.robot.jointNames == std::vector<std::string>{"x", "y"});
    CHECK(held.start == std::vector<double>{-0.6, -0.6});
    CHECK(held.goal == std::vector<double>{0.4, 0.4});
    // Holding the roll may move its spheres by up to twice their distance from its axis, and the
    // certification model of the held scene carries that, as verify's does: spheres moved 4e-13
    // off the axis, inside the inert tolerance.
    scene::Scene nearly = s;
    int rollLink = -1;
    for (std::size_t l = 0; l < nearly.robot.links.size(); ++l)
        if (nearly.robot.links[l].variable == 2)
            rollLink = static_cast<int>(l);
    REQUIRE(rollLink >= 0);
    const double *axis = nearly.robot.links[rollLink].axis;
    const double e[3] = {std::abs(axis[0]) < 0.9 ? 1.0 : 0.0, std::abs(axis[0]) < 0.9 ? 0.0 : 1.0, 0.0};
    const double along = e[0] * axis[0] + e[1] * axis[1] + e[2] * axis[2];
    int moved = 0;
    for (scene::RobotSphere<double> &sphere : nearly.robot.spheres)
        if (sphere.link == rollLink)
        {
            for (int c = 0; c < 3; ++c)
                sphere.centre[c] += 4e-13 * (e[c] - along * axis[c]);
            ++moved;
        }
    REQUIRE(moved > 0);
    const scene::JointMotion roll = scene::jointMotion(nearly, 2);
    REQUIRE(roll.inert);
    CHECK(roll.farthestFromAxis > 3e-13);
    CHECK(s.heldSphereSlack == 0.0);
    const scene::Scene nearlyHeld = scene::holdJoints(nearly, {2});
    CHECK(nearlyHeld.heldSphereSlack == 2.0 * roll.farthestFromAxis);
    CHECK(proof::certificationModel(nearlyHeld).sphereSlack == nearlyHeld.heldSphereSlack);
    const scene::Scene offset = scene::loadScene(OMPL_INFEAS_TEST_DATA_DIR "/point2d_roll_offset.yaml");
    CHECK(scene::holdJoints(offset, {2}).heldSphereSlack == 0.0);  // not inert: not covered, proofScene says so
    CHECK_THROWS_WITH(scene::holdJoints(s, {3}), ContainsSubstring("joint index 3 to hold is not in [0, 3)"));
    CHECK_THROWS_WITH(scene::holdJoints(s, {2, 2}), ContainsSubstring("'roll' is held twice"));
    CHECK_THROWS_WITH(scene::holdJoints(s, {0, 1, 2}), ContainsSubstring("leaves no problem"));
    CHECK(scene::jointIndices(s, {"roll", "x"}) == std::vector<int>{2, 0});
    CHECK_THROWS_WITH(scene::jointIndices(s, {"yaw"}), ContainsSubstring("'yaw' is not an active joint"));
}

TEST_CASE("a proof's held joints round-trip through its file; bad names are refused", "[scene][inert_joints][proof]")
{
    proof::InfeasibilityProof p = proof::loadProof(OMPL_INFEAS_TEST_DATA_DIR "/point2d_enclosed_goal.proof");
    CHECK(p.heldJoints.empty());
    p.heldJoints = {"roll", "yaw"};
    const std::string file = test_support::temporaryFile("held_joints.proof");
    proof::saveProof(p, file);
    CHECK(proof::loadProof(file).heldJoints == p.heldJoints);
    // A name the header cannot hold is refused before anything is written.
    const std::string never = test_support::temporaryFile("held_joints_never.proof");
    std::remove(never.c_str());
    p.heldJoints = {"two words"};
    CHECK_THROWS_WITH(proof::saveProof(p, never), ContainsSubstring("cannot be written"));
    CHECK_FALSE(std::ifstream(never).good());
    // An empty name in a file is refused by name.
    std::string bytes;
    {
        std::ifstream in(file, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::string line = "held_joints roll,yaw\n";
    REQUIRE(bytes.find(line) != std::string::npos);
    bytes.replace(bytes.find(line), line.size(), "held_joints roll,,yaw\n");
    std::ofstream(file + ".bad", std::ios::binary) << bytes;
    CHECK_THROWS_WITH(proof::loadProof(file + ".bad"), ContainsSubstring("header field 'held_joints'"));
}
