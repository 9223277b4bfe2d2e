#pragma once
// A sensor's geometry as Ouster sensor metadata JSON (the nested layout of firmware 2.4 and
// later), the format `--sensor` reads back (SensorFile.hpp): beam altitude and azimuth tables,
// the beam-origin ring, columns per frame, pixel shifts, the lidar-to-sensor transform and the
// lidar mode. Ouster's format holds no measurement model (noise, intensity, dropout, motion):
// reading this file back gives the same beam geometry with the default measurement model.
#include <string>

#include "trellis/sensor/SensorSpec.hpp"

namespace trellis {

// The file every dataset folder holds beside dataset.yaml.
inline constexpr const char* kSensorMetadataFile = "sensor-metadata.json";

// `generator` goes to sensor_info.image_rev (e.g. "trellis 0.1.0"; build_rev, the firmware, is
// v2.4.0, the first with this layout). Numbers are written in their shortest exact form, so
// reading the file back gives the same doubles.
std::string ousterMetadataJson(const SensorSpec& sensor, const std::string& generator);

}  // namespace trellis
