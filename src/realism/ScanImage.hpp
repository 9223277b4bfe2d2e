#pragma once
// One organized lidar scan as the realism statistics see it: a rows x columns image of range,
// reflectivity and near-IR, from a real sensor's PCD (ouster-ros / Ouster SDK fields) or a
// Trellis cloud. Formats stay at the edge: readScanImage is the only reader.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace trellis {

struct ScanImage {
  int rows = 0;     // row 0 = top beam
  int columns = 0;  // destaggered: one column per azimuth
  // Per pixel, row-major. rangeM 0 = no return; xyz NaN for no return.
  std::vector<float> rangeM;
  std::vector<Eigen::Vector3f> xyz;
  std::vector<float> reflectivity;  // empty when the cloud has no reflectivity field
  std::vector<float> nearIr;        // near_ir (SDK) or ambient (ouster-ros, Trellis); may be empty

  std::size_t at(int row, int column) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(column);
  }
  bool hasReturn(std::size_t i) const { return rangeM[i] > 0; }
};

// Reads an organized PCD. Range comes from its `range` field (mm, vendor convention) when present,
// else from |xyz|. Throws trellis::Error "PATH: what is wrong" for an unreadable or unorganized file.
ScanImage readScanImage(const std::string& path);

}  // namespace trellis
