#ifndef OMPL_INFEAS_SCENE_INERT_JOINTS_H
#define OMPL_INFEAS_SCENE_INERT_JOINTS_H

/// \file
/// \brief Active joints that move no collision geometry, and the problem without them.
///
/// A wrist roll whose axis runs through every sphere it carries (a ball held on the tool axis)
/// changes no sphere centre, so whether a configuration collides does not depend on it. Any
/// valid path then stays valid when that joint is dropped from it, and a proof that the other
/// joints' problem is infeasible proves the whole problem infeasible, one dimension lower
/// (docs/soundness.md, "Held joints").

#include <string>
#include <vector>

#include "ompl_infeas/scene/scene.h"

namespace ompl_infeas::scene
{
    /// \brief Farthest a sphere centre may lie from an inert joint's axis (metres): rounding in
    /// the joint origins' composition, far below the certification slack (1e-9).
    constexpr double kInertAxisTolerance = 1e-12;

    /// \brief What holding an active joint would do: whether it moves collision geometry.
    struct JointMotion
    {
        /// Index of the joint in the configuration.
        int joint{-1};
        /// True when no sphere centre depends on the joint's value.
        bool inert{false};
        /// Spheres on links the joint moves.
        int spheresMoved{0};
        /// The largest distance of such a sphere's centre from the joint's axis (revolute).
        double farthestFromAxis{0.0};
        /// Why it is not inert, in words (empty when inert).
        std::string why;
    };

    /// \brief How active joint \e joint moves the robot's spheres. Inert: every sphere on a link
    /// below it is reached through fixed or held joints only, and lies on its axis (revolute)
    /// within \e tolerance; or no sphere lies below it at all.
    JointMotion jointMotion(const Scene &scene, int joint, double tolerance = kInertAxisTolerance);

    /// \brief The indices of the scene's inert active joints, in configuration order.
    std::vector<int> inertJoints(const Scene &scene, double tolerance = kInertAxisTolerance);

    /// \brief The scene with the active joints \e joints (indices, any order) held at their start
    /// values: the same robot, obstacles and limits of the other joints, one dimension less per
    /// joint. Its heldSphereSlack grows by twice the farthest an inert held joint's sphere lies
    /// from its axis; a held joint that is not inert is not covered by it (jointMotion says so).
    /// Throws SceneError for an index out of range or listed twice, or when no active joint
    /// would be left.
    Scene holdJoints(const Scene &scene, const std::vector<int> &joints);

    /// \brief The indices of the active joints named \e names; throws SceneError naming the
    /// first that is not an active joint of the scene.
    std::vector<int> jointIndices(const Scene &scene, const std::vector<std::string> &names);
}  // namespace ompl_infeas::scene

#endif
