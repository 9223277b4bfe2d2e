#include "trellis/dataset/DatasetSensor.hpp"

#include "trellis/core/Error.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/sensor/SensorFile.hpp"

namespace trellis {

SensorSpec recordedSensor(const DatasetInfo& dataset) {
  if (dataset.sensorFile.empty()) throw Error("the dataset records no sensor file");
  return sensorFromText(dataset.sensorFile, dataset.sensorPath, dataset.sensorMetadataFile);
}

void writeSensorMetadataFile(const std::filesystem::path& out, const DatasetInfo& dataset) {
  if (dataset.sensorFile.empty()) return;
  writeFileAtomically((out / kSensorMetadataFile).string(), ousterMetadataJson(recordedSensor(dataset), dataset.tool));
}

}  // namespace trellis
