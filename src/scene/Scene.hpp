#pragma once
// A built scene: labelled triangle meshes for the ray caster, the solids a sensor may not be
// placed in, and where the sensor goes. Large meshes that many draws share (terrain, trees, mesh
// files) live in MeshGroups built once and are placed by transform, so a fresh draw only moves
// instances (Embree instancing) instead of rebuilding their BVHs.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "trellis/core/Types.hpp"

namespace trellis {

// Part ids: what role a triangle plays within its instance. Written to scene exports (PLY face
// property `part`); the PCD point fields do not carry them.
enum class Part : std::uint32_t {
  kNone = 0,
  kVertical = 1,    // lattice post / leg / chord
  kHorizontal = 2,  // lattice beam
  kDiagonal = 3,    // brace
  kJoint = 4,       // joint cube where members meet
  kTrunk = 5,
  kBranch = 6,
  kFoliage = 7,
  // Roles in the parametric families (masts, girders, scaffolds); legs, struts and braces use
  // 1, 2 and 3 whatever their direction.
  kTopChord = 8,
  kBottomChord = 9,
  kDeck = 10,      // deck cross beams and stringers
  kTransom = 11,   // scaffold tube across the bay
  kBoard = 12,     // scaffold board
  kAbutment = 13,  // block a girder rests on
  kArm = 14,       // a tower's cross-arm
};

// What a ray that hits a mesh reports.
struct Surface {
  SemanticClass semantic = SemanticClass::kOther;
  std::uint32_t instance = 0;
  float reflectivity = 0.5f;  // Lambertian reflectivity, 0..1
  std::uint32_t part = 0;     // a Part, or a user-given id
};

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from outside
  Surface surface;
};

// Meshes in their own frame, shared by every draw that places them.
struct MeshGroup {
  std::string name;
  std::vector<TriangleMesh> meshes;
};

// One placement of a MeshGroup. `instance` != 0 replaces the instance id of every mesh in it.
struct PlacedGroup {
  std::shared_ptr<const MeshGroup> group;
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();
  std::uint32_t instance = 0;
};

struct OrientedBox {
  Pose pose = Pose::Identity();  // box centre and axes in the world
  Vec3 halfExtents = Vec3::Zero();
  // True when p lies inside the box grown by `margin` on every side.
  bool contains(const Vec3& p, double margin) const;
  // Distance from p to the box surface, 0 inside.
  double distance(const Vec3& p) const;
  // Whether the two boxes share any volume (touching counts).
  bool overlaps(const OrientedBox& other) const;
};

// A straight lattice member, kept for placing a sensor on it (a climbing robot's stance).
struct Member {
  Vec3 from = Vec3::Zero();
  Mat3 axes = Mat3::Identity();  // columns: along the member, section width, section depth
  double length = 0;
  Eigen::Vector2d halfSection = Eigen::Vector2d::Zero();  // half width, half depth of the envelope
  std::uint32_t instance = 0;
  std::uint32_t part = 0;
  std::uint32_t owner = 0;  // 1 + the index of the scene template's object that drew it
};

enum class SensorRotation {
  kUniform,  // uniform on SO(3) (Shoemake's method), as a hand-held or tumbling sensor
  kUpright,  // z up, yaw uniform in [0, 2 pi)
  kFixed,    // exactly `fixedRotation`
  kTilted,   // z within `maxTiltDeg` of up (uniform on that spherical cap), yaw uniform
};

// How a sensor standing on a member is turned (on_structure).
enum class StanceOrientation {
  kFaceNormal,  // z along the face's outward normal, yaw about it uniform (a robot's body on the face)
  kUpright,     // z up, yaw uniform: gravity-upright on the member
  kUniform,     // uniform on SO(3)
};

enum class PlacementMode {
  kFree,         // anywhere in the region
  kOnStructure,  // standing on a member's face, as a climbing robot
};

struct SensorPlacement {
  PlacementMode mode = PlacementMode::kFree;
  Vec3 regionMin = Vec3(-1, -1, 1);
  Vec3 regionMax = Vec3(1, 1, 2);
  bool aboveGround = false;  // region z is measured from the ground under (x, y)
  SensorRotation rotation = SensorRotation::kUniform;
  Mat3 fixedRotation = Mat3::Identity();
  double maxTiltDeg = 0;
  double clearance = 0.1;  // metres kept from every solid
  // on_structure: height of the sensor above the face, position jitter (uniform +-), and the
  // fraction of each member's length kept clear at its ends.
  double mountHeight = 0.3;
  double jitter = 0.0;
  double endMargin = 0.1;
  StanceOrientation orientation = StanceOrientation::kFaceNormal;
  // Members a stance may use: by part id and by owning object (Member::owner); empty = any.
  std::vector<std::uint32_t> parts;
  std::vector<std::uint32_t> owners;
  bool allows(const Member& m) const;
};

struct Scene {
  std::string name;
  std::vector<TriangleMesh> meshes;  // world frame, rebuilt per draw (small objects)
  std::vector<PlacedGroup> placed;   // shared meshes placed by transform
  std::vector<OrientedBox> solids;
  std::vector<Member> members;
  // Height of the ground under (x, y); empty when the scene has no ground. Sensor poses below it
  // (plus clearance) are rejected.
  std::function<double(double, double)> groundHeight;
  // The height of the ground mesh as the scanner sees it (the terrain's triangles rather than the
  // smooth function they sample), where objects with `on_ground` rest; empty: groundHeight.
  std::function<double(double, double)> surfaceHeight;
  double surfaceAt(double x, double y) const { return surfaceHeight ? surfaceHeight(x, y) : groundHeight(x, y); }
  SensorPlacement placement;
  std::uint32_t nextInstance = 1;  // ids handed out by the builders, 0 = none

  // Whether a sensor at p would sit inside (or within `clearance` of) a solid or the ground.
  bool blocked(const Vec3& p, double clearance) const;
  // Triangles as the ray caster sees them (a placed group counts once per placement).
  std::size_t triangleCount() const;
  // Every mesh in the world frame, placed groups expanded (for export and tests).
  std::vector<TriangleMesh> worldMeshes() const;
  // World bounding box of meshes[firstMesh..] and placed[firstPlaced..] (empty when none).
  Eigen::AlignedBox3d bounds(std::size_t firstMesh = 0, std::size_t firstPlaced = 0) const;
};

}  // namespace trellis
