#include "ompl_infeas/scene/motion_resolution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ompl_infeas::scene
{
    namespace
    {
        double norm3(const double *v)
        {
            return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        }

        // Largest travel of a link's joint (prismatic joints lengthen the chain below them).
        double travel(const Robot &robot, const ChainLink<double> &link)
        {
            if (link.type != kPrismatic)
                return 0.0;
            if (link.variable < 0)
                return std::fabs(link.fixedValue);
            const auto v = static_cast<std::size_t>(link.variable);
            return std::max(std::fabs(robot.lower[v]), std::fabs(robot.upper[v]));
        }
    }  // namespace

    double sphereSpeedBound(const Robot &robot)
    {
        double worst = 0.0;
        for (const RobotSphere<double> &sphere : robot.spheres)
        {
            // Walk from the sphere's link up to the base: reach is the bound on the distance from
            // the current joint's origin to the centre; each moving joint adds its speed^2.
            double reach = norm3(sphere.centre);
            double speedSquared = 0.0;
            for (int l = sphere.link; l >= 0; l = robot.links[static_cast<std::size_t>(l)].parent)
            {
                const ChainLink<double> &link = robot.links[static_cast<std::size_t>(l)];
                reach += travel(robot, link);
                if (link.variable >= 0)
                {
                    const double speed = link.type == kRevolute ? reach : 1.0;
                    speedSquared += speed * speed;
                }
                reach += norm3(link.origin.t);
            }
            worst = std::max(worst, std::sqrt(speedSquared));
        }
        return worst;
    }

    double motionCheckStep(const Scene &scene)
    {
        double smallest = std::numeric_limits<double>::infinity();
        for (const RobotSphere<double> &sphere : scene.robot.spheres)
            smallest = std::min(smallest, sphere.radius);
        const double speed = sphereSpeedBound(scene.robot);
        if (!(speed > 0.0) || !std::isfinite(smallest))
            return std::numeric_limits<double>::infinity();  // nothing moves: any step will do
        return 0.5 * smallest / speed;
    }
}  // namespace ompl_infeas::scene
