#pragma once
// OUT/sensor-metadata.json: the recorded sensor's geometry in Ouster's metadata format, so that
// Ouster tools (and `trellis generate --sensor OUT/sensor-metadata.json`) read the dataset's
// beam table, pixel shifts and frames.
#include <filesystem>

#include "trellis/io/DatasetFolder.hpp"
#include "trellis/sensor/OusterMetadataWriter.hpp"

namespace trellis {

// Rebuilds the sensor from the dataset's recorded sensor file (as dataset.yaml holds it) and
// writes its metadata atomically (nothing when no sensor file is recorded); throws trellis::Error on a write failure.
void writeSensorMetadataFile(const std::filesystem::path& out, const DatasetInfo& dataset);

}  // namespace trellis
