#pragma once
// Reads a labelled cloud from PCD in any layout users bring: Trellis's own (ouster-ros fields plus
// label/instance) and the ICINCO 2023 authors' (PointXYZL, PointXYZLNormal, PointXYZI with the
// label in intensity; 0 = ground/environment, > 0 = structure face id).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace trellis {

enum class CloudLayout {
  kTrellis,           // has `label` and `instance`: label is a SemanticClass id
  kAuthorsLabel,      // PointXYZL / PointXYZLNormal: label > 0 = structure
  kAuthorsIntensity,  // PointXYZI: intensity > 0 = structure
  kUnlabelled,        // only x y z (e.g. a real scan): no truth available
};

struct LabelledCloud {
  std::uint32_t width = 0;
  std::uint32_t height = 0;  // > 1 for an organized scan (rows = beams, row 0 = top)
  CloudLayout layout = CloudLayout::kUnlabelled;
  // One entry per pixel/point in file order; no-return pixels have NaN coordinates.
  std::vector<Eigen::Vector3f> points;
  // SemanticClass id per point (authors' layouts mapped: 0 -> ground, > 0 -> structure);
  // empty for kUnlabelled.
  std::vector<std::uint32_t> classes;
  std::vector<std::uint32_t> instances;  // Trellis layout only, else empty

  bool organized() const { return height > 1; }
  bool hasReturn(std::size_t i) const { return points[i].allFinite(); }
};

// Throws trellis::Error "PATH: what is wrong" for a missing, unreadable or field-less file.
LabelledCloud readLabelledCloud(const std::string& path);

}  // namespace trellis
