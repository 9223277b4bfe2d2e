#include "trellis/dataset/Previews.hpp"

#include <array>
#include <cmath>

#include "trellis/core/Types.hpp"

namespace trellis {

namespace {
// Indexed by SemanticClass; structure is the one colour that must pop out.
constexpr std::array<Rgb, kClassCount> kPalette = {{{236, 236, 236},  // none: light grey
                                                    {166, 134, 94},   // ground: earth brown
                                                    {220, 30, 30},    // structure: red
                                                    {240, 150, 20},   // parallelepiped: orange
                                                    {40, 140, 60},    // tree: green
                                                    {40, 90, 200},    // robot: blue
                                                    {130, 60, 160}}}; // other: purple
// Bird's-eye painting order: ground first, structure last.
constexpr std::array<std::uint32_t, 6> kPaintOrder = {1, 4, 6, 5, 3, 2};
}  // namespace

Rgb classColour(std::uint32_t semanticClass) {
  return semanticClass < kClassCount ? kPalette[semanticClass] : Rgb{0, 0, 0};
}

RgbImage classRangeImage(const Cloud& cloud) {
  std::vector<Rgb> colours(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    colours[i] = std::isfinite(cloud[i].x) ? classColour(cloud[i].label) : kPalette[0];
  return rangeImage(cloud.width, cloud.height, colours);
}

RgbImage classBirdsEyeImage(const Cloud& cloud, std::uint32_t sizePx) {
  std::vector<PointLayer> layers;
  std::array<std::uint8_t, kClassCount> layerOfClass;
  layerOfClass.fill(255);
  for (std::size_t k = 0; k < kPaintOrder.size(); ++k) {
    layers.push_back({kPalette[kPaintOrder[k]], kPaintOrder[k] == 1 ? 1 : 2});
    layerOfClass[kPaintOrder[k]] = static_cast<std::uint8_t>(k);
  }
  std::vector<Eigen::Vector3f> points(cloud.size());
  std::vector<std::uint8_t> layerOf(cloud.size(), 255);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    points[i] = cloud[i].getVector3fMap();
    if (std::isfinite(cloud[i].x) && cloud[i].label < kClassCount) layerOf[i] = layerOfClass[cloud[i].label];
  }
  return birdsEyeImage(points, layerOf, layers, sizePx, 5.0);
}

}  // namespace trellis
