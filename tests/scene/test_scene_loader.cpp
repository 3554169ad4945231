// Scene files: the shipped ones load; bad ones fail with the file, field, line and expectation.
#include <string>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "ompl_infeas/scene/scene.h"

using namespace ompl_infeas::scene;
using Catch::Matchers::ContainsSubstring;

namespace
{
    const std::string sceneDir = OMPL_INFEAS_SCENE_DIR;
    const std::string badDir = OMPL_INFEAS_TEST_DATA_DIR "/bad/";

    std::string errorOf(const std::string &file)
    {
        try
        {
            loadScene(badDir + file);
        }
        catch (const SceneError &e)
        {
            return e.what();
        }
        return "(no error)";
    }
}  // namespace

TEST_CASE("the point robot scene loads with its joints, sphere, walls and limits", "[scene]")
{
    const Scene s = loadScene(sceneDir + "/point2d_enclosed_goal.yaml");
    CHECK(s.name == "point2d_enclosed_goal");
    CHECK(s.expect == Expectation::Infeasible);
    REQUIRE(s.dimension() == 2);
    CHECK(s.robot.jointNames == std::vector<std::string>{"x", "y"});
    CHECK(s.robot.lower == std::vector<double>{-1, -1});
    CHECK(s.robot.upper == std::vector<double>{1, 1});
    REQUIRE(s.robot.spheres.size() == 1);
    CHECK(s.robot.spheres[0].radius == 0.05);
    REQUIRE(s.obstacles.size() == 4);
    CHECK(s.obstacleNames[0] == "wall_south");
    CHECK(s.obstacles[0].type == kBox);
    CHECK(s.obstacles[0].size[0] == 0.25);  // half of the 0.5 edge
    CHECK(s.obstacles[0].pose.t[1] == 0.175);
    CHECK(s.start == std::vector<double>{-0.6, -0.6});
    CHECK_FALSE(s.description.empty());
}

TEST_CASE("the example scene of the scene-format issue loads as written", "[scene]")
{
    const Scene s = loadScene(OMPL_INFEAS_TEST_DATA_DIR "/issue_example.yaml");
    CHECK(s.name == "ur5_6dof_bottle");
    REQUIRE(s.dimension() == 5);
    CHECK(s.robot.lower[0] == -3.1416);              // overridden
    CHECK(s.robot.upper[1] == 6.283185307179586);    // from the URDF
    REQUIRE(s.obstacles.size() == 3);
    CHECK(s.obstacles[1].type == kCylinder);
    CHECK(s.obstacles[1].size[0] == 0.04);
    CHECK(s.obstacles[1].size[1] == 0.3);
    CHECK(s.obstacles[2].type == kSphere);
    CHECK(s.obstacles[1].pose.r[0] == 1.0);  // quat (0, 0, 0, 1): identity
    CHECK(s.goal == std::vector<double>{1.2, -0.8, 1.1, -0.3, 0.6});
}

TEST_CASE("robot.attached adds held spheres to a link, after the sphere file's", "[scene]")
{
    // The ball scene is the cup scene's robot and goal with a ball on tool0.
    const Scene cup = loadScene(sceneDir + "/ur5_5dof_cup.yaml");
    const Scene ball = loadScene(sceneDir + "/ur5_5dof_ball.yaml");
    REQUIRE(ball.robot.spheres.size() == cup.robot.spheres.size() + 1);
    const int tool = ball.robot.linkIndex("tool0");
    REQUIRE(tool >= 0);
    const auto &held = ball.robot.spheres.back();  // tool0 is the last link, the ball its last sphere
    CHECK(held.link == tool);
    CHECK(held.radius == 0.1);
    CHECK(held.centre[2] == 0.13);
    for (std::size_t i = 0; i + 1 < ball.robot.spheres.size(); ++i)
        CHECK(ball.robot.spheres[i].radius == cup.robot.spheres[i].radius);
}

TEST_CASE("bad scene files give errors naming file, field, line and expectation", "[scene][errors]")
{
    CHECK_THAT(errorOf("malformed.yaml"), ContainsSubstring("malformed.yaml:") && ContainsSubstring("not valid YAML"));
    CHECK_THAT(errorOf("unknown_obstacle.yaml"),
               ContainsSubstring("unknown_obstacle.yaml:5:") && ContainsSubstring("obstacles[1].type") &&
                   ContainsSubstring("expected box, cylinder or sphere, got 'cone'"));
    CHECK_THAT(errorOf("missing_urdf.yaml"),
               ContainsSubstring("missing_urdf.yaml:2:") && ContainsSubstring("robot.urdf") &&
                   ContainsSubstring("not found"));
    CHECK_THAT(errorOf("mesh_only.yaml"), ContainsSubstring("mesh_only.yaml") && ContainsSubstring("robot.spheres") &&
                                              ContainsSubstring("no collision spheres"));
    CHECK_THAT(errorOf("wrong_length.yaml"), ContainsSubstring("wrong_length.yaml:3:") &&
                                                 ContainsSubstring("'start'") &&
                                                 ContainsSubstring("expected 2 numbers, got 3"));
    CHECK_THAT(errorOf("start_outside_limits.yaml"),
               ContainsSubstring("start_outside_limits.yaml:3:") && ContainsSubstring("start[1]") &&
                   ContainsSubstring("outside its limits"));
    CHECK_THAT(errorOf("unknown_joint.yaml"), ContainsSubstring("unknown_joint.yaml:3:") &&
                                                  ContainsSubstring("robot.active_joints[1]") &&
                                                  ContainsSubstring("no joint named 'elbow'"));
    CHECK_THAT(errorOf("not_a_number.yaml"),
               ContainsSubstring("not_a_number.yaml:3:") && ContainsSubstring("start[1]") &&
                   ContainsSubstring("expected a number, got 'zero'"));
    CHECK_THAT(errorOf("unlisted_joint.yaml"),
               ContainsSubstring("joint 'joint3' is movable but neither in active_joints nor in fixed_joints"));
    CHECK_THAT(errorOf("misspelt_field.yaml"), ContainsSubstring("misspelt_field.yaml:3:") &&
                                                   ContainsSubstring("field 'obstacle': unknown field"));
    CHECK_THAT(errorOf("attached_unknown_link.yaml"), ContainsSubstring("attached_unknown_link.yaml:3:") &&
                                                          ContainsSubstring("robot.attached.gripper") &&
                                                          ContainsSubstring("no link named 'gripper'"));
    CHECK_THAT(errorOf("attached_not_a_map.yaml"), ContainsSubstring("attached_not_a_map.yaml:3:") &&
                                                       ContainsSubstring("robot.attached") &&
                                                       ContainsSubstring("expected a mapping from link name"));
    CHECK_THAT(errorOf("attached_no_radius.yaml"), ContainsSubstring("attached_no_radius.yaml:5:") &&
                                                       ContainsSubstring("robot.attached.body[0]") &&
                                                       ContainsSubstring("radius"));
    CHECK_THAT(errorOf("no_such_scene.yaml"), ContainsSubstring("no_such_scene.yaml: scene file not found"));
}
