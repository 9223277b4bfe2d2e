#pragma once
// The Embree 3 acceleration structure of a Scene: one triangle geometry per mesh, committed in
// robust mode so rays grazing thin lattice members and shared edges never slip through.
#include <vector>

#include <embree3/rtcore.h>

#include "scene/Scene.hpp"

namespace trellis {

class EmbreeScene {
 public:
  explicit EmbreeScene(const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  // Labels and material of the mesh Embree reports as geomID.
  const Surface& surface(unsigned geometryId) const { return surfaces_[geometryId]; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<Surface> surfaces_;
};

}  // namespace trellis
