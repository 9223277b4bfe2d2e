#include "trellis/picture/ClassColours.hpp"

#include <array>

namespace trellis {

namespace {
// Structure is the one colour that must pop out; the classes that can stand in for it
// (parallelepipeds in the training scenes) are warm too, the rest cool or earthy.
constexpr std::array<Rgb, kClassCount> kPalette = {{{236, 236, 236},   // none: light grey
                                                    {166, 134, 94},    // ground: earth brown
                                                    {220, 30, 30},     // structure: red
                                                    {240, 150, 20},    // parallelepiped: orange
                                                    {40, 140, 60},     // tree: green
                                                    {40, 90, 200},     // robot: blue
                                                    {130, 60, 160}}};  // other: purple
}  // namespace

Rgb classColour(std::uint32_t semanticClass) {
  return semanticClass < kClassCount ? kPalette[semanticClass] : Rgb{0, 0, 0};
}

ClassLayers classLayers() {
  constexpr std::array<std::uint32_t, kClassCount - 1> kPaintOrder = {1, 4, 6, 5, 3, 2};
  ClassLayers result;
  result.layerOfClass.fill(255);
  for (std::size_t k = 0; k < kPaintOrder.size(); ++k) {
    // The many ground returns as single pixels, everything else 2 x 2 so it shows at this scale.
    result.layers.push_back({classColour(kPaintOrder[k]), kPaintOrder[k] == 1 ? 1 : 2});
    result.layerOfClass[kPaintOrder[k]] = static_cast<std::uint8_t>(k);
  }
  return result;
}

std::vector<LegendEntry> classLegend(const std::array<bool, kClassCount>& present) {
  std::vector<LegendEntry> entries;
  for (std::uint32_t c = 1; c < kClassCount; ++c)
    if (present[c]) entries.push_back({classColour(c), className(static_cast<SemanticClass>(c))});
  return entries;
}

}  // namespace trellis
