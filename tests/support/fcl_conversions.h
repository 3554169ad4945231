// Our obstacles and poses as FCL objects, for the FCL comparisons (tests) and baseline (bench).
#ifndef OMPL_INFEAS_TESTS_FCL_CONVERSIONS_H
#define OMPL_INFEAS_TESTS_FCL_CONVERSIONS_H

#include <memory>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include "ompl_infeas/scene/primitives.h"

namespace fcl_conversions
{
    inline fcl::Transform3d fclPose(const ompl_infeas::scene::RigidTransform<double> &t)
    {
        fcl::Transform3d x = fcl::Transform3d::Identity();
        for (int i = 0; i < 3; ++i)
        {
            for (int j = 0; j < 3; ++j)
                x.linear()(i, j) = t.r[3 * i + j];
            x.translation()(i) = t.t[i];
        }
        return x;
    }

    // FCL sizes boxes by full edges and cylinders by full length; ours are halves.
    inline std::shared_ptr<fcl::CollisionGeometryd> fclShape(const ompl_infeas::scene::Obstacle<double> &o)
    {
        using namespace ompl_infeas::scene;
        if (o.type == kBox)
            return std::make_shared<fcl::Boxd>(2 * o.size[0], 2 * o.size[1], 2 * o.size[2]);
        if (o.type == kCylinder)
            return std::make_shared<fcl::Cylinderd>(o.size[0], 2 * o.size[1]);
        return std::make_shared<fcl::Sphered>(o.size[0]);
    }
}  // namespace fcl_conversions

#endif
