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

}  // namespace trellis
