#pragma once
// One interface over the two implementations of the ICINCO 2023 segmenter:
//   reference - PCL's own classes stage by stage, as the authors ran it;
//   fast      - the same stages over flat arrays sharing one neighbour structure (range image for
//               organized scans, one kd-tree otherwise).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "trellis/core/LabelledCloud.hpp"
#include "trellis/segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter {

struct StageTime {
  std::string stage;  // voxel, ransac, split, normals, region_growing, cluster_test, flood, objects, feet, density
  double ms = 0;
};

struct SegmentResult {
  // 1 = predicted structure, 0 = not; one entry per input point in input order (no return -> 0).
  std::vector<std::uint8_t> structure;
  std::vector<StageTime> stages;  // steady_clock, segmenter only (no I/O)
  double totalMs = 0;
  bool groundFound = false;
  Eigen::Vector4f ground = Eigen::Vector4f::Zero();  // n.x n.y n.z d with |n| = 1, n.p + d = 0
};

class Segmenter {
 public:
  explicit Segmenter(SegmenterConfig config) : config_(std::move(config)) {}
  virtual ~Segmenter() = default;
  // Thread-safe: keeps no state between calls, so one instance serves many clouds in parallel.
  virtual SegmentResult segment(const LabelledCloud& cloud) const = 0;
  const SegmenterConfig& config() const { return config_; }

 protected:
  SegmenterConfig config_;
};

std::unique_ptr<Segmenter> makeSegmenter(const SegmenterConfig& config);

}  // namespace trellis::segmenter
