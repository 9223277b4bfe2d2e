#pragma once
// The scan grid the segmenter reasons in: how many rows and columns, how far apart, and where the
// beams start. Taken from what is known about the cloud, in this order: the sensor that made it
// (cloud.scan: a Trellis dataset's sensor), the cloud's own organized shape and points, and only
// for a dense cloud of unknown origin the config's `objects.rows/columns/vertical_fov_deg/
// lidar_height/beam_radius` (the grid it is projected onto). Never a sensor's constants in code.
#include <cstdint>
#include <vector>

#include "trellis/core/LabelledCloud.hpp"
#include "trellis/segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter {

struct ScanGrid {
  int rows = 0, columns = 0;
  bool organized = false;     // the cloud is this grid (else its points are projected onto it)
  double colStep = 0;         // rad between columns
  double rowStep = 0;         // rad between rows (mean over the field of view)
  double minRowStep = 0;      // rad: the closest two rows come (beams are not evenly spaced)
  double verticalFov = 0;     // rad spanned by the beams, first row to last
  double topElevation = 0;    // rad: the first row's elevation (tables are rarely centred on 0)
  double lidarHeight = 0;     // m: the beams' origin above the cloud frame's origin
  double beamRadius = 0;      // m: ...and off the rotation axis
  // A dense cloud's projection onto the grid (both empty when organized): the pixel of each
  // point (-1 = no return), and the point holding each pixel (-1 = empty; where points share a
  // pixel the nearest holds it).
  std::vector<int> pixelOf, pointAt;
  // Solid angle of one pixel (sr): converts range to the area a sample covers.
  double pixelSolidAngle() const { return colStep * rowStep; }
};

// The grid of `cloud`; a dense cloud is projected onto it (rows evenly over the field of view).
ScanGrid scanGridOf(const LabelledCloud& cloud, const ObjectConfig& fallback);

}  // namespace trellis::segmenter
