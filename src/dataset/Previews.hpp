#pragma once
// Quick-look pictures of a labelled cloud, coloured by class: the range image (organized clouds)
// and a bird's-eye view.
#include <cstdint>
#include <vector>

#include "trellis/core/Point.hpp"
#include "trellis/picture/RgbImage.hpp"

namespace trellis {

Rgb classColour(std::uint32_t semanticClass);
// Rows x columns, one pixel per beam and column; requires an organized cloud.
RgbImage classRangeImage(const Cloud& cloud);
// Top-down, structure painted last so thin members stay visible over the ground.
RgbImage classBirdsEyeImage(const Cloud& cloud, std::uint32_t sizePx = 600);

}  // namespace trellis
