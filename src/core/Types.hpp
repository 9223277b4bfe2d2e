#pragma once
#include <cstdint>

#include <Eigen/Geometry>

namespace trellis {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Pose = Eigen::Isometry3d;

// Trellis's semantic classes; written to every dataset so the numbering is never implicit.
enum class SemanticClass : std::uint32_t {
  kNone = 0,  // no return, or unlabelled
  kGround = 1,
  kStructure = 2,       // lattice member
  kParallelepiped = 3,  // stand-ins for structure in the paper's training scenes
  kTree = 4,
  kRobot = 5,  // the robot carrying the sensor
  kOther = 6,  // any other mesh
};

const char* className(SemanticClass c);
// Parses a class name ("structure") or returns false.
bool parseClassName(const char* name, SemanticClass& out);
constexpr int kClassCount = 7;

}  // namespace trellis
