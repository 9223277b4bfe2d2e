#pragma once
// Writes a segmentation as a binary PCD with fields `x y z label` (float x3, uint32), same
// width/height/order as the input cloud, atomically (temp file in the same folder, then rename).
#include <cstdint>
#include <string>
#include <vector>

#include "core/LabelledCloud.hpp"

namespace trellis::segmenter {

// labels[i] is written for point i (no-return points keep NaN coordinates). Throws trellis::Error.
void writeLabelledPcd(const std::string& path, const LabelledCloud& cloud,
                      const std::vector<std::uint8_t>& labels);

}  // namespace trellis::segmenter
