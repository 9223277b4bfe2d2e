#include "segmenter/ScanGrid.hpp"

#include <cmath>

namespace trellis::segmenter {

namespace {

float elevationOf(const Eigen::Vector3f& p) { return std::atan2(p.z(), std::hypot(p.x(), p.y())); }

// The row spacing of an organized scan from its own points: the elevation span between the first
// and the last row holding a return (0 when fewer than two rows do).
double rowStepFromPoints(const LabelledCloud& cloud) {
  int firstRow = -1, lastRow = -1;
  float firstElevation = 0, lastElevation = 0;
  for (std::uint32_t r = 0; r < cloud.height; ++r)
    for (std::uint32_t c = 0; c < cloud.width; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cloud.width + c;
      if (!cloud.hasReturn(i)) continue;
      if (firstRow < 0) {
        firstRow = static_cast<int>(r);
        firstElevation = elevationOf(cloud.points[i]);
      }
      lastRow = static_cast<int>(r);
      lastElevation = elevationOf(cloud.points[i]);
      break;
    }
  if (lastRow <= firstRow) return 0;
  return std::fabs(static_cast<double>(firstElevation) - lastElevation) / (lastRow - firstRow);
}

}  // namespace

ScanGrid scanGridOf(const LabelledCloud& cloud, const ObjectConfig& fallback) {
  ScanGrid grid;
  const double fallbackFov = fallback.verticalFovDeg * M_PI / 180.0;
  grid.organized = cloud.organized();
  if (cloud.scan.known()) {
    grid.rows = cloud.scan.rows;
    grid.columns = cloud.scan.columns;
    grid.verticalFov = cloud.scan.verticalFov() > 0 ? cloud.scan.verticalFov() : fallbackFov;
    grid.lidarHeight = cloud.scan.lidarHeight;
    grid.beamRadius = cloud.scan.beamRadius;
    grid.rowStep = grid.rows > 1 ? grid.verticalFov / (grid.rows - 1) : grid.verticalFov;
  } else if (grid.organized) {
    grid.rows = static_cast<int>(cloud.height);
    grid.columns = static_cast<int>(cloud.width);
    const double measured = rowStepFromPoints(cloud);
    grid.rowStep = measured > 0 ? measured : fallbackFov / (grid.rows - 1);
    grid.verticalFov = grid.rowStep * (grid.rows - 1);
    grid.lidarHeight = fallback.lidarHeight;
    grid.beamRadius = fallback.beamRadius;
  } else {
    grid.rows = fallback.rows;
    grid.columns = fallback.columns;
    grid.verticalFov = fallbackFov;
    grid.rowStep = grid.rows > 1 ? fallbackFov / (grid.rows - 1) : fallbackFov;
    grid.lidarHeight = fallback.lidarHeight;
    grid.beamRadius = fallback.beamRadius;
  }
  // A dense cloud whose sensor is known is still projected; an organized cloud is its own grid.
  if (grid.organized) {
    grid.rows = static_cast<int>(cloud.height);
    grid.columns = static_cast<int>(cloud.width);
  }
  grid.colStep = 2.0 * M_PI / grid.columns;
  return grid;
}

}  // namespace trellis::segmenter
