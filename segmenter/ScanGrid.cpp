#include "trellis/segmenter/ScanGrid.hpp"

#include <algorithm>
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

// Real beam tables space rows unevenly around their mean (OS1-128: 0.26-0.39 deg around 0.335):
// without a table, the closest rows are taken to be this fraction of the mean spacing apart.
constexpr double kUnevenRows = 0.75;

double minimumSpacing(const std::vector<double>& elevationsDeg) {
  double spacing = 1e9;
  for (std::size_t r = 1; r < elevationsDeg.size(); ++r)
    spacing = std::min(spacing, std::fabs(elevationsDeg[r] - elevationsDeg[r - 1]) * M_PI / 180.0);
  return spacing;
}

// Spherical projection of the returns onto the grid. The scan's rays sit at a fixed phase within
// the pixel grid (its columns start at some encoder angle), so each axis is shifted by the
// circular mean of the points' fractional pixel coordinates before rounding - else rays on a bin
// edge scatter over two pixels.
void project(const LabelledCloud& cloud, ScanGrid& grid) {
  const std::size_t n = cloud.points.size();
  std::vector<Eigen::Vector2d> uv(n, Eigen::Vector2d::Zero());
  Eigen::Vector2d sinSum = Eigen::Vector2d::Zero(), cosSum = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (!cloud.hasReturn(i)) continue;
    const Eigen::Vector3f& p = cloud.points[i];
    const double elevation = std::atan2(p.z() - grid.lidarHeight, std::hypot(p.x(), p.y()) - grid.beamRadius);
    uv[i] = {(std::atan2(p.y(), p.x()) + M_PI) / (2 * M_PI) * grid.columns,
             (grid.topElevation - elevation) / grid.rowStep};
    for (int a = 0; a < 2; ++a) {
      sinSum[a] += std::sin(2 * M_PI * uv[i][a]);
      cosSum[a] += std::cos(2 * M_PI * uv[i][a]);
    }
  }
  Eigen::Vector2d phase;
  for (int a = 0; a < 2; ++a) phase[a] = std::atan2(sinSum[a], cosSum[a]) / (2 * M_PI);
  grid.pixelOf.assign(n, -1);
  grid.pointAt.assign(static_cast<std::size_t>(grid.rows) * static_cast<std::size_t>(grid.columns), -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!cloud.hasReturn(i)) continue;
    int c = static_cast<int>(std::lround(uv[i][0] - phase[0])) % grid.columns;
    if (c < 0) c += grid.columns;
    const int r = std::clamp(static_cast<int>(std::lround(uv[i][1] - phase[1])), 0, grid.rows - 1);
    const int pixel = r * grid.columns + c;
    grid.pixelOf[i] = pixel;
    int& held = grid.pointAt[static_cast<std::size_t>(pixel)];
    if (held < 0 || cloud.points[i].squaredNorm() < cloud.points[static_cast<std::size_t>(held)].squaredNorm())
      held = static_cast<int>(i);
  }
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
  const auto& table = cloud.scan.elevationsDeg;
  grid.topElevation = cloud.scan.known() && !table.empty()
                          ? *std::max_element(table.begin(), table.end()) * M_PI / 180.0
                          : 0.5 * grid.verticalFov;
  if (!grid.organized) project(cloud, grid);
  grid.minRowStep = cloud.scan.elevationsDeg.size() == static_cast<std::size_t>(grid.rows) && grid.rows > 1
                        ? minimumSpacing(cloud.scan.elevationsDeg)
                        : kUnevenRows * grid.rowStep;
  return grid;
}

}  // namespace trellis::segmenter
