#include "trellis/picture/RgbImage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <png.h>

#include "trellis/core/Error.hpp"
#include "trellis/picture/PixelFont.hpp"

namespace trellis {

namespace {

constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kRing{200, 218, 245};  // light blue, so rings never read as scan lines
constexpr Rgb kRingLabel{70, 100, 170};
// Light, so that the dark-red false negatives stand out in the sky of a range image too.
constexpr Rgb kNoReturnPixel{236, 236, 236};

void drawRings(RgbImage& image, double halfExtent, double ringStep) {
  const double centre = image.width / 2.0;
  const double pxPerM = image.width / (2.0 * halfExtent);
  for (double r = ringStep; r <= halfExtent * std::sqrt(2.0); r += ringStep) {
    const double radiusPx = r * pxPerM;
    const int steps = static_cast<int>(2.0 * M_PI * radiusPx) + 1;
    for (int s = 0; s < steps; ++s) {
      const double a = 2.0 * M_PI * s / steps;
      const double x = centre + radiusPx * std::cos(a), y = centre - radiusPx * std::sin(a);
      if (x >= 0 && y >= 0 && x < image.width && y < image.height) {
        image.set(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), kRing);
      }
    }
  }
}

// The scale: each ring's radius written just above where it crosses the +x axis.
void labelRings(RgbImage& image, double halfExtent, double ringStep) {
  const double centre = image.width / 2.0;
  const double pxPerM = image.width / (2.0 * halfExtent);
  for (double r = ringStep; r < halfExtent; r += ringStep) {
    char text[16];
    std::snprintf(text, sizeof text, "%g M", r);
    drawText(image, static_cast<int>(centre + r * pxPerM) + 3, static_cast<int>(centre) - 13, text, kRingLabel);
  }
}

}  // namespace

RgbImage::RgbImage(std::uint32_t w, std::uint32_t h, Rgb fill) : width(w), height(h) {
  pixels.resize(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t i = 0; i < pixels.size(); i += 3) {
    pixels[i] = fill.r, pixels[i + 1] = fill.g, pixels[i + 2] = fill.b;
  }
}

std::string cssColour(Rgb c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

RgbImage birdsEyeImage(const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint8_t>& layerOf,
                       const std::vector<PointLayer>& layers, std::uint32_t sizePx, double ringStep) {
  std::vector<double> reach;
  reach.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (layerOf[i] < layers.size()) reach.push_back(std::max(std::abs(points[i].x()), std::abs(points[i].y())));
  double p99 = ringStep;
  if (!reach.empty()) {
    const auto at = reach.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(reach.size() - 1));
    std::nth_element(reach.begin(), at, reach.end());
    p99 = *at;
  }
  const double halfExtent = std::max(ringStep, std::ceil(p99 / ringStep) * ringStep);

  RgbImage image(sizePx, sizePx, kBackground);
  drawRings(image, halfExtent, ringStep);
  const double pxPerM = sizePx / (2.0 * halfExtent);
  for (std::size_t layer = 0; layer < layers.size(); ++layer) {
    const int dot = layers[layer].dotPx;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (layerOf[i] != layer) continue;
      const double px = (points[i].x() + halfExtent) * pxPerM;
      const double py = (halfExtent - points[i].y()) * pxPerM;
      for (int dy = 0; dy < dot; ++dy) {
        for (int dx = 0; dx < dot; ++dx) {
          const double x = px + dx, y = py + dy;
          if (x >= 0 && y >= 0 && x < sizePx && y < sizePx) {
            image.set(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), layers[layer].colour);
          }
        }
      }
    }
  }
  labelRings(image, halfExtent, ringStep);
  // The sensor: a small black cross at the origin.
  const std::uint32_t c = sizePx / 2;
  for (std::uint32_t d = 0; d < 9 && c + d >= 4; ++d) {
    image.set(c + d - 4, c, {0, 0, 0});
    image.set(c, c + d - 4, {0, 0, 0});
  }
  return image;
}

RgbImage rangeImage(std::uint32_t width, std::uint32_t height, const std::vector<Rgb>& colours,
                    std::uint32_t rowRepeat) {
  if (static_cast<std::size_t>(width) * height != colours.size()) {
    throw Error("range image: " + std::to_string(width) + " x " + std::to_string(height) + " does not match " +
                std::to_string(colours.size()) + " points");
  }
  if (rowRepeat == 0) {
    rowRepeat = std::max<std::uint32_t>(1, (width + 2 * height) / std::max<std::uint32_t>(1, 4 * height));
  }
  RgbImage image(width, height * rowRepeat, kNoReturnPixel);
  for (std::uint32_t row = 0; row < height; ++row) {
    for (std::uint32_t col = 0; col < width; ++col) {
      const Rgb colour = colours[static_cast<std::size_t>(row) * width + col];
      for (std::uint32_t k = 0; k < rowRepeat; ++k) image.set(col, row * rowRepeat + k, colour);
    }
  }
  return image;
}

RgbImage sideBySide(const RgbImage& left, const RgbImage& right, std::uint32_t gapPx) {
  RgbImage out(left.width + gapPx + right.width, std::max(left.height, right.height), kBackground);
  for (std::uint32_t y = 0; y < left.height; ++y)
    for (std::uint32_t x = 0; x < left.width; ++x) out.set(x, y, left.get(x, y));
  for (std::uint32_t y = 0; y < right.height; ++y)
    for (std::uint32_t x = 0; x < right.width; ++x) out.set(left.width + gapPx + x, y, right.get(x, y));
  return out;
}

namespace {

void appendToVector(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flushNothing(png_structp) {}

// libpng's default handlers print; a library must not, so failures only longjmp back to writePng.
void failSilently(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void ignoreWarning(png_structp, png_const_charp) {}

// Kept apart from encodePng so that nothing with a destructor lives in the frame libpng may
// longjmp out of.
bool writePng(const RgbImage* image, std::vector<std::uint8_t>* out) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, failSilently, ignoreWarning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, appendToVector, flushNothing);
  png_set_IHDR(png, info, image->width, image->height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (std::uint32_t y = 0; y < image->height; ++y) {
    // libpng's API takes non-const rows even when writing.
    png_write_row(png, const_cast<png_bytep>(image->pixels.data() + static_cast<std::size_t>(y) * image->width * 3));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::vector<std::uint8_t> encodePng(const RgbImage& image) {
  if (image.width == 0 || image.height == 0) throw Error("PNG: empty image");
  std::vector<std::uint8_t> bytes;
  if (!writePng(&image, &bytes)) throw Error("PNG: libpng failed to encode a picture");
  return bytes;
}

}  // namespace trellis
