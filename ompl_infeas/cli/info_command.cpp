#include <cstdio>
#include <iostream>

#include "commands.h"
#include "usage.h"
#include "ompl_infeas/scene/inert_joints.h"
#include "ompl_infeas/scene/motion_resolution.h"
#include "ompl_infeas/scene/scene.h"

namespace ompl_infeas::cli
{
    int info(const std::vector<std::string> &args)
    {
        if (args.size() != 1)
        {
            std::cerr << kInfoUsage;
            return kBadInput;
        }
        try
        {
            const scene::Scene s = scene::loadScene(args[0]);
            const char *expect = s.expect == scene::Expectation::Feasible     ? "feasible"
                                 : s.expect == scene::Expectation::Infeasible ? "infeasible"
                                                                              : "not stated";
            std::printf("scene %s (%s)\nexpect: %s%s%s\n", s.name.c_str(), s.file.c_str(), expect,
                        s.twin.empty() ? "" : ", feasible twin ", s.twin.c_str());
            if (!s.description.empty())
                std::printf("description: %s\n", s.description.c_str());
            std::printf("robot: %zu links, %zu spheres, %d active joints\n", s.robot.links.size(),
                        s.robot.spheres.size(), s.dimension());
            for (int i = 0; i < s.dimension(); ++i)
                std::printf("  %-24s [%9.4f, %9.4f]  start %9.4f  goal %9.4f%s\n", s.robot.jointNames[i].c_str(),
                            s.robot.lower[i], s.robot.upper[i], s.start[i], s.goal[i],
                            scene::jointMotion(s, i).inert ? "  inert: moves no collision geometry (prove holds it)"
                                                           : "");
            std::printf("motion checks: sphere speed <= %.4g m per unit of joint motion, step %.4g\n",
                        scene::sphereSpeedBound(s.robot), scene::motionCheckStep(s));
            std::printf("obstacles: %zu\n", s.obstacles.size());
            for (std::size_t o = 0; o < s.obstacles.size(); ++o)
            {
                const auto &ob = s.obstacles[o];
                const char *type = ob.type == scene::kBox ? "box" : ob.type == scene::kCylinder ? "cylinder" : "sphere";
                std::printf("  %-16s %-8s at (%.3f, %.3f, %.3f)\n", s.obstacleNames[o].c_str(), type, ob.pose.t[0],
                            ob.pose.t[1], ob.pose.t[2]);
            }
            return 0;
        }
        catch (const scene::SceneError &e)
        {
            std::cerr << "ompl_infeas info: " << e.what() << "\n";
            return kBadInput;
        }
    }
}  // namespace ompl_infeas::cli
