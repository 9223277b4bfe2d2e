#pragma once
// The one table of class colours (README, "Pictures and class colours"): previews, the evaluation
// report, scene renders and the SemanticKITTI configs' color_map all paint class c with
// classColour(c); and the bird's-eye layers and legend entries that use it.
#include <array>
#include <cstdint>
#include <vector>

#include "trellis/core/Types.hpp"
#include "trellis/picture/Legend.hpp"
#include "trellis/picture/RgbImage.hpp"

namespace trellis {

// Indexed by SemanticClass; ids beyond the table are black.
Rgb classColour(std::uint32_t semanticClass);
inline Rgb classColour(SemanticClass c) { return classColour(static_cast<std::uint32_t>(c)); }

// Bird's-eye layers, one per class: ground first and structure last, so thin members stay
// visible over the ground; layerOfClass[c] indexes `layers` (255 for none, which is not drawn).
struct ClassLayers {
  std::vector<PointLayer> layers;
  std::array<std::uint8_t, kClassCount> layerOfClass;
};
ClassLayers classLayers();

// One legend entry per class marked present (never none), in class order.
std::vector<LegendEntry> classLegend(const std::array<bool, kClassCount>& present);

}  // namespace trellis
