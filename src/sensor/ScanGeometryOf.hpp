#pragma once
// What a segmenter needs to know of the sensor that made a cloud (core/LabelledCloud.hpp's
// ScanGeometry), from the sensor's spec and the frame the cloud's points are in.
#include "trellis/core/LabelledCloud.hpp"
#include "trellis/sensor/PointFrame.hpp"
#include "trellis/sensor/SensorSpec.hpp"

namespace trellis {

// The beams' height above the cloud's origin follows the frame (PointFrame.hpp, cloudFromLidar).
ScanGeometry scanGeometryOf(const SensorSpec& spec, PointFrame frame);

}  // namespace trellis
