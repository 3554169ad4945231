#ifndef OMPL_INFEAS_SCENE_KINEMATIC_CHAIN_H
#define OMPL_INFEAS_SCENE_KINEMATIC_CHAIN_H

/// \file
/// \brief A robot as a flat, device-friendly kinematic tree with collision spheres, and the
/// per-configuration forward kinematics and collision test shared by both backends.

#include "ompl_infeas/scene/primitives.h"

namespace ompl_infeas::scene
{
    enum JointType : int
    {
        kFixedJoint = 0,
        kRevolute = 1,
        kPrismatic = 2
    };

    /// \brief Largest number of links a robot may have (per-configuration pose arrays are fixed).
    constexpr int kMaxLinks = 64;

    /// \brief One link and the joint that moves it, in topological order (parents first).
    template <class Real>
    struct ChainLink
    {
        /// Index of the parent link, or -1 for the robot's base frame.
        int parent;
        int type;
        /// Index into the configuration vector, or -1 when the joint is held at fixedValue.
        int variable;
        Real fixedValue;
        /// Parent link frame to joint frame (the URDF joint origin).
        RigidTransform<Real> origin;
        /// Unit joint axis in the joint frame.
        Real axis[3];
    };

    /// \brief A collision sphere fixed to a link (centre in the link frame; -1 = base frame).
    template <class Real>
    struct RobotSphere
    {
        int link;
        Real centre[3];
        Real radius;
    };

    /// \brief Views of a robot and its world, valid while their owners live.
    template <class Real>
    struct SceneView
    {
        RigidTransform<Real> base;
        const ChainLink<Real> *links;
        int linkCount;
        const RobotSphere<Real> *spheres;  // sorted by link
        int sphereCount;
        const Obstacle<Real> *obstacles;
        int obstacleCount;
        /// Pairs of sphere indices checked against each other (self-collision), 2 per pair.
        const int *selfPairs;
        int selfPairCount;
    };

    /// \brief The motion of a movable link's joint at joint value \a value, in the frame after its origin.
    template <class Real>
    OMPL_INFEAS_HD inline RigidTransform<Real> jointDisplacement(const ChainLink<Real> &link, Real value)
    {
        return link.type == kRevolute ? axisRotation(link.axis, value) : axisTranslation(link.axis, value);
    }

    /// \brief The pose of every link for configuration q.
    template <class Real>
    OMPL_INFEAS_HD inline void forwardKinematics(const SceneView<Real> &s, const Real *q, RigidTransform<Real> *poses)
    {
        for (int l = 0; l < s.linkCount; ++l)
        {
            const ChainLink<Real> &link = s.links[l];
            const RigidTransform<Real> &parent = link.parent < 0 ? s.base : poses[link.parent];
            RigidTransform<Real> joint = compose(parent, link.origin);
            if (link.type != kFixedJoint)
            {
                const Real value = link.variable < 0 ? link.fixedValue : q[link.variable];
                joint = compose(joint, jointDisplacement(link, value));
            }
            poses[l] = joint;
        }
    }

    /// \brief World centre of sphere k given the link poses.
    template <class Real>
    OMPL_INFEAS_HD inline void sphereCentre(const SceneView<Real> &s, const RigidTransform<Real> *poses, int k,
                                            Real *centre)
    {
        const RobotSphere<Real> &sp = s.spheres[k];
        transformPoint(sp.link < 0 ? s.base : poses[sp.link], sp.centre, centre);
    }

    /// \brief Which sphere and obstacle (or, for self-collision, which other sphere as
    /// -2 - index) decided a collision, and the margin of that pair.
    template <class Real>
    struct CollisionWitness
    {
        int sphere;
        int obstacle;
        Real margin;
    };

    /// \brief Does configuration q collide? Stops at the first colliding pair and, when
    /// \e witness is given, records it with its margin (sphereMargin; <= 0 up to rounding).
    template <class Real>
    OMPL_INFEAS_HD inline bool configurationCollides(const SceneView<Real> &s, const Real *q,
                                                     CollisionWitness<Real> *witness = nullptr)
    {
        RigidTransform<Real> poses[kMaxLinks];
        forwardKinematics(s, q, poses);
        Real centres[3];
        for (int k = 0; k < s.sphereCount; ++k)
        {
            sphereCentre(s, poses, k, centres);
            for (int o = 0; o < s.obstacleCount; ++o)
                if (sphereCollides(s.obstacles[o], centres, s.spheres[k].radius))
                {
                    if (witness != nullptr)
                        *witness = {k, o, sphereMargin(s.obstacles[o], centres, s.spheres[k].radius)};
                    return true;
                }
        }
        for (int p = 0; p < s.selfPairCount; ++p)
        {
            const int a = s.selfPairs[2 * p], b = s.selfPairs[2 * p + 1];
            Real ca[3], cb[3];
            sphereCentre(s, poses, a, ca);
            sphereCentre(s, poses, b, cb);
            const Real d2 = (ca[0] - cb[0]) * (ca[0] - cb[0]) + (ca[1] - cb[1]) * (ca[1] - cb[1]) +
                            (ca[2] - cb[2]) * (ca[2] - cb[2]);
            const Real reach = s.spheres[a].radius + s.spheres[b].radius;
            if (d2 <= reach * reach)
            {
                if (witness != nullptr)
                    *witness = {a, -2 - b, sqrt(d2) - reach};
                return true;
            }
        }
        return false;
    }
}  // namespace ompl_infeas::scene

#endif
