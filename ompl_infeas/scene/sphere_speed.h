#ifndef OMPL_INFEAS_SCENE_SPHERE_SPEED_H
#define OMPL_INFEAS_SCENE_SPHERE_SPEED_H

/// \file
/// \brief Configuration-independent bounds on how fast each robot sphere's centre moves per unit
/// of each joint's motion: the Lipschitz constants that let one collision witness cover a whole
/// facet of a proof surface (proof/facet_certification.h, docs/soundness.md).

#include <cmath>

#include "ompl_infeas/scene/kinematic_chain.h"

namespace ompl_infeas::scene
{
    /// \brief The length of a joint's axis (1 for the loader's revolute and prismatic axes).
    template <class Real>
    OMPL_INFEAS_HD inline Real jointAxisLength(const ChainLink<Real> &link)
    {
        return sqrt(link.axis[0] * link.axis[0] + link.axis[1] * link.axis[1] + link.axis[2] * link.axis[2]);
    }

    /// \brief The joint's axis in the world, given its link's pose: the joint's own motion keeps
    /// its axis, so the link pose's rotation carries it out.
    template <class Real>
    OMPL_INFEAS_HD inline void worldJointAxis(const RigidTransform<Real> &pose, const ChainLink<Real> &link, Real *a)
    {
        for (int r = 0; r < 3; ++r)
            a[r] = pose.r[3 * r] * link.axis[0] + pose.r[3 * r + 1] * link.axis[1] + pose.r[3 * r + 2] * link.axis[2];
    }

    /// \brief Does the configuration's variable drive this (non-fixed) joint?
    template <class Real>
    OMPL_INFEAS_HD inline bool jointIsVariable(const ChainLink<Real> &link, int dimension)
    {
        return link.type != kFixedJoint && link.variable >= 0 && link.variable < dimension;
    }

    /// \brief A bound on how much farther a point can be from the parent frame's origin than
    /// from this link's frame origin: the joint origin's offset plus a prismatic joint's
    /// translation (its travel, or its fixed value).
    template <class Real>
    OMPL_INFEAS_HD inline Real linkReach(const ChainLink<Real> &link, const Real *travel, int dimension)
    {
        Real shift = 0;
        if (link.type == kPrismatic)
            shift = (jointIsVariable(link, dimension) ? travel[link.variable] : fabs(link.fixedValue)) *
                    jointAxisLength(link);
        const Real *t = link.origin.t;
        return shift + sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    }

    /// \brief The distance of sphere \e sphere's centre from its link frame's origin.
    template <class Real>
    OMPL_INFEAS_HD inline Real sphereOffset(const SceneView<Real> &s, int sphere)
    {
        const Real *c = s.spheres[sphere].centre;
        return sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    }

    /// \brief speed[i] (i < dimension) = a bound on |d c / d q_i| over all configurations whose
    /// prismatic joints stay within \e travel (travel[i] >= max |q_i|; fixed joints use their
    /// fixed value), where c is the world centre of sphere \e sphere: |c(q) - c(q')| <=
    /// sum_i speed[i] |q_i - q'_i| for any two such configurations.
    ///
    /// Why it holds: a revolute joint turns the sphere about an axis through its link frame's
    /// origin, so the centre moves at most as fast as its distance from that origin; that
    /// distance is at most the sum, down the chain, of the joint origins' offsets, the prismatic
    /// travels and the sphere's own offset (rotations keep lengths). A prismatic joint moves it
    /// at unit speed along its axis. A variable driving several joints adds their bounds.
    template <class Real>
    OMPL_INFEAS_HD inline void sphereSpeedBounds(const SceneView<Real> &s, int sphere, const Real *travel,
                                                 int dimension, Real *speed)
    {
        for (int i = 0; i < dimension; ++i)
            speed[i] = 0;
        Real reach = sphereOffset(s, sphere);
        for (int l = s.spheres[sphere].link; l >= 0; l = s.links[l].parent)
        {
            const ChainLink<Real> &link = s.links[l];
            if (jointIsVariable(link, dimension))
                speed[link.variable] += link.type == kRevolute ? reach : jointAxisLength(link);  // axes are unit
            reach += linkReach(link, travel, dimension);
        }
    }
}  // namespace ompl_infeas::scene

#endif
