#pragma once
// Where each return of a cloud sits in its sensor's organized grid (row 0 = top beam, columns in
// the cloud's column order): its own index in an organized cloud; in a dense cloud, row = ring and
// the column from the firing time t (each measurement column fires at its own time).
#include <cstdint>
#include <utility>

#include "trellis/core/Point.hpp"
#include "trellis/sensor/SensorSpec.hpp"

namespace trellis {

class ScanPixels {
 public:
  ScanPixels(SensorSpec sensor, bool destaggered) : sensor_(std::move(sensor)), destaggered_(destaggered) {}

  int rows() const { return sensor_.beams(); }
  int columns() const { return sensor_.columns; }
  // Row and column of point i of `cloud` (organized clouds: of any shape, by index).
  std::pair<std::uint16_t, std::uint16_t> of(const Cloud& cloud, std::size_t i) const;

 private:
  SensorSpec sensor_;
  bool destaggered_;
};

}  // namespace trellis
