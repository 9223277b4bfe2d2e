#pragma once
// The machine's floor for a scan: the same rays as Scanner::scan, precomputed, traced by a bare
// rtcIntersect1 loop with the same parallel split. `trellis bench scan` reports the scanner
// against it; benchmark code only, kept out of the generator's libraries.
#include <vector>

#include <embree3/rtcore.h>

#include "trellis/raycast/Scanner.hpp"

namespace trellis {

struct RayBatch {
  int columns = 0;
  int rows = 0;
  std::vector<RTCRayHit> rays;  // column-major: all rows of column 0, then column 1, ...
};

// The world-frame rays of one sweep from `sensorPose` (no motion, no divergence sub-rays).
RayBatch scanRays(const Scanner& scanner, const Pose& sensorPose);
// Traces every ray in place; returns how many hit.
std::size_t traceRays(const EmbreeScene& scene, RayBatch& batch);

}  // namespace trellis
