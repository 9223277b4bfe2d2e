#pragma once
// The cloud the segmenter and the evaluator consume: points in file order with their truth, and
// what is known of the scan that made them. Plain data; io/CloudReader fills it from a PCD.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace trellis {

// Which label convention the file carried.
enum class LabelConvention {
  kTrellis,           // has `label` and `instance`: label is a SemanticClass id
  kAuthorsLabel,      // PointXYZL / PointXYZLNormal: label > 0 = structure
  kAuthorsIntensity,  // PointXYZI: intensity > 0 = structure
  kUnlabelled,        // only x y z (e.g. a real scan): no truth available
};

// The scanning sensor's grid, where it is known (a Trellis dataset's sensor, or a config): a
// spinning lidar with `rows` beams over `columns` azimuth steps per revolution. Consumers fall
// back to what an organized cloud's own shape and points tell, never to a fixed sensor.
struct ScanGeometry {
  int rows = 0;                      // 0 = unknown
  int columns = 0;
  std::vector<double> elevationsDeg; // per row, row 0 = top; empty = unknown
  double lidarHeight = 0;            // m: the beams' origin above the cloud's frame origin
  double beamRadius = 0;             // m: ...and off the rotation axis
  bool known() const { return rows > 0 && columns > 0; }
  // The vertical field of view spanned by the beams, rad (0 when unknown).
  double verticalFov() const;
};

struct LabelledCloud {
  std::uint32_t width = 0;
  std::uint32_t height = 0;  // > 1 for an organized scan (rows = beams, row 0 = top)
  LabelConvention labels = LabelConvention::kUnlabelled;
  // One entry per pixel/point in file order; no-return pixels have NaN coordinates.
  std::vector<Eigen::Vector3f> points;
  // SemanticClass id per point (authors' layouts mapped: 0 -> ground, > 0 -> structure);
  // empty for kUnlabelled.
  std::vector<std::uint32_t> classes;
  std::vector<std::uint32_t> instances;  // Trellis layout only, else empty
  ScanGeometry scan;                     // what made the cloud, where known

  // Organized: one point per pixel of a rows x columns grid, in row-major order.
  bool organized() const {
    return height > 1 && static_cast<std::size_t>(width) * height == points.size();
  }
  bool hasReturn(std::size_t i) const { return points[i].allFinite(); }
};

}  // namespace trellis
