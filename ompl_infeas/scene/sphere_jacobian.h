#ifndef OMPL_INFEAS_SCENE_SPHERE_JACOBIAN_H
#define OMPL_INFEAS_SCENE_SPHERE_JACOBIAN_H

/// \file
/// \brief A robot sphere's centre to first order about one configuration w, with a bound on the
/// second-order rest: |c(w + d) - c(w) - J(w) d| <= 1/2 sum_ij K_ij |d_i| |d_j|. Facet
/// certification (proof/facet_certification.h) moves the sphere by J d instead of bounding its
/// motion by a speed times the distance, which keeps the motion's direction: a facet that slides
/// the sphere along an obstacle's face then costs only the rest, which shrinks with the square
/// of the piece's size rather than linearly.

#include "ompl_infeas/scene/kinematic_chain.h"
#include "ompl_infeas/scene/sphere_speed.h"

namespace ompl_infeas::scene
{
    /// \brief J (3 x dimension, column i at J[3 * i]) = d c / d q at the configuration whose
    /// link poses are \e poses, for the world centre c of sphere \e sphere: a revolute joint's
    /// column is its world axis times the centre's offset from the joint frame's origin, a
    /// prismatic joint's its world axis; a variable driving several joints adds their columns.
    template <class Real>
    OMPL_INFEAS_HD inline void sphereJacobian(const SceneView<Real> &s, const RigidTransform<Real> *poses, int sphere,
                                              int dimension, Real *J)
    {
        for (int i = 0; i < 3 * dimension; ++i)
            J[i] = 0;
        Real c[3];
        sphereCentre(s, poses, sphere, c);
        for (int l = s.spheres[sphere].link; l >= 0; l = s.links[l].parent)
        {
            const ChainLink<Real> &link = s.links[l];
            if (!jointIsVariable(link, dimension))
                continue;
            const RigidTransform<Real> &T = poses[l];
            Real a[3];
            worldJointAxis(T, link, a);
            Real *column = J + 3 * link.variable;
            if (link.type == kRevolute)
            {
                const Real p[3] = {c[0] - T.t[0], c[1] - T.t[1], c[2] - T.t[2]};
                column[0] += a[1] * p[2] - a[2] * p[1];
                column[1] += a[2] * p[0] - a[0] * p[2];
                column[2] += a[0] * p[1] - a[1] * p[0];
            }
            else
            {
                for (int r = 0; r < 3; ++r)
                    column[r] += a[r];
            }
        }
    }

    /// \brief K (dimension x dimension) with |d J_i / d q_j| <= K[i * dimension + j] at every
    /// configuration whose prismatic joints stay within \e travel, so that for the straight
    /// motion from w to w + d within it
    ///   |c(w + d) - c(w) - J(w) d| <= 1/2 sum_ij K[i * dimension + j] |d_i| |d_j|
    /// (Taylor's rest in integral form, |c''| bounded along the motion).
    ///
    /// Why it holds, per pair of joints l (column) and m (moved) on the sphere's chain, with
    /// unit axes and S the configuration-independent bounds of sphereSpeedBounds (a revolute
    /// joint's S bounds the centre's distance from its frame origin):
    /// - l revolute, J_l = a_l x (c - p_l). A revolute m at or above l turns a_l, c and p_l
    ///   together, so d J_l = a_m x J_l: at most S_l. A revolute m below l moves c only:
    ///   a_l x J_m, at most S_m. A prismatic m below l: a_l x a_m, at most 1; above l it
    ///   translates all three, no change.
    /// - l prismatic, J_l = a_l: only a revolute m above l turns it, at most 1.
    template <class Real>
    OMPL_INFEAS_HD inline void sphereCurvatureBounds(const SceneView<Real> &s, int sphere, const Real *travel,
                                                     int dimension, Real *K)
    {
        for (int i = 0; i < dimension * dimension; ++i)
            K[i] = 0;
        // The variable joints of the chain, from the sphere's link up (descendants first), each
        // with its S.
        int chain[kMaxLinks];
        Real S[kMaxLinks];
        int count = 0;
        Real reach = sphereOffset(s, sphere);
        for (int l = s.spheres[sphere].link; l >= 0 && count < kMaxLinks; l = s.links[l].parent)
        {
            const ChainLink<Real> &link = s.links[l];
            if (jointIsVariable(link, dimension))
            {
                chain[count] = l;
                S[count] = link.type == kRevolute ? reach : jointAxisLength(link);
                ++count;
            }
            reach += linkReach(link, travel, dimension);
        }
        for (int a = 0; a < count; ++a)  // the column's joint l
        {
            const ChainLink<Real> &l = s.links[chain[a]];
            for (int b = 0; b < count; ++b)  // the moved joint m; b > a: m above l
            {
                const ChainLink<Real> &m = s.links[chain[b]];
                Real bound = 0;
                if (l.type == kRevolute)
                {
                    if (m.type == kRevolute)
                        bound = b >= a ? S[a] : S[b];
                    else if (b < a)
                        bound = 1;
                }
                else if (m.type == kRevolute && b > a)
                {
                    bound = 1;
                }
                K[l.variable * dimension + m.variable] += bound;
            }
        }
    }
}  // namespace ompl_infeas::scene

#endif
