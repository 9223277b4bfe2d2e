#pragma once
// SemanticKITTI layout: velodyne/NNNNNN.bin (float32 x y z remission per return) and
// labels/NNNNNN.label (uint32: class in the low 16 bits, instance in the high 16).
#include <string>

#include "trellis/core/Point.hpp"

namespace trellis {

// Writes both files for the cloud's returns (no-return pixels are skipped), atomically.
// Remission is the calibrated reflectivity scaled to 0..1 (reflectivity / 255).
void writeKittiFiles(const std::string& binPath, const std::string& labelPath, const Cloud& cloud);

}  // namespace trellis
