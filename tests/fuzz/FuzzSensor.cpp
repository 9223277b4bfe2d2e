// Fuzz target: the sensor reader, a Trellis sensor YAML or Ouster metadata JSON (it dispatches on
// the content), then the destaggering every accepted sensor's rows go through.
#include "FuzzInput.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/sensor/SensorFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = trellis::fuzz::writeInput(data, size, "sensor.yaml");
  try {
    const trellis::SensorSpec spec = trellis::loadSensorFile(path);
    for (int row = 0; row < spec.beams(); ++row) {
      spec.destaggeredColumn(row, 0);
      spec.destaggeredColumn(row, spec.columns - 1);
    }
    spec.columnTimeNs(spec.columns - 1);
  } catch (const trellis::Error&) {
  }
  return 0;
}
