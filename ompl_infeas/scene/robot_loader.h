#ifndef OMPL_INFEAS_SCENE_ROBOT_LOADER_H
#define OMPL_INFEAS_SCENE_ROBOT_LOADER_H

// Builds a Robot from a scene file's `robot` section: the URDF, the sphere source, the active
// and fixed joints, limit overrides and self-collision pairs. Internal to the scene loader.

#include <string>

#include <yaml-cpp/yaml.h>

#include "ompl_infeas/scene/scene.h"
#include "ompl_infeas/scene/yaml_fields.h"

namespace ompl_infeas::scene::detail
{
    Robot loadRobot(const YAML::Node &robot, const std::string &sceneDirectory, const YamlFields &fields);

    /// \brief Rotation from URDF roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll)).
    RigidTransform<double> poseFromRpy(const double *xyz, const double *rpy);
    /// \brief Rotation from a unit quaternion (x, y, z, w).
    RigidTransform<double> poseFromQuaternion(const double *xyz, const double *quat);
}  // namespace ompl_infeas::scene::detail

#endif
