#pragma once
// Per-pixel beam geometry in the lidar frame, exactly as the vendor's range-to-xyz table
// (ARCHITECTURE.md, "Sensor"): measurement column m fires at encoder angle 2*pi*(1 - m/W); beam
// `row` leaves its origin on the beam-origin ring (radius n, height z: beam_to_lidar_transform)
// towards altitude alt[row] and azimuth enc - az[row].
#include <vector>

#include <Eigen/Core>

#include "trellis/sensor/SensorSpec.hpp"

namespace trellis {

class BeamTable {
 public:
  explicit BeamTable(const SensorSpec& spec);

  int rows() const { return rows_; }
  int columns() const { return columns_; }
  // Where the beam leaves the sensor (on the beam-origin ring), lidar frame, metres.
  const Eigen::Vector3f& origin(int column) const {
    return origins_[static_cast<std::size_t>(column)];
  }
  // Unit direction of beam `row` fired at measurement column `column`, lidar frame.
  const Eigen::Vector3f& direction(int row, int column) const {
    return directions_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
                       static_cast<std::size_t>(column)];
  }
  // The vendor's reported range counts the beam-origin offset: range = distance along the beam
  // from its origin + this (hypot(n, z)), and the point is origin + (range - offset) * direction.
  float beamOriginOffset() const { return beamOrigin_; }

 private:
  int rows_;
  int columns_;
  float beamOrigin_;
  std::vector<Eigen::Vector3f> origins_;
  std::vector<Eigen::Vector3f> directions_;
};

}  // namespace trellis
