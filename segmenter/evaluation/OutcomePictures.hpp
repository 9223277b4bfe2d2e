#pragma once
// Pictures of one cloud coloured by outcome: errors in red shades so they stand out, TP green,
// TN grey. A bird's-eye (top-down x-y) view for any cloud, a range image for organized scans.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "segmenter/evaluation/Metrics.hpp"

namespace trellis::eval {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct RgbImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> pixels;  // row-major RGB, row 0 at the top

  RgbImage(std::uint32_t w, std::uint32_t h, Rgb fill);
  void set(std::uint32_t x, std::uint32_t y, Rgb c) {
    const std::size_t at = (static_cast<std::size_t>(y) * width + x) * 3;
    pixels[at] = c.r, pixels[at + 1] = c.g, pixels[at + 2] = c.b;
  }
  Rgb get(std::uint32_t x, std::uint32_t y) const {
    const std::size_t at = (static_cast<std::size_t>(y) * width + x) * 3;
    return {pixels[at], pixels[at + 1], pixels[at + 2]};
  }
};

// The palette shared by the pictures and the report's legend.
Rgb outcomeColour(Outcome o);
std::string cssColour(Rgb c);

// Top-down view centred on the sensor, +x to the right, +y up, with faint rings every ringStep m.
// The half-extent covers 99 % of the returns, rounded up to ringStep.
RgbImage birdsEyeImage(const std::vector<Eigen::Vector3f>& points, const std::vector<Outcome>& outcomes,
                       std::uint32_t sizePx = 800, double ringStep = 5.0);

// One pixel per (row, column) of an organized scan, each row repeated rowRepeat times; 0 picks a
// repeat that keeps the picture about 4:1 wide (an OS1's 360 x 45 degrees at 512 x 128 pixels is
// already twice as tall per degree as it is wide, so 512 columns get no repeat, 2048 get 4).
RgbImage rangeImage(std::uint32_t width, std::uint32_t height, const std::vector<Outcome>& outcomes,
                    std::uint32_t rowRepeat = 0);

// PNG bytes (libpng, 8-bit RGB). Throws trellis::Error if libpng fails.
std::vector<std::uint8_t> encodePng(const RgbImage& image);

}  // namespace trellis::eval
