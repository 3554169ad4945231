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
        const RobotSphere<Real> &sp = s.spheres[sphere];
        Real reach = sqrt(sp.centre[0] * sp.centre[0] + sp.centre[1] * sp.centre[1] + sp.centre[2] * sp.centre[2]);
        for (int l = sp.link; l >= 0; l = s.links[l].parent)
        {
            const ChainLink<Real> &link = s.links[l];
            Real shift = 0;  // the joint's own translation, for a prismatic joint
            if (link.type != kFixedJoint)
            {
                const Real axisLength = sqrt(link.axis[0] * link.axis[0] + link.axis[1] * link.axis[1] +
                                             link.axis[2] * link.axis[2]);
                if (link.variable >= 0 && link.variable < dimension)
                {
                    speed[link.variable] += link.type == kRevolute ? reach : axisLength;  // axes are unit
                    if (link.type == kPrismatic)
                        shift = travel[link.variable] * axisLength;
                }
                else if (link.type == kPrismatic)
                    shift = fabs(link.fixedValue) * axisLength;
            }
            const Real *t = link.origin.t;
            reach += shift + sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        }
    }
}  // namespace ompl_infeas::scene

#endif
