#include "ompl_infeas/scene/robot_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <queue>
#include <set>

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

namespace ompl_infeas::scene::detail
{
    namespace fs = std::filesystem;

    RigidTransform<double> poseFromQuaternion(const double *xyz, const double *q)
    {
        const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        const double x = q[0] / n, y = q[1] / n, z = q[2] / n, w = q[3] / n;
        return RigidTransform<double>{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),  //
                                       2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),  //
                                       2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)},
                                      {xyz[0], xyz[1], xyz[2]}};
    }

    RigidTransform<double> poseFromRpy(const double *xyz, const double *rpy)
    {
        const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]);
        const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
        const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
        return RigidTransform<double>{{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
                                       sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,  //
                                       -sp, cp * sr, cp * cr},
                                      {xyz[0], xyz[1], xyz[2]}};
    }

    namespace
    {
        RigidTransform<double> fromUrdf(const urdf::Pose &p)
        {
            const double xyz[3] = {p.position.x, p.position.y, p.position.z};
            const double q[4] = {p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w};
            return poseFromQuaternion(xyz, q);
        }

        std::string resolve(const std::string &directory, const std::string &path)
        {
            const fs::path p(path);
            return p.is_absolute() ? p.string() : (fs::path(directory) / p).lexically_normal().string();
        }

        struct Tree
        {
            std::string root;
            Robot robot;
            std::vector<urdf::JointConstSharedPtr> joints;  // the joint of each chain link
        };

        // Breadth-first from the root, so every parent precedes its children.
        Tree buildTree(const urdf::ModelInterface &model, const std::string &urdfFile)
        {
            Tree tree;
            const urdf::LinkConstSharedPtr root = model.getRoot();
            if (!root)
                throw SceneError(urdfFile + ": the URDF has no root link");
            tree.root = root->name;
            std::map<std::string, int> index{{root->name, -1}};
            std::queue<urdf::LinkConstSharedPtr> queue;
            queue.push(root);
            while (!queue.empty())
            {
                const urdf::LinkConstSharedPtr link = queue.front();
                queue.pop();
                for (const urdf::JointSharedPtr &joint : link->child_joints)
                {
                    ChainLink<double> c{};
                    c.parent = index.at(link->name);
                    c.variable = -1;
                    c.origin = fromUrdf(joint->parent_to_joint_origin_transform);
                    const double norm = std::sqrt(joint->axis.x * joint->axis.x + joint->axis.y * joint->axis.y +
                                                  joint->axis.z * joint->axis.z);
                    switch (joint->type)
                    {
                        case urdf::Joint::REVOLUTE:
                        case urdf::Joint::CONTINUOUS:
                            c.type = kRevolute;
                            break;
                        case urdf::Joint::PRISMATIC:
                            c.type = kPrismatic;
                            break;
                        case urdf::Joint::FIXED:
                            c.type = kFixedJoint;
                            break;
                        default:
                            throw SceneError(urdfFile + ": joint '" + joint->name +
                                             "': only revolute, continuous, prismatic and fixed joints are "
                                             "supported");
                    }
                    if (c.type != kFixedJoint && !(norm > 0))
                        throw SceneError(urdfFile + ": joint '" + joint->name + "': the axis is zero");
                    c.axis[0] = c.type == kFixedJoint ? 0 : joint->axis.x / norm;
                    c.axis[1] = c.type == kFixedJoint ? 0 : joint->axis.y / norm;
                    c.axis[2] = c.type == kFixedJoint ? 1 : joint->axis.z / norm;
                    const std::string &child = joint->child_link_name;
                    index[child] = static_cast<int>(tree.robot.links.size());
                    tree.robot.links.push_back(c);
                    tree.robot.linkNames.push_back(child);
                    tree.joints.push_back(joint);
                    if (tree.robot.links.size() > static_cast<std::size_t>(kMaxLinks))
                        throw SceneError(urdfFile + ": more than " + std::to_string(kMaxLinks) + " links");
                    queue.push(model.getLink(child));
                }
            }
            return tree;
        }

        int jointIndex(const Tree &tree, const std::string &name)
        {
            for (std::size_t j = 0; j < tree.joints.size(); ++j)
                if (tree.joints[j]->name == name)
                    return static_cast<int>(j);
            return -1;
        }

        void assignJoints(Tree &tree, const YAML::Node &robot, const YamlFields &f)
        {
            Robot &r = tree.robot;
            std::vector<int> active;
            if (const YAML::Node list = robot["active_joints"])
            {
                if (!list.IsSequence())
                    f.fail(list, "robot.active_joints", "expected a list of joint names");
                for (std::size_t i = 0; i < list.size(); ++i)
                {
                    const std::string field = "robot.active_joints[" + std::to_string(i) + "]";
                    const std::string name = f.text(list[i], field);
                    const int j = jointIndex(tree, name);
                    if (j < 0)
                        f.fail(list[i], field, "no joint named '" + name + "' in the URDF");
                    if (r.links[j].type == kFixedJoint)
                        f.fail(list[i], field, "joint '" + name + "' is fixed in the URDF; expected a movable joint");
                    if (std::find(active.begin(), active.end(), j) != active.end())
                        f.fail(list[i], field, "joint '" + name + "' is listed twice");
                    active.push_back(j);
                }
            }
            else
                for (std::size_t j = 0; j < r.links.size(); ++j)
                    if (r.links[j].type != kFixedJoint)
                        active.push_back(static_cast<int>(j));
            if (active.empty())
                f.fail(robot, "robot.active_joints", "expected at least one active joint");

            std::set<int> held;
            if (const YAML::Node fixed = robot["fixed_joints"])
            {
                if (!fixed.IsMap())
                    f.fail(fixed, "robot.fixed_joints", "expected a mapping from joint name to value");
                for (const auto &entry : fixed)
                {
                    const std::string name = f.text(entry.first, "robot.fixed_joints");
                    const std::string field = "robot.fixed_joints." + name;
                    const int j = jointIndex(tree, name);
                    if (j < 0)
                        f.fail(entry.first, field, "no joint named '" + name + "' in the URDF");
                    if (std::find(active.begin(), active.end(), j) != active.end())
                        f.fail(entry.first, field, "joint '" + name + "' is also active");
                    r.links[j].fixedValue = f.number(entry.second, field);
                    held.insert(j);
                }
            }
            for (std::size_t j = 0; j < r.links.size(); ++j)
                if (r.links[j].type != kFixedJoint && held.count(static_cast<int>(j)) == 0 &&
                    std::find(active.begin(), active.end(), static_cast<int>(j)) == active.end())
                    f.fail(robot, "robot", "joint '" + tree.joints[j]->name +
                                               "' is movable but neither in active_joints nor in fixed_joints");

            for (std::size_t v = 0; v < active.size(); ++v)
            {
                const urdf::JointConstSharedPtr &joint = tree.joints[active[v]];
                r.links[active[v]].variable = static_cast<int>(v);
                r.jointNames.push_back(joint->name);
                double lo = -M_PI, hi = M_PI;  // continuous joints default to one turn
                if (joint->type != urdf::Joint::CONTINUOUS && joint->limits)
                {
                    lo = joint->limits->lower;
                    hi = joint->limits->upper;
                }
                else if (joint->type == urdf::Joint::PRISMATIC)
                    lo = hi = 0;  // checked below: a prismatic joint needs limits
                r.lower.push_back(lo);
                r.upper.push_back(hi);
            }
            if (const YAML::Node limits = robot["limits"])
            {
                if (!limits.IsMap())
                    f.fail(limits, "robot.limits", "expected a mapping from joint name to [lower, upper]");
                for (const auto &entry : limits)
                {
                    const std::string name = f.text(entry.first, "robot.limits");
                    const std::string field = "robot.limits." + name;
                    const auto it = std::find(r.jointNames.begin(), r.jointNames.end(), name);
                    if (it == r.jointNames.end())
                        f.fail(entry.first, field, "'" + name + "' is not an active joint");
                    const std::vector<double> range = f.numbers(entry.second, field, 2);
                    r.lower[it - r.jointNames.begin()] = range[0];
                    r.upper[it - r.jointNames.begin()] = range[1];
                }
            }
            for (std::size_t v = 0; v < r.jointNames.size(); ++v)
                if (!(r.lower[v] < r.upper[v]) || !std::isfinite(r.lower[v]) || !std::isfinite(r.upper[v]))
                    f.fail(robot, "robot.limits." + r.jointNames[v],
                           "expected finite limits with lower < upper, got [" + std::to_string(r.lower[v]) + ", " +
                               std::to_string(r.upper[v]) + "] (set them in the URDF or under robot.limits)");
        }

        void addSphere(Robot &r, int link, const double *centre, double radius, const std::string &where)
        {
            if (!(radius > 0) || !std::isfinite(radius) || !std::isfinite(centre[0]) || !std::isfinite(centre[1]) ||
                !std::isfinite(centre[2]))
                throw SceneError(where + ": expected a finite centre and a radius > 0, got radius " +
                                 std::to_string(radius));
            r.spheres.push_back(RobotSphere<double>{link, {centre[0], centre[1], centre[2]}, radius});
        }

        int linkOrRoot(const Tree &tree, const std::string &name)
        {
            if (name == tree.root)
                return -1;
            return tree.robot.linkIndex(name);
        }

        // A mapping link -> [{center, radius}], as cuRobo's collision_spheres and our robot.attached.
        void addSphereMap(Tree &tree, const YAML::Node &spheres, const YamlFields &f, const std::string &prefix)
        {
            for (const auto &entry : spheres)
            {
                const std::string link = f.text(entry.first, prefix);
                const std::string field = prefix + "." + link;
                const int index = linkOrRoot(tree, link);
                if (index < 0 && link != tree.root)
                    f.fail(entry.first, field, "no link named '" + link + "' in the URDF");
                if (!entry.second.IsSequence())
                    f.fail(entry.second, field, "expected a list of {center: [x, y, z], radius: r}");
                for (std::size_t i = 0; i < entry.second.size(); ++i)
                {
                    const std::string item = field + "[" + std::to_string(i) + "]";
                    const YAML::Node s = entry.second[i];
                    const std::vector<double> c = f.numbers(f.required(s, "center", item), item + ".center", 3);
                    addSphere(tree.robot, index, c.data(), f.number(f.required(s, "radius", item), item + ".radius"),
                              f.where(s) + ": field '" + item + "'");
                }
            }
        }

        void loadSphereFile(Tree &tree, const std::string &path)
        {
            if (!isFile(path))
                throw SceneError(path + ": sphere file not found (or not a regular file)");
            YAML::Node doc;
            try
            {
                doc = YAML::LoadFile(path);
            }
            catch (const YAML::Exception &e)
            {
                throw SceneError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
            }
            const YamlFields f(path);
            // yaml-cpp throws on indexing a scalar or a sequence, so every level is checked first.
            if (!doc.IsMap())
                f.fail(doc, "collision_spheres", "expected a mapping at the top level (collision_spheres: ...)");
            YAML::Node spheres = doc["collision_spheres"];
            if (!spheres && doc["robot_cfg"].IsMap() && doc["robot_cfg"]["kinematics"].IsMap())
                spheres = doc["robot_cfg"]["kinematics"]["collision_spheres"];
            if (!spheres || !spheres.IsMap())
                f.fail(doc, "collision_spheres", "expected a mapping from link name to a list of spheres");
            addSphereMap(tree, spheres, f, "collision_spheres");
        }

        void loadUrdfSpheres(Tree &tree, const urdf::ModelInterface &model, const std::string &urdfFile)
        {
            std::vector<urdf::LinkSharedPtr> links;
            model.getLinks(links);
            for (const urdf::LinkSharedPtr &link : links)
                for (const urdf::CollisionSharedPtr &collision : link->collision_array)
                    if (collision && collision->geometry && collision->geometry->type == urdf::Geometry::SPHERE)
                    {
                        const auto *sphere = static_cast<const urdf::Sphere *>(collision->geometry.get());
                        const urdf::Vector3 &p = collision->origin.position;
                        const double centre[3] = {p.x, p.y, p.z};
                        addSphere(tree.robot, linkOrRoot(tree, link->name), centre, sphere->radius,
                                  urdfFile + ": link '" + link->name + "' collision sphere");
                    }
        }

        void selfCollisionPairs(Robot &r, const YAML::Node &robot, const YamlFields &f)
        {
            const YAML::Node pairs = robot["self_collision"];
            if (!pairs)
                return;
            if (!pairs.IsSequence())
                f.fail(pairs, "robot.self_collision", "expected a list of [link, link] pairs");
            for (std::size_t i = 0; i < pairs.size(); ++i)
            {
                const std::string field = "robot.self_collision[" + std::to_string(i) + "]";
                if (!pairs[i].IsSequence() || pairs[i].size() != 2)
                    f.fail(pairs[i], field, "expected a pair [link, link]");
                int ends[2];
                for (int k = 0; k < 2; ++k)
                {
                    const std::string name = f.text(pairs[i][k], field);
                    ends[k] = r.linkIndex(name);
                    if (ends[k] < 0)
                        f.fail(pairs[i][k], field, "no movable-chain link named '" + name + "'");
                }
                for (std::size_t a = 0; a < r.spheres.size(); ++a)
                    for (std::size_t b = 0; b < r.spheres.size(); ++b)
                        if (r.spheres[a].link == ends[0] && r.spheres[b].link == ends[1])
                        {
                            r.selfPairs.push_back(static_cast<int>(a));
                            r.selfPairs.push_back(static_cast<int>(b));
                        }
            }
        }
    }  // namespace

    Robot loadRobot(const YAML::Node &robot, const std::string &sceneDirectory, const YamlFields &f)
    {
        const YAML::Node urdfNode = f.required(robot, "urdf", "robot");
        f.onlyKeys(robot, {"urdf", "spheres", "active_joints", "fixed_joints", "limits", "self_collision", "attached"},
                   "robot");
        const std::string urdfFile = resolve(sceneDirectory, f.text(urdfNode, "robot.urdf"));
        if (!isFile(urdfFile))
            f.fail(urdfNode, "robot.urdf", "file '" + urdfFile + "' not found (or not a regular file)");
        const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdfFile);
        if (!model)
            f.fail(urdfNode, "robot.urdf", "'" + urdfFile + "' is not a URDF that urdfdom can parse");
        Tree tree = buildTree(*model, urdfFile);
        assignJoints(tree, robot, f);
        if (const YAML::Node spheres = robot["spheres"])
            loadSphereFile(tree, resolve(sceneDirectory, f.text(spheres, "robot.spheres")));
        else
            loadUrdfSpheres(tree, *model, urdfFile);
        if (const YAML::Node attached = robot["attached"])
        {
            if (!attached.IsMap())
                f.fail(attached, "robot.attached", "expected a mapping from link name to a list of spheres");
            addSphereMap(tree, attached, f, "robot.attached");
        }
        if (tree.robot.spheres.empty())
            f.fail(robot, "robot.spheres",
                   "the robot has no collision spheres: '" + urdfFile +
                       "' has no <sphere> collision geometry (meshes and boxes are not used) and no sphere file "
                       "is given; expected robot.spheres naming a file with collision_spheres");
        std::stable_sort(tree.robot.spheres.begin(), tree.robot.spheres.end(),
                         [](const RobotSphere<double> &a, const RobotSphere<double> &b) { return a.link < b.link; });
        selfCollisionPairs(tree.robot, robot, f);
        return tree.robot;
    }
}  // namespace ompl_infeas::scene::detail
