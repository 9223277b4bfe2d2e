#pragma once
// A picture of a drawn scene: a perspective camera ray cast through the same Embree scene the
// scanner sees, each hit shaded by its facing and coloured by class, instance or part, the
// sensor's pose marked (its axes x red, y green, z blue) and a legend of what is in view.
#include <cstdint>
#include <string>

#include "trellis/picture/ClassColours.hpp"
#include "trellis/picture/RgbImage.hpp"
#include "trellis/raycast/EmbreeScene.hpp"

namespace trellis {

struct Camera {
  Vec3 eye = Vec3(12, -16, 9);
  Vec3 target = Vec3::Zero();
  Vec3 up = Vec3::UnitZ();   // kept upright on screen (must not be along the view)
  double fovDeg = 45;        // vertical field of view
  std::uint32_t width = 960, height = 720;
};

enum class RenderColour { kClass, kInstance, kPart };

struct RenderOptions {
  Camera camera;
  RenderColour colour = RenderColour::kClass;
  const Pose* sensor = nullptr;  // marked when set
  bool legend = true;
};

// A camera that frames everything but the ground, seen from the south-west and above.
Camera frameObjects(const Scene& scene, std::uint32_t width, std::uint32_t height);

RgbImage renderScene(const EmbreeScene& embree, const RenderOptions& options);

// The colours the picture uses, unshaded (a face seen head-on has exactly this colour): classes
// from the one class table (picture/ClassColours.hpp), instances and parts from idColour.
Rgb idColour(std::uint32_t id);  // instances and parts; 0 is grey
extern const Rgb kSky;

}  // namespace trellis
