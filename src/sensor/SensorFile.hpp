#pragma once
// Reads a sensor definition: a Trellis sensor YAML (sensors/README.md) or an Ouster metadata
// JSON as the sensor writes it (legacy FW 2.x flat layout, or the nested FW 2.4+/SDK layout).
#include <string>

#include <yaml-cpp/yaml.h>

#include "trellis/sensor/SensorSpec.hpp"

namespace trellis {

// Dispatches on content: a document with Ouster metadata keys is read as vendor metadata.
SensorSpec loadSensorFile(const std::string& path);
// A sensor file already in memory, as a dataset.yaml records it; `source` names it in errors.
// `metadataText` stands for the vendor metadata file a Trellis sensor YAML names (`metadata:`),
// so nothing is read from disk; a file naming one without it throws trellis::Error.
SensorSpec sensorFromText(const std::string& text, const std::string& source, const std::string& metadataText = "");
// The vendor metadata file a Trellis sensor YAML names, resolved beside it; "" when it names none
// (or is vendor metadata itself).
std::string sensorMetadataPath(const std::string& path);
// The same for a sensor file's text: the name as written (relative to the file); "" when none.
std::string sensorTextMetadataName(const std::string& text);
// The measurement model (noise, range, dropout...) is not in the metadata: it keeps `base`'s.
SensorSpec sensorFromOusterMetadata(const YAML::Node& root, const std::string& file,
                                    SensorSpec base = {});

}  // namespace trellis
