#ifndef OMPL_INFEAS_SCENE_SCENE_H
#define OMPL_INFEAS_SCENE_SCENE_H

#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_infeas/scene/kinematic_chain.h"

namespace ompl_infeas::scene
{
    /// \brief A scene, robot or sphere file that cannot be used. The message names the file, the
    /// field (with its line where the YAML parser knows it) and what was expected.
    class SceneError : public std::runtime_error
    {
    public:
        explicit SceneError(const std::string &what) : std::runtime_error(what)
        {
        }
    };

    /// \brief A robot: its kinematic tree, collision spheres and active joints with limits.
    struct Robot
    {
        RigidTransform<double> base{identityTransform<double>()};
        std::vector<ChainLink<double>> links;
        std::vector<std::string> linkNames;
        std::vector<RobotSphere<double>> spheres;  // sorted by link
        /// Active joints, in configuration order, with their limits.
        std::vector<std::string> jointNames;
        std::vector<double> lower;
        std::vector<double> upper;
        /// Pairs of sphere indices checked for self-collision (flattened), none by default.
        std::vector<int> selfPairs;

        int dimension() const
        {
            return static_cast<int>(jointNames.size());
        }

        /// \brief Index of a link by name, or -1.
        int linkIndex(const std::string &name) const;
    };

    /// \brief What a scene file says about its problem.
    enum class Expectation
    {
        Unstated,
        Feasible,
        Infeasible
    };

    /// \brief A motion planning problem: robot, obstacles, start and goal (see docs/scenes.md).
    struct Scene
    {
        std::string file;
        std::string name;
        std::string description;
        Expectation expect{Expectation::Unstated};
        /// \brief For an infeasible scene, the file (relative to this one) of its feasible twin.
        std::string twin;
        Robot robot;
        std::vector<std::string> obstacleNames;
        std::vector<Obstacle<double>> obstacles;
        std::vector<double> start;
        std::vector<double> goal;
        /// \brief How far holding joints (scene/inert_joints.h) may move a sphere centre from where
        /// this scene places it: twice the farthest an inert held joint's sphere lies from its axis.
        /// 0 for a scene as loaded. Certification's margins must cover it (proof/facet_certification.h).
        double heldSphereSlack{0.0};

        int dimension() const
        {
            return robot.dimension();
        }

        /// \brief A view for the shared checking code; valid while this scene lives unchanged.
        SceneView<double> view() const;

        /// \brief True when q is inside the joint limits (closed).
        bool withinLimits(const double *q) const;
    };

    /// \brief Loads a scene YAML file (and the URDF and sphere files it names, relative to it).
    /// Throws SceneError for anything missing or malformed; never crashes on bad input.
    Scene loadScene(const std::string &path);
}  // namespace ompl_infeas::scene

#endif
