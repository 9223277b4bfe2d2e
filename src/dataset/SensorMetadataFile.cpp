#include "trellis/dataset/SensorMetadataFile.hpp"

#include "trellis/io/AtomicFile.hpp"
#include "trellis/sensor/SensorFile.hpp"

namespace trellis {

void writeSensorMetadataFile(const std::filesystem::path& out, const DatasetInfo& dataset) {
  // A run made in code without a sensor file (the dataset tests) has no geometry to describe.
  if (dataset.sensorFile.empty()) return;
  const SensorSpec sensor = sensorFromText(dataset.sensorFile, dataset.sensorPath, dataset.sensorMetadataFile);
  writeFileAtomically((out / kSensorMetadataFile).string(), ousterMetadataJson(sensor, dataset.tool));
}

}  // namespace trellis
