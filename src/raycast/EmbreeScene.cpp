#include "raycast/EmbreeScene.hpp"

#include <cstring>
#include <string>

#include "core/Error.hpp"

namespace trellis {

namespace {
void throwOnDeviceError(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE)
    throw Error(std::string("Embree failed to ") + what + " (error " +
                std::to_string(static_cast<int>(code)) + ")");
}
}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw Error("Embree could not create a device (CPU lacks SSE2?)");
  try {
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    for (const auto& mesh : scene.meshes) {
      RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
          geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
          mesh.vertices.size()));
      auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
          geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
          mesh.triangles.size()));
      throwOnDeviceError(device_, "allocate mesh buffers");
      for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        std::memcpy(vertices + 3 * i, mesh.vertices[i].data(), 3 * sizeof(float));
      for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) indices[3 * i + static_cast<std::size_t>(k)] =
            static_cast<unsigned>(mesh.triangles[i][k]);
      rtcCommitGeometry(geometry);
      const unsigned id = rtcAttachGeometry(scene_, geometry);
      rtcReleaseGeometry(geometry);
      if (id >= surfaces_.size()) surfaces_.resize(id + 1);
      surfaces_[id] = mesh.surface;
    }
    rtcCommitScene(scene_);
    throwOnDeviceError(device_, "build the scene");
  } catch (...) {
    if (scene_) rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
    throw;
  }
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

}  // namespace trellis
