#include "trellis/raycast/EmbreeScene.hpp"

#include <cstring>
#include <string>

#include "trellis/core/Error.hpp"

namespace trellis {

namespace {

void throwOnDeviceError(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE)
    throw Error(std::string("Embree failed to ") + what + " (error " +
                std::to_string(static_cast<int>(code)) + ")");
}

RTCScene newScene(RTCDevice device) {
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  return scene;
}

// Attaches one triangle mesh; returns its geomID in `scene`.
unsigned attachMesh(RTCDevice device, RTCScene scene, const TriangleMesh& mesh) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
  throwOnDeviceError(device, "allocate mesh buffers");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    std::memcpy(vertices + 3 * i, mesh.vertices[i].data(), 3 * sizeof(float));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      indices[3 * i + static_cast<std::size_t>(k)] = static_cast<unsigned>(mesh.triangles[i][k]);
  rtcCommitGeometry(geometry);
  const unsigned id = rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  return id;
}

}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw Error("Embree could not create a device (CPU lacks SSE2?)");
  try {
    update(scene);
  } catch (...) {
    release();
    throw;
  }
}

EmbreeScene::~EmbreeScene() { release(); }

void EmbreeScene::release() {
  if (scene_) rtcReleaseScene(scene_);
  scene_ = nullptr;
  for (auto& entry : children_) rtcReleaseScene(entry.second.scene);
  children_.clear();
  if (device_) rtcReleaseDevice(device_);
  device_ = nullptr;
}

RTCScene EmbreeScene::buildChild(const MeshGroup& group) {
  RTCScene child = newScene(device_);
  for (const auto& mesh : group.meshes) attachMesh(device_, child, mesh);
  rtcCommitScene(child);
  throwOnDeviceError(device_, "build a shared mesh");
  return child;
}

void EmbreeScene::update(const Scene& scene) {
  // A new top-level scene each draw: with only small meshes and instances in it, building it
  // afresh is as cheap as detaching, and it leaves no stale geometry behind.
  if (scene_) rtcReleaseScene(scene_);
  scene_ = newScene(device_);
  top_.clear();
  auto slot = [this](unsigned id) -> TopGeometry& {
    if (id >= top_.size()) top_.resize(id + 1);
    return top_[id];
  };
  for (const auto& mesh : scene.meshes) {
    if (mesh.triangles.empty()) continue;
    slot(attachMesh(device_, scene_, mesh)).surfaces = {mesh.surface};
  }
  for (const auto& placed : scene.placed) {
    if (!placed.group || placed.group->meshes.empty()) continue;
    auto found = children_.find(placed.group.get());
    if (found == children_.end())
      found = children_.emplace(placed.group.get(), Child{placed.group, buildChild(*placed.group)}).first;
    RTCGeometry instance = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(instance, found->second.scene);
    rtcSetGeometryTimeStepCount(instance, 1);
    const Eigen::Matrix<float, 3, 4> xfm = placed.transform.matrix().topRows<3>().cast<float>();
    rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm.data());
    rtcCommitGeometry(instance);
    const unsigned id = rtcAttachGeometry(scene_, instance);
    rtcReleaseGeometry(instance);
    TopGeometry& top = slot(id);
    top.normalToWorld = placed.transform.linear().inverse().transpose().cast<float>();
    for (const auto& mesh : placed.group->meshes) {
      Surface surface = mesh.surface;
      if (placed.instance != 0) surface.instance = placed.instance;
      top.surfaces.push_back(surface);
    }
  }
  if (top_.empty()) top_.resize(1);  // surface() stays defined for an empty scene
  rtcCommitScene(scene_);
  throwOnDeviceError(device_, "build the scene");
}

}  // namespace trellis
