#pragma once
// The Embree 3 acceleration structure of a Scene, committed in robust mode so rays grazing thin
// lattice members and shared edges never slip through. World meshes become triangle geometries
// of the top-level scene; each MeshGroup becomes one child scene, built once and kept across
// update() calls, placed by RTC_GEOMETRY_TYPE_INSTANCE geometries. A fresh draw of a scene
// template therefore costs its small objects plus a top-level commit, not a rebuild.
#include <memory>
#include <unordered_map>
#include <vector>

#include <embree3/rtcore.h>

#include "trellis/scene/Scene.hpp"

namespace trellis {

class EmbreeScene {
 public:
  explicit EmbreeScene(const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Replaces the scene's content by `scene`'s. Child scenes of MeshGroups seen before (same
  // shared_ptr) are reused; groups no longer placed are kept for later draws.
  void update(const Scene& scene);

  RTCScene handle() const { return scene_; }
  // Labels and material of what a ray hit: `instanceId` is rayhit.hit.instID[0]
  // (RTC_INVALID_GEOMETRY_ID for a world mesh), `geometryId` is rayhit.hit.geomID.
  const Surface& surface(unsigned instanceId, unsigned geometryId) const {
    return instanceId == RTC_INVALID_GEOMETRY_ID ? top_[geometryId].surfaces[0]
                                                 : top_[instanceId].surfaces[geometryId];
  }
  // Embree reports Ng of instanced hits in the child's frame; this turns it into the world's.
  Eigen::Vector3f worldNormal(unsigned instanceId, const Eigen::Vector3f& normal) const {
    return instanceId == RTC_INVALID_GEOMETRY_ID ? normal : top_[instanceId].normalToWorld * normal;
  }

 private:
  struct Child {
    std::shared_ptr<const MeshGroup> group;  // keeps the pointer key unique while cached
    RTCScene scene = nullptr;
  };
  struct TopGeometry {
    std::vector<Surface> surfaces;  // one per child geometry (one for a world mesh)
    Eigen::Matrix3f normalToWorld = Eigen::Matrix3f::Identity();
  };

  RTCScene buildChild(const MeshGroup& group);
  void release();

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::unordered_map<const MeshGroup*, Child> children_;
  std::vector<TopGeometry> top_;
};

}  // namespace trellis
