#pragma once
// A built scene: labelled triangle meshes for the ray caster, the solids a sensor may not be
// placed in, and where the sensor goes.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/Types.hpp"

namespace trellis {

// What a ray that hits a mesh reports.
struct Surface {
  SemanticClass semantic = SemanticClass::kOther;
  std::uint32_t instance = 0;
  float reflectivity = 0.5f;  // Lambertian reflectivity, 0..1
};

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from outside
  Surface surface;
};

struct OrientedBox {
  Pose pose = Pose::Identity();  // box centre and axes in the world
  Vec3 halfExtents = Vec3::Zero();
  // True when p lies inside the box grown by `margin` on every side.
  bool contains(const Vec3& p, double margin) const;
};

enum class SensorRotation {
  kUniform,  // uniform on SO(3) (Shoemake's method), as a hand-held or tumbling sensor
  kUpright,  // z up, yaw uniform in [0, 2 pi)
  kFixed,    // exactly `fixedRotation`
};

struct SensorPlacement {
  Vec3 regionMin = Vec3(-1, -1, 1);
  Vec3 regionMax = Vec3(1, 1, 2);
  SensorRotation rotation = SensorRotation::kUniform;
  Mat3 fixedRotation = Mat3::Identity();
  double clearance = 0.1;  // metres kept from every solid
};

struct Scene {
  std::string name;
  std::vector<TriangleMesh> meshes;
  std::vector<OrientedBox> solids;
  // Height of the ground under (x, y); empty when the scene has no ground. Sensor poses below it
  // (plus clearance) are rejected.
  std::function<double(double, double)> groundHeight;
  SensorPlacement placement;
  std::uint32_t nextInstance = 1;  // ids handed out by the builders, 0 = none

  // Whether a sensor at p would sit inside (or within `clearance` of) a solid or the ground.
  bool blocked(const Vec3& p, double clearance) const;
  std::size_t triangleCount() const;
};

}  // namespace trellis
