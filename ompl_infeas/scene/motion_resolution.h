#ifndef OMPL_INFEAS_SCENE_MOTION_RESOLUTION_H
#define OMPL_INFEAS_SCENE_MOTION_RESOLUTION_H

#include "ompl_infeas/scene/scene.h"

namespace ompl_infeas::scene
{
    /// \brief An upper bound on how far any robot sphere centre moves, in metres, per unit of
    /// Euclidean joint-space distance (the norm OMPL's RealVectorStateSpace uses), from the
    /// kinematic chain alone: a revolute ancestor joint moves a centre at most by its distance
    /// to the joint's origin, bounded by the lengths of the links in between; a prismatic joint
    /// by one; Cauchy-Schwarz combines the joints.
    double sphereSpeedBound(const Robot &robot);

    /// \brief The joint-space step for checking motions of a scene: no sphere centre moves more
    /// than half the smallest sphere radius between two checked states, so that consecutive
    /// spheres overlap and a motion cannot step over a thin wall unseen (OMPL's default step,
    /// 1% of the space's extent, moved the UR5's hand 0.1 m).
    double motionCheckStep(const Scene &scene);
}  // namespace ompl_infeas::scene

#endif
