#ifndef OMPL_INFEAS_SCENE_PRIMITIVES_H
#define OMPL_INFEAS_SCENE_PRIMITIVES_H

/// \file
/// \brief Exact tests between a robot sphere and an obstacle primitive (box, cylinder, sphere),
/// shared by the CPU backend and the CUDA kernels. Following the paper's appendix: move the
/// sphere centre into the obstacle's frame, fold it into the first octant, then decide by region
/// (face, edge, vertex for boxes; side, cap, ring for cylinders); its vertex-region formula is
/// read as sum_i (p_i - l_i/2)^2 > r^2 (facts.md). Touching counts as collision.

#include <cmath>

#include "ompl_infeas/scene/rigid_transform.h"

namespace ompl_infeas::scene
{
    enum ObstacleType : int
    {
        kBox = 0,
        kCylinder = 1,
        kSphere = 2
    };

    /// \brief An obstacle: its pose (obstacle frame to world, the frame centred on the shape,
    /// cylinder axis along z), its size (box half extents; cylinder radius and half length;
    /// sphere radius) and the radius of a ball about its centre that holds it (boundingRadius),
    /// which lets most far-away spheres be rejected with one distance test.
    template <class Real>
    struct Obstacle
    {
        int type;
        RigidTransform<Real> pose;
        Real size[3];
        Real bound;
    };

    /// \brief The radius of the smallest ball about the obstacle's centre that holds it.
    template <class Real>
    OMPL_INFEAS_HD inline Real boundingRadius(int type, const Real *size)
    {
        if (type == kBox)
            return sqrt(size[0] * size[0] + size[1] * size[1] + size[2] * size[2]);
        if (type == kCylinder)
            return sqrt(size[0] * size[0] + size[1] * size[1]);
        return size[0];
    }

    /// \brief The sphere centre in the obstacle frame, folded into the first octant.
    template <class Real>
    OMPL_INFEAS_HD inline void foldedCentre(const Obstacle<Real> &o, const Real *centre, Real *p)
    {
        inverseTransformPoint(o.pose, centre, p);
        for (int i = 0; i < 3; ++i)
            p[i] = fabs(p[i]);
    }

    /// \brief Is the sphere (world centre, radius) farther than \e gap >= 0 from the obstacle?
    /// Only by the bounding ball, so false says nothing; true implies sphereMargin > gap, since
    /// the ball holds the shape. Lets a search over pairs skip the far ones with one distance.
    template <class Real>
    OMPL_INFEAS_HD inline bool sphereBeyond(const Obstacle<Real> &o, const Real *centre, Real radius, Real gap)
    {
        const Real dx = centre[0] - o.pose.t[0], dy = centre[1] - o.pose.t[1], dz = centre[2] - o.pose.t[2];
        const Real reach = radius + o.bound + gap;
        return dx * dx + dy * dy + dz * dz > reach * reach;
    }

    /// \brief The paper's test: does a sphere (world centre, radius) touch or overlap the
    /// obstacle? Cheap rejections first, square roots only where a region needs one.
    template <class Real>
    OMPL_INFEAS_HD inline bool sphereCollides(const Obstacle<Real> &o, const Real *centre, Real radius)
    {
        if (sphereBeyond(o, centre, radius, Real(0)))
            return false;
        Real p[3];
        foldedCentre(o, centre, p);
        if (o.type == kBox)
        {
            Real d2 = 0;
            for (int i = 0; i < 3; ++i)
            {
                const Real over = p[i] - o.size[i];
                if (over > radius)  // outside the box grown by the radius
                    return false;
                if (over > 0)  // face (one axis), edge (two) or vertex (three) region
                    d2 += over * over;
            }
            return d2 <= radius * radius;
        }
        if (o.type == kCylinder)
        {
            const Real rho = sqrt(p[0] * p[0] + p[1] * p[1]);
            const Real axial = p[2] - o.size[1];
            const Real radial = rho - o.size[0];
            if (axial > radius || radial > radius)
                return false;
            if (axial > 0 && radial > 0)  // ring region: distance to the rim circle
                return radial * radial + axial * axial <= radius * radius;
            return true;
        }
        // Sphere.
        const Real reach = radius + o.size[0];
        return p[0] * p[0] + p[1] * p[1] + p[2] * p[2] <= reach * reach;
    }

    /// \brief Signed distance from a point (world) to the obstacle's surface: positive outside,
    /// minus the penetration depth inside.
    template <class Real>
    OMPL_INFEAS_HD inline Real pointSignedDistance(const Obstacle<Real> &o, const Real *point)
    {
        Real p[3];
        foldedCentre(o, point, p);
        if (o.type == kBox)
        {
            Real outside2 = 0, inside = -o.size[0] - o.size[1] - o.size[2];
            for (int i = 0; i < 3; ++i)
            {
                const Real over = p[i] - o.size[i];
                if (over > 0)
                    outside2 += over * over;
                inside = over > inside ? over : inside;
            }
            return outside2 > 0 ? sqrt(outside2) : inside;
        }
        if (o.type == kCylinder)
        {
            const Real radial = sqrt(p[0] * p[0] + p[1] * p[1]) - o.size[0];
            const Real axial = p[2] - o.size[1];
            if (radial > 0 && axial > 0)  // ring region
                return sqrt(radial * radial + axial * axial);
            // Side or cap region, or inside (then the nearer of side and cap, negative).
            return radial > axial ? radial : axial;
        }
        return sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - o.size[0];
    }

    /// \brief Signed distance between a sphere and the obstacle (negative: penetration depth).
    /// sphereCollides(o, c, r) == (sphereMargin(o, c, r) <= 0) up to rounding.
    template <class Real>
    OMPL_INFEAS_HD inline Real sphereMargin(const Obstacle<Real> &o, const Real *centre, Real radius)
    {
        return pointSignedDistance(o, centre) - radius;
    }
}  // namespace ompl_infeas::scene

#endif
