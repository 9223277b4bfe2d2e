#pragma once
// Keys for pictures: a boxed legend of colour swatches drawn into a picture, and a caption strip
// (swatches, then a line of text such as the scale) added below one.
#include <string>
#include <vector>

#include "trellis/picture/RgbImage.hpp"

namespace trellis {

struct LegendEntry {
  Rgb colour;
  std::string text;
};

// Pixels in [x0, x1) x [y0, y1), clipped to the picture.
void fillRect(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour);

// A light box with one swatch and label per entry, top-left corner at (x, y).
void drawLegend(RgbImage& image, int x, int y, const std::vector<LegendEntry>& entries);

// `picture` with a white strip below: the entries' swatches and labels left to right (wrapped to
// the picture's width), then `note` on a line of its own when not empty.
RgbImage withCaption(const RgbImage& picture, const std::vector<LegendEntry>& entries, const std::string& note);

}  // namespace trellis
