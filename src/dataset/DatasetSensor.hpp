#pragma once
// The sensor a dataset was made with, as its dataset.yaml records it, and OUT/sensor-metadata.json:
// that sensor's geometry in Ouster's metadata format, so that Ouster tools (and `trellis generate
// --sensor OUT/sensor-metadata.json`) read the dataset's beam table, pixel shifts and frames.
#include <filesystem>

#include "trellis/io/DatasetFolder.hpp"
#include "trellis/sensor/OusterMetadataWriter.hpp"
#include "trellis/sensor/SensorSpec.hpp"

namespace trellis {

// Rebuilt from the recorded sensor file (and the vendor metadata it names); throws
// trellis::Error when the dataset records none.
SensorSpec recordedSensor(const DatasetInfo& dataset);

// Writes the recorded sensor's metadata atomically (nothing when no sensor file is recorded: a
// run made in code, as in the dataset tests); throws trellis::Error on a write failure.
void writeSensorMetadataFile(const std::filesystem::path& out, const DatasetInfo& dataset);

}  // namespace trellis
