// The batch checker, its witnesses and clearance, self-collision, and the OMPL wrappers.
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "ompl_infeas/scene/ompl_setup.h"
#include "ompl_infeas/scene/scene_checker.h"

using namespace ompl_infeas::scene;

namespace
{
    std::shared_ptr<const Scene> load(const std::string &file)
    {
        return std::make_shared<const Scene>(loadScene(file));
    }
}  // namespace

TEST_CASE("witnesses name a colliding pair with a non-positive margin, or the limits", "[scene][checker]")
{
    const auto scene = load(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml");
    const SceneChecker checker(scene);
    CollisionWitness<double> w{};
    const double inWall[2] = {0.4, 0.18};  // the south wall
    REQUIRE(checker.collides(inWall, &w));
    CHECK(w.sphere == 0);
    CHECK(scene->obstacleNames[w.obstacle] == "wall_south");
    CHECK(w.margin <= 0.0);
    CHECK(std::abs(w.margin - (std::abs(0.18 - 0.175) - 0.025 - 0.05)) < 1e-12);  // 0.005 into a 0.025 half-wall
    const double outside[2] = {1.2, 0.0};
    REQUIRE(checker.collides(outside, &w));
    CHECK(w.sphere == SceneChecker::kOutsideLimits);
    CHECK(w.obstacle == SceneChecker::kOutsideLimits);
    CHECK(std::abs(w.margin + 0.2) < 1e-12);
    const double notANumber[2] = {std::nan(""), 0.0};
    CHECK(checker.collides(notANumber));
    const double free[2] = {0.4, 0.4};
    CHECK_FALSE(checker.collides(free));
    // Clearance at the room's centre: 0.2 to the walls' inner faces, minus the radius.
    CHECK(std::abs(checker.clearance(free) - (0.2 - 0.05)) < 1e-12);
}

TEST_CASE("batch checking equals one-by-one checking for any thread count", "[scene][checker]")
{
    const auto scene = load(OMPL_INFEAS_SCENE_DIR "/ur5_6dof_cup.yaml");
    const SceneChecker checker(scene);
    const int n = scene->dimension();
    std::mt19937 rng(3);
    std::vector<double> q(5000 * n);
    for (std::size_t k = 0; k < q.size(); ++k)
        q[k] = std::uniform_real_distribution<double>(-3.3, 3.3)(rng);  // some beyond the limits
    // Some configurations near the goal, inside the cup, to get obstacle collisions too.
    for (int k = 0; k < 1000; ++k)
        for (int i = 0; i < n; ++i)
            q[k * n + i] = scene->goal[i] + std::normal_distribution<double>(0.0, 0.05)(rng);
    std::vector<std::uint8_t> one(5000), three(5000);
    std::vector<CollisionWitness<double>> witnesses(5000);
    checker.checkBatch(q.data(), 5000, one.data(), witnesses.data(), 1);
    checker.checkBatch(q.data(), 5000, three.data(), nullptr, 3);
    CHECK(one == three);
    int obstacleHits = 0, limitHits = 0;
    for (int k = 0; k < 5000; ++k)
    {
        REQUIRE(static_cast<bool>(one[k]) == checker.collides(q.data() + k * n));
        if (!one[k])
            continue;
        CHECK(witnesses[k].margin <= 1e-12);
        obstacleHits += witnesses[k].obstacle >= 0 ? 1 : 0;
        limitHits += witnesses[k].obstacle == SceneChecker::kOutsideLimits ? 1 : 0;
    }
    CHECK(obstacleHits > 10);
    CHECK(limitHits > 10);
}

TEST_CASE("self-collision pairs are checked only where the scene asks for them", "[scene][checker]")
{
    const auto withPairs = load(OMPL_INFEAS_TEST_DATA_DIR "/planar3_self.yaml");
    CHECK(withPairs->robot.selfPairs.size() == 2 * 5 * 3);  // 5 spheres on link1, 3 on link3
    const SceneChecker checker(withPairs);
    // Folded back: joint2 = joint3 = 2.5 puts link3 across link1.
    const double folded[3] = {0.0, 2.5, 2.5};
    CollisionWitness<double> w{};
    REQUIRE(checker.collides(folded, &w));
    CHECK(w.obstacle <= -2);  // the other sphere, as -2 - index
    CHECK(withPairs->robot.spheres[w.sphere].link == withPairs->robot.linkIndex("link1"));
    CHECK(withPairs->robot.spheres[-2 - w.obstacle].link == withPairs->robot.linkIndex("link3"));
    const double straight[3] = {0.0, 0.0, 0.0};
    CHECK_FALSE(checker.collides(straight));
    // The same robot without self_collision: folding is allowed.
    const auto plain = load(OMPL_INFEAS_SCENE_DIR "/planar3_post_far.yaml");
    CHECK(plain->robot.selfPairs.empty());
}

TEST_CASE("makeSimpleSetup gives a bounded space, named joints, start, goal and the checker", "[scene][ompl]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto setup = makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/ur5_5dof_cup.yaml");
    const auto space = setup->getStateSpace()->as<ompl::base::RealVectorStateSpace>();
    REQUIRE(space->getDimension() == 5);
    CHECK(space->getDimensionName(0) == "shoulder_pan_joint");
    CHECK(space->getBounds().low[0] == -3.1416);  // the scene's override of the URDF's 2 pi
    CHECK(space->getBounds().high[4] == 3.1416);
    setup->setup();
    const auto checker = setup->getStateValidityChecker();
    CHECK(checker->isValid(setup->getProblemDefinition()->getStartState(0)));
    ompl::base::ScopedState<> goal(setup->getStateSpace());
    const Scene scene = loadScene(OMPL_INFEAS_SCENE_DIR "/ur5_5dof_cup.yaml");
    for (int i = 0; i < 5; ++i)
        goal[i] = scene.goal[i];
    CHECK(checker->isValid(goal.get()));
    CHECK(checker->clearance(goal.get()) > 0.0);
    CHECK(checker->clearance(goal.get()) < 0.02);  // the hand is 7 mm from the opening wall
    goal[1] += 0.3;  // swing the arm: the wrist hits the cup
    CHECK_FALSE(checker->isValid(goal.get()));
}
