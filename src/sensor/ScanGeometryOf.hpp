#pragma once
// What a segmenter needs to know of the sensor that made a cloud (core/LabelledCloud.hpp's
// ScanGeometry), from the sensor's spec and the frame the cloud's points are in.
#include "trellis/core/LabelledCloud.hpp"
#include "trellis/core/Types.hpp"
#include "trellis/sensor/SensorSpec.hpp"

namespace trellis {

// `cloudFromLidar` takes lidar-frame points into the cloud's frame: spec.lidarToSensor for
// clouds in the Ouster sensor frame (Trellis's default; the beams start 36.18 mm above its
// origin on an OS1), the identity for clouds in the lidar frame (0 mm).
ScanGeometry scanGeometryOf(const SensorSpec& spec, const Pose& cloudFromLidar);

}  // namespace trellis
