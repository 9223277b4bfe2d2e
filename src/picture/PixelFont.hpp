#pragma once
// A 3 x 5 pixel font (capitals, digits, a little punctuation) for legends and labels in pictures;
// lower-case letters are drawn as capitals.
#include <string>

#include "trellis/picture/RgbImage.hpp"

namespace trellis {

// Draws `text` with its top-left corner at (x, y), each font pixel `scale` image pixels; returns
// the x after the last glyph. Pixels outside the image are skipped.
int drawText(RgbImage& image, int x, int y, const std::string& text, Rgb colour, int scale = 2);
int textWidth(const std::string& text, int scale = 2);

}  // namespace trellis
