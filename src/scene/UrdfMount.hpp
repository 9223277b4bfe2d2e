#pragma once
// The sensor carried by a robot described in URDF (urdfdom): the sensor pose is the robot base
// pose composed with the chain base link -> lidar link, joints fixed or drawn within their
// limits; the robot's visual geometry joins the scene, labelled robot.
#include <memory>

#include "trellis/core/Yaml.hpp"
#include "trellis/scene/SceneReading.hpp"

namespace trellis {

// Reads `urdf: {file, base_link, lidar_link, joints: {name: value or distribution}}` under the
// scene's `sensor:` map.
std::unique_ptr<SensorMount> readUrdfMount(YamlMap& sensor, const YAML::Node& node, const ReadContext& context);

}  // namespace trellis
