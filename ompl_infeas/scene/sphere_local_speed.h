#ifndef OMPL_INFEAS_SCENE_SPHERE_LOCAL_SPEED_H
#define OMPL_INFEAS_SCENE_SPHERE_LOCAL_SPEED_H

/// \file
/// \brief A bound on how far a robot sphere's centre moves from one configuration w, tighter
/// than the configuration-independent one (scene/sphere_speed.h) near w: the centre's actual
/// speeds at w plus a second-order term for how those speeds change along the motion.

#include <cmath>

#include "ompl_infeas/scene/kinematic_chain.h"
#include "ompl_infeas/scene/sphere_speed.h"

namespace ompl_infeas::scene
{
    /// \brief For sphere \e sphere at the configuration whose link poses are \e poses:
    /// first[i] = |d c / d q_i| at that configuration (a revolute joint's part is the centre's
    /// distance from its axis, a prismatic joint's its axis length), and second[i * dimension + j]
    /// (dimension^2 entries) such that, for the straight joint-space motion from w to w + d whose
    /// prismatic joints stay within \e travel,
    ///   |c(w + d) - c(w)| <= sum_i first[i] |d_i| + 1/2 sum_ij second[i * dimension + j] |d_i| |d_j|.
    ///
    /// Why it holds: the centre's speed along the motion is at most sum_i |d_i| times the sum of
    /// the distances from the centre to the axes of the revolute joints that variable i drives
    /// (plus the prismatic axes' lengths). The distance to joint l's axis does not change when l
    /// or a joint above it moves; it changes at most by how far the centre moves in l's frame,
    /// which the joints below l bound by their configuration-independent speeds (the same terms
    /// as sphereSpeedBounds). Integrating t |d| over t in [0, 1] gives the 1/2.
    template <class Real>
    OMPL_INFEAS_HD inline void sphereLocalSpeeds(const SceneView<Real> &s, const RigidTransform<Real> *poses,
                                                 int sphere, const Real *travel, int dimension, Real *first,
                                                 Real *second)
    {
        for (int i = 0; i < dimension; ++i)
        {
            first[i] = 0;
            for (int j = 0; j < dimension; ++j)
                second[i * dimension + j] = 0;
        }
        Real c[3];
        sphereCentre(s, poses, sphere, c);
        // below[j]: the configuration-independent speed bound of variable j over the joints
        // passed so far, all below the current link on the chain (the terms of
        // sphereSpeedBounds). The configuration has at most kMaxLinks variables that move.
        Real below[kMaxLinks];
        for (int j = 0; j < dimension && j < kMaxLinks; ++j)
            below[j] = 0;
        Real reach = sphereOffset(s, sphere);
        for (int l = s.spheres[sphere].link; l >= 0; l = s.links[l].parent)
        {
            const ChainLink<Real> &link = s.links[l];
            const int i = link.variable;
            if (jointIsVariable(link, dimension) && i < kMaxLinks)
            {
                if (link.type == kRevolute)
                {
                    // The world axis through the joint frame's origin (the joint's own rotation
                    // keeps its axis); axes are unit (the loader makes them so).
                    const RigidTransform<Real> &T = poses[l];
                    Real a[3], p[3];
                    worldJointAxis(T, link, a);
                    for (int r = 0; r < 3; ++r)
                        p[r] = c[r] - T.t[r];
                    const Real along = p[0] * a[0] + p[1] * a[1] + p[2] * a[2];
                    const Real x = p[0] - along * a[0], y = p[1] - along * a[1], z = p[2] - along * a[2];
                    first[i] += sqrt(x * x + y * y + z * z);
                    for (int j = 0; j < dimension; ++j)
                        second[i * dimension + j] += below[j];
                    below[i] += reach;
                }
                else
                {
                    first[i] += jointAxisLength(link);
                    below[i] += jointAxisLength(link);
                }
            }
            reach += linkReach(link, travel, dimension);
        }
    }
}  // namespace ompl_infeas::scene

#endif
