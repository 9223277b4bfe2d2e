#pragma once
// The frame a cloud's points are written in (`trellis generate --frame`, dataset.yaml's frame):
// Ouster's sensor frame, Trellis's default, or the lidar frame the beams are defined in. The
// two differ by the sensor's lidarToSensor (ARCHITECTURE.md, "Sensor").
#include <string>

#include "trellis/core/Types.hpp"
#include "trellis/sensor/SensorSpec.hpp"

namespace trellis {

enum class PointFrame { kSensor, kLidar };

// "sensor" or "lidar"; throws trellis::Error naming `option` for anything else.
PointFrame pointFrameNamed(const std::string& name, const std::string& option);

// Takes lidar-frame points into `frame`: spec.lidarToSensor for the sensor frame (on an OS1 the
// beams then start 36.18 mm above the origin), the identity for the lidar frame.
Pose cloudFromLidar(const SensorSpec& spec, PointFrame frame);

}  // namespace trellis
