#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ompl_infeas/scene/robot_loader.h"
#include "ompl_infeas/scene/scene.h"
#include "ompl_infeas/scene/yaml_fields.h"

namespace ompl_infeas::scene
{
    namespace fs = std::filesystem;
    using detail::YamlFields;

    int Robot::linkIndex(const std::string &name) const
    {
        const auto it = std::find(linkNames.begin(), linkNames.end(), name);
        return it == linkNames.end() ? -1 : static_cast<int>(it - linkNames.begin());
    }

    SceneView<double> Scene::view() const
    {
        return SceneView<double>{robot.base,
                                 robot.links.data(),
                                 static_cast<int>(robot.links.size()),
                                 robot.spheres.data(),
                                 static_cast<int>(robot.spheres.size()),
                                 obstacles.data(),
                                 static_cast<int>(obstacles.size()),
                                 robot.selfPairs.data(),
                                 static_cast<int>(robot.selfPairs.size() / 2)};
    }

    bool Scene::withinLimits(const double *q) const
    {
        for (int i = 0; i < dimension(); ++i)
            if (!(q[i] >= robot.lower[i] && q[i] <= robot.upper[i]))
                return false;
        return true;
    }

    namespace
    {
        RigidTransform<double> readPose(const YAML::Node &obstacle, const std::string &field, const YamlFields &f)
        {
            const YAML::Node pose = obstacle["pose"];
            if (!pose)
                return identityTransform<double>();
            if (!pose.IsMap())
                f.fail(pose, field + ".pose", "expected {xyz: [x, y, z], rpy: [r, p, y]} or {xyz, quat: [x, y, z, w]}");
            f.onlyKeys(pose, {"xyz", "rpy", "quat"}, field + ".pose");
            std::vector<double> xyz{0, 0, 0};
            if (pose["xyz"])
                xyz = f.numbers(pose["xyz"], field + ".pose.xyz", 3);
            if (pose["rpy"] && pose["quat"])
                f.fail(pose, field + ".pose", "give either rpy or quat, not both");
            if (pose["quat"])
            {
                const std::vector<double> q = f.numbers(pose["quat"], field + ".pose.quat", 4);
                const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
                if (!(std::abs(n - 1.0) < 1e-6))
                    f.fail(pose["quat"], field + ".pose.quat", "expected a unit quaternion (x, y, z, w), norm " +
                                                                   std::to_string(n));
                return detail::poseFromQuaternion(xyz.data(), q.data());
            }
            std::vector<double> rpy{0, 0, 0};
            if (pose["rpy"])
                rpy = f.numbers(pose["rpy"], field + ".pose.rpy", 3);
            return detail::poseFromRpy(xyz.data(), rpy.data());
        }

        double positive(const YAML::Node &node, const std::string &field, const YamlFields &f)
        {
            const double v = f.number(node, field);
            if (!(v > 0) || !std::isfinite(v))
                f.fail(node, field, "expected a finite number > 0, got " + std::to_string(v));
            return v;
        }

        void readObstacles(const YAML::Node &doc, Scene &scene, const YamlFields &f)
        {
            const YAML::Node list = doc["obstacles"];
            if (!list)
                return;
            if (!list.IsSequence())
                f.fail(list, "obstacles", "expected a list of obstacles");
            for (std::size_t i = 0; i < list.size(); ++i)
            {
                const std::string field = "obstacles[" + std::to_string(i) + "]";
                const YAML::Node o = list[i];
                f.onlyKeys(o, {"name", "type", "size", "radius", "length", "pose"}, field);
                const std::string type = f.text(f.required(o, "type", field), field + ".type");
                Obstacle<double> shape{};
                if (type == "box")
                {
                    shape.type = kBox;
                    const std::vector<double> size = f.numbers(f.required(o, "size", field), field + ".size", 3);
                    for (int k = 0; k < 3; ++k)
                    {
                        if (!(size[k] > 0) || !std::isfinite(size[k]))
                            f.fail(o["size"], field + ".size", "expected three finite edge lengths > 0");
                        shape.size[k] = 0.5 * size[k];
                    }
                }
                else if (type == "cylinder")
                {
                    shape.type = kCylinder;
                    shape.size[0] = positive(f.required(o, "radius", field), field + ".radius", f);
                    shape.size[1] = 0.5 * positive(f.required(o, "length", field), field + ".length", f);
                }
                else if (type == "sphere")
                {
                    shape.type = kSphere;
                    shape.size[0] = positive(f.required(o, "radius", field), field + ".radius", f);
                }
                else
                    f.fail(o["type"], field + ".type", "expected box, cylinder or sphere, got '" + type + "'");
                shape.pose = readPose(o, field, f);
                shape.bound = boundingRadius(shape.type, shape.size);
                scene.obstacleNames.push_back(o["name"] ? f.text(o["name"], field + ".name") : field);
                scene.obstacles.push_back(shape);
            }
        }

        std::vector<double> readConfiguration(const YAML::Node &doc, const std::string &key, const Scene &scene,
                                              const YamlFields &f)
        {
            const YAML::Node node = f.required(doc, key, "");
            const std::vector<double> q = f.numbers(node, key, scene.dimension());
            for (int i = 0; i < scene.dimension(); ++i)
                if (!(q[i] >= scene.robot.lower[i] && q[i] <= scene.robot.upper[i]))
                    f.fail(node[i], key + "[" + std::to_string(i) + "]",
                           "joint '" + scene.robot.jointNames[i] + "' = " + std::to_string(q[i]) +
                               " is outside its limits [" + std::to_string(scene.robot.lower[i]) + ", " +
                               std::to_string(scene.robot.upper[i]) + "]");
            return q;
        }
    }  // namespace

    Scene loadScene(const std::string &path)
    {
        if (!detail::isFile(path))
            throw SceneError(path + ": scene file not found (or not a regular file)");
        YAML::Node doc;
        try
        {
            doc = YAML::LoadFile(path);
        }
        catch (const YAML::ParserException &e)
        {
            throw SceneError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                             ": not valid YAML: " + e.msg);
        }
        catch (const YAML::Exception &e)
        {
            throw SceneError(path + ": cannot be read: " + e.what());
        }
        const YamlFields f(path);
        if (!doc.IsMap())
            f.fail(doc, "(top level)", "expected a mapping with robot, obstacles, start and goal");
        f.onlyKeys(doc, {"name", "description", "expect", "twin", "robot", "obstacles", "start", "goal"}, "");
        Scene scene;
        scene.file = path;
        scene.name = doc["name"] ? f.text(doc["name"], "name") : fs::path(path).stem().string();
        scene.description = doc["description"] ? f.text(doc["description"], "description") : "";
        if (const YAML::Node expect = doc["expect"])
        {
            const std::string e = f.text(expect, "expect");
            if (e == "feasible")
                scene.expect = Expectation::Feasible;
            else if (e == "infeasible")
                scene.expect = Expectation::Infeasible;
            else
                f.fail(expect, "expect", "expected feasible or infeasible, got '" + e + "'");
        }
        scene.twin = doc["twin"] ? f.text(doc["twin"], "twin") : "";
        const std::string directory = fs::path(path).parent_path().string();
        scene.robot = detail::loadRobot(f.required(doc, "robot", ""), directory.empty() ? "." : directory, f);
        readObstacles(doc, scene, f);
        scene.start = readConfiguration(doc, "start", scene, f);
        scene.goal = readConfiguration(doc, "goal", scene, f);
        return scene;
    }
}  // namespace ompl_infeas::scene
