#pragma once
// Reads a sensor definition: a Trellis sensor YAML (sensors/README.md) or an Ouster metadata
// JSON as the sensor writes it (legacy FW 2.x flat layout, or the nested FW 2.4+/SDK layout).
#include <string>

#include <yaml-cpp/yaml.h>

#include "sensor/SensorSpec.hpp"

namespace trellis {

// Dispatches on content: a document with Ouster metadata keys is read as vendor metadata.
SensorSpec loadSensorFile(const std::string& path);
// The measurement model (noise, range, dropout...) is not in the metadata: it keeps `base`'s.
SensorSpec sensorFromOusterMetadata(const YAML::Node& root, const std::string& file,
                                    SensorSpec base = {});

}  // namespace trellis
