#pragma once
// Small RGB pictures of clouds (range images, bird's-eye views) and their PNG encoding, shared by
// the dataset previews and the evaluation report.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace trellis {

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

// How to paint one group of points in a bird's-eye view; groups are painted in list order, so
// the last ones (e.g. errors, or structure) are never hidden by the many points of earlier ones.
struct PointLayer {
  Rgb colour;
  int dotPx = 1;
};

// Top-down view centred on the origin of `points` (the sensor), +x right, +y up, faint rings
// every ringStep m, each labelled with its radius; the half-extent covers 99 % of the points,
// rounded up to ringStep. layerOf[i] indexes `layers`;
// points with layerOf[i] >= layers.size() are not drawn.
RgbImage birdsEyeImage(const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint8_t>& layerOf,
                       const std::vector<PointLayer>& layers, std::uint32_t sizePx = 800, double ringStep = 5.0);

// One pixel per (row, column) of an organized scan, each row repeated rowRepeat times; 0 picks a
// repeat that keeps the picture about 4:1 wide.
RgbImage rangeImage(std::uint32_t width, std::uint32_t height, const std::vector<Rgb>& colours,
                    std::uint32_t rowRepeat = 0);

// Two pictures next to each other, tops aligned, `gapPx` white columns between them.
RgbImage sideBySide(const RgbImage& left, const RgbImage& right, std::uint32_t gapPx = 8);

std::string cssColour(Rgb c);  // "#rrggbb"

// PNG bytes (libpng, 8-bit RGB). Throws trellis::Error if libpng fails.
std::vector<std::uint8_t> encodePng(const RgbImage& image);

}  // namespace trellis
