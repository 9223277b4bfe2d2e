#pragma once
// Turns a sensor pose in a scene into one labelled scan: casts every (beam, column) ray with
// Embree and applies the measurement model of the SensorSpec (noise, quantization, range gate,
// intensity, ambient, dropout, divergence and footprint, first and second return, motion). Every
// random draw is keyed by (seed, cloud, row, column), so the scan is identical whatever the
// thread count.
#include <cstdint>
#include <optional>
#include <string>

#include "trellis/core/Point.hpp"
#include "trellis/raycast/EmbreeScene.hpp"
#include "trellis/sensor/BeamTable.hpp"
#include "trellis/sensor/PointFrame.hpp"
#include "trellis/sensor/SensorSpec.hpp"

namespace trellis {

enum class CloudLayoutKind { kOrganized, kDense };  // rows x columns with NaN holes, or returns only
enum class ColumnOrder { kDestaggered, kStaggered }; // one column per azimuth, or as fired

struct ScanOptions {
  PointFrame frame = PointFrame::kSensor;  // Ouster "sensor" frame (default) or lidar frame
  CloudLayoutKind layout = CloudLayoutKind::kOrganized;
  ColumnOrder order = ColumnOrder::kDestaggered;
};
// From the names users write (`trellis generate --frame/--layout/--order`, trellis.Generator's
// keywords, the values dataset.yaml records); throws trellis::Error naming the option as
// `optionPrefix` + "frame" and so on ("--" on the command line, "" in Python).
ScanOptions scanOptionsNamed(const std::string& frame, const std::string& layout, const std::string& order,
                             const std::string& optionPrefix);

// One scan's returns. With a dual-return profile (SensorSpec::profile) `second` holds each pixel's
// second return, laid out as `first` (the same pixel order, NaN where a pixel has none); as
// ouster-ros, which publishes it as a second cloud (`points2`) with the same fields, the near-IR
// (`ambient`) shared by both returns of a pixel.
struct ScanReturns {
  Cloud first;
  std::optional<Cloud> second;
};

class Scanner {
 public:
  explicit Scanner(SensorSpec spec);

  const SensorSpec& spec() const { return spec_; }
  const BeamTable& beams() const { return beams_; }

  // `sensorPose` is the sensor frame in the world at the start of the sweep.
  ScanReturns scanReturns(const EmbreeScene& scene, const Pose& sensorPose, std::uint64_t seed,
                          std::uint64_t cloudIndex, const ScanOptions& options = {}) const;
  // The first return only.
  Cloud scan(const EmbreeScene& scene, const Pose& sensorPose, std::uint64_t seed,
             std::uint64_t cloudIndex, const ScanOptions& options = {}) const {
    return scanReturns(scene, sensorPose, seed, cloudIndex, options).first;
  }

 private:
  SensorSpec spec_;
  BeamTable beams_;
};

}  // namespace trellis
