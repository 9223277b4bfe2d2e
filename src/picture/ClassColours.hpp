#pragma once
// The one table of class colours (README, "Class colours"): previews, the evaluation report,
// scene renders and the SemanticKITTI config's color_map all paint class c with classColour(c).
#include <cstdint>

#include "trellis/core/Types.hpp"
#include "trellis/picture/RgbImage.hpp"

namespace trellis {

// Indexed by SemanticClass; ids beyond the table are black.
Rgb classColour(std::uint32_t semanticClass);
inline Rgb classColour(SemanticClass c) { return classColour(static_cast<std::uint32_t>(c)); }

}  // namespace trellis
