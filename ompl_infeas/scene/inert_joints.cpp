#include "ompl_infeas/scene/inert_joints.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ompl_infeas::scene
{
    namespace
    {
        int linkOfJoint(const Robot &robot, int joint)
        {
            for (int l = 0; l < static_cast<int>(robot.links.size()); ++l)
                if (robot.links[l].type != kFixedJoint && robot.links[l].variable == joint)
                    return l;
            return -1;
        }

        // The link's pose in its parent's frame, for a link whose joint does not move.
        RigidTransform<double> heldPose(const ChainLink<double> &link)
        {
            if (link.type == kFixedJoint)
                return link.origin;
            return compose(link.origin, jointDisplacement(link, link.fixedValue));
        }
    }  // namespace

    JointMotion jointMotion(const Scene &scene, int joint, double tolerance)
    {
        const Robot &robot = scene.robot;
        JointMotion m;
        m.joint = joint;
        const int moved = linkOfJoint(robot, joint);
        if (moved < 0)
        {
            m.why = "no link moves with it";
            return m;
        }
        const ChainLink<double> &link = robot.links[moved];
        bool otherJointBetween = false;
        for (std::size_t k = 0; k < robot.spheres.size(); ++k)
        {
            const RobotSphere<double> &sphere = robot.spheres[k];
            // The centre in the moved link's frame, walking up through links that do not move.
            double centre[3] = {sphere.centre[0], sphere.centre[1], sphere.centre[2]};
            int l = sphere.link;
            bool between = false;
            while (l >= 0 && l != moved)
            {
                const ChainLink<double> &up = robot.links[l];
                between = between || (up.type != kFixedJoint && up.variable >= 0);
                double p[3];
                transformPoint(heldPose(up), centre, p);
                std::copy(p, p + 3, centre);
                l = up.parent;
            }
            if (l != moved)
                continue;  // not carried by this joint
            ++m.spheresMoved;
            if (between)
            {
                otherJointBetween = true;
                continue;
            }
            if (link.type == kRevolute)
            {
                const double along = centre[0] * link.axis[0] + centre[1] * link.axis[1] + centre[2] * link.axis[2];
                double off2 = 0.0;
                for (int i = 0; i < 3; ++i)
                    off2 += (centre[i] - along * link.axis[i]) * (centre[i] - along * link.axis[i]);
                m.farthestFromAxis = std::max(m.farthestFromAxis, std::sqrt(off2));
            }
        }
        std::ostringstream why;
        if (m.spheresMoved == 0)
            m.inert = true;
        else if (otherJointBetween)
            why << "another active joint lies between it and spheres it carries";
        else if (link.type != kRevolute)
            why << "it translates " << m.spheresMoved << " spheres";
        else if (!(m.farthestFromAxis <= tolerance))
            why << "a sphere it carries lies " << m.farthestFromAxis << " m from its axis";
        else
            m.inert = true;
        m.why = why.str();
        return m;
    }

    std::vector<int> inertJoints(const Scene &scene, double tolerance)
    {
        std::vector<int> inert;
        for (int j = 0; j < scene.dimension(); ++j)
            if (jointMotion(scene, j, tolerance).inert)
                inert.push_back(j);
        return inert;
    }

    Scene holdJoints(const Scene &scene, const std::vector<int> &joints)
    {
        const int n = scene.dimension();
        std::vector<bool> held(static_cast<std::size_t>(std::max(n, 0)), false);
        for (const int j : joints)
        {
            if (j < 0 || j >= n)
                throw SceneError(scene.file + ": joint index " + std::to_string(j) + " to hold is not in [0, " +
                                 std::to_string(n) + ")");
            if (held[j])
                throw SceneError(scene.file + ": joint '" + scene.robot.jointNames[j] + "' is held twice");
            held[j] = true;
        }
        if (static_cast<int>(joints.size()) >= n)
            throw SceneError(scene.file + ": holding every active joint leaves no problem");
        Scene out = scene;
        double farthest = 0.0;
        for (const int j : joints)
            if (const JointMotion m = jointMotion(scene, j); m.inert)
                farthest = std::max(farthest, m.farthestFromAxis);
        out.heldSphereSlack += 2.0 * farthest;
        std::vector<int> newIndex(n, -1);
        Robot &robot = out.robot;
        robot.jointNames.clear();
        robot.lower.clear();
        robot.upper.clear();
        out.start.clear();
        out.goal.clear();
        for (int j = 0; j < n; ++j)
        {
            if (held[j])
                continue;
            newIndex[j] = static_cast<int>(robot.jointNames.size());
            robot.jointNames.push_back(scene.robot.jointNames[j]);
            robot.lower.push_back(scene.robot.lower[j]);
            robot.upper.push_back(scene.robot.upper[j]);
            out.start.push_back(scene.start[j]);
            out.goal.push_back(scene.goal[j]);
        }
        for (ChainLink<double> &link : robot.links)
        {
            if (link.type == kFixedJoint || link.variable < 0)
                continue;
            const int j = link.variable;
            if (held[j])
            {
                link.variable = -1;
                link.fixedValue = scene.start[j];
            }
            else
                link.variable = newIndex[j];
        }
        return out;
    }

    std::vector<int> jointIndices(const Scene &scene, const std::vector<std::string> &names)
    {
        std::vector<int> indices;
        for (const std::string &name : names)
        {
            const auto it = std::find(scene.robot.jointNames.begin(), scene.robot.jointNames.end(), name);
            if (it == scene.robot.jointNames.end())
                throw SceneError(scene.file + ": '" + name + "' is not an active joint of the scene");
            indices.push_back(static_cast<int>(it - scene.robot.jointNames.begin()));
        }
        return indices;
    }
}  // namespace ompl_infeas::scene
