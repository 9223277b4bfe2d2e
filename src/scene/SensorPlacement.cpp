#include "trellis/scene/SensorPlacement.hpp"

#include <algorithm>
#include <cmath>

#include "trellis/core/Error.hpp"
#include "trellis/core/Rng.hpp"

namespace trellis {

Mat3 uniformRotation(CounterRng& rng) {
  Eigen::Quaterniond q;
  double norm = 0;
  do {
    q = Eigen::Quaterniond(rng.normal(), rng.normal(), rng.normal(), rng.normal());
    norm = q.norm();
  } while (norm < 1e-9);
  return Eigen::Quaterniond(q.coeffs() / norm).toRotationMatrix();
}

Mat3 tiltedRotation(CounterRng& rng, double maxTiltDeg) {
  // cos(tilt) uniform in [cos(max), 1] is uniform area on the cap.
  const double cosMax = std::cos(maxTiltDeg * M_PI / 180.0);
  const double tilt = std::acos(rng.uniform(cosMax, 1.0));
  const double towards = rng.uniform(0, 2 * M_PI);
  const double yaw = rng.uniform(0, 2 * M_PI);
  const Vec3 axis(-std::sin(towards), std::cos(towards), 0);
  return (Eigen::AngleAxisd(tilt, axis) * Eigen::AngleAxisd(yaw, Vec3::UnitZ())).matrix();
}

namespace {

Mat3 drawRotation(const SensorPlacement& placement, CounterRng& rng) {
  switch (placement.rotation) {
    case SensorRotation::kUniform: return uniformRotation(rng);
    case SensorRotation::kUpright: return Eigen::AngleAxisd(rng.uniform(0, 2 * M_PI), Vec3::UnitZ()).matrix();
    case SensorRotation::kFixed: return placement.fixedRotation;
    case SensorRotation::kTilted: return tiltedRotation(rng, placement.maxTiltDeg);
  }
  return Mat3::Identity();
}

// A stance on one of the four long faces of a member's envelope, chosen with probability
// proportional to face area: the sensor's z is the face's outward normal.
bool drawStance(const Scene& scene, CounterRng& rng, Pose& pose) {
  const SensorPlacement& placement = scene.placement;
  double total = 0;
  const Member* member = nullptr;
  for (const auto& m : scene.members)
    if (placement.allows(m)) {
      total += m.length * (m.halfSection.x() + m.halfSection.y());
      member = &m;
    }
  if (!(total > 0)) return false;
  double pick = rng.uniform(0, total);
  for (const auto& m : scene.members) {
    if (!placement.allows(m)) continue;
    pick -= m.length * (m.halfSection.x() + m.halfSection.y());
    if (pick <= 0) {
      member = &m;
      break;
    }
  }
  const Member& m = *member;
  // Faces +-depth axis have width halfSection.x (area ~ x), faces +-width axis have area ~ y.
  const double wx = m.halfSection.x(), wy = m.halfSection.y();
  const double u = rng.uniform(0, 2 * (wx + wy));
  const bool depthFace = u < 2 * wx;  // the face whose normal is the depth axis
  const double sign = (depthFace ? u : u - 2 * wx) < (depthFace ? wx : wy) ? 1.0 : -1.0;
  const Vec3 normal = sign * m.axes.col(depthFace ? 2 : 1);
  const double offset = depthFace ? m.halfSection.y() : m.halfSection.x();
  const double margin = std::min(0.49, placement.endMargin);
  const double along = rng.uniform(margin, 1.0 - margin) * m.length;
  const Vec3 across = m.axes.col(depthFace ? 1 : 2);
  const double acrossHalf = depthFace ? m.halfSection.x() : m.halfSection.y();
  Vec3 position = m.from + along * m.axes.col(0) + rng.uniform(-acrossHalf, acrossHalf) * across +
                  (offset + placement.mountHeight) * normal;
  for (int k = 0; k < 3; ++k) position[k] += rng.uniform(-placement.jitter, placement.jitter);
  Mat3 frame;
  frame.col(2) = normal;
  frame.col(0) = m.axes.col(0);
  frame.col(1) = normal.cross(frame.col(0));
  pose = Pose::Identity();
  pose.translation() = position;
  const double yaw = rng.uniform(0, 2 * M_PI);
  switch (placement.orientation) {
    case StanceOrientation::kFaceNormal: pose.linear() = frame * Eigen::AngleAxisd(yaw, Vec3::UnitZ()).matrix(); break;
    case StanceOrientation::kUpright: pose.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).matrix(); break;
    case StanceOrientation::kUniform: pose.linear() = uniformRotation(rng); break;
  }
  return true;
}

}  // namespace

Pose sampleSensorPose(const Scene& scene, std::uint64_t seed, std::uint64_t cloud, std::uint64_t attempt) {
  const SensorPlacement& placement = scene.placement;
  CounterRng rng(seed, cloud, RngPurpose::kSensorPose, attempt);
  constexpr int kAttempts = 100000;
  if (placement.mode == PlacementMode::kOnStructure && scene.members.empty())
    throw Error("scene '" + scene.name + "': sensor placement on_structure needs lattice or truss members");
  if (placement.mode == PlacementMode::kOnStructure &&
      std::none_of(scene.members.begin(), scene.members.end(), [&](const Member& m) { return placement.allows(m); }))
    throw Error("scene '" + scene.name + "': no member matches the sensor's 'members' (parts, roles, objects) in this "
                "draw; widen the filter");
  for (int draw = 0; draw < kAttempts; ++draw) {
    Pose pose = Pose::Identity();
    if (placement.mode == PlacementMode::kOnStructure) {
      drawStance(scene, rng, pose);
      // The member the robot stands on is a solid too; only other solids may block the stance.
      if (scene.blocked(pose.translation(), std::min(placement.clearance, placement.mountHeight * 0.5)))
        continue;
      return pose;
    }
    Vec3 position;
    for (int k = 0; k < 3; ++k) position[k] = rng.uniform(placement.regionMin[k], placement.regionMax[k]);
    if (placement.aboveGround && scene.groundHeight)
      position.z() += scene.groundHeight(position.x(), position.y());
    if (scene.blocked(position, placement.clearance)) continue;
    pose.translation() = position;
    pose.linear() = drawRotation(placement, rng);
    return pose;
  }
  throw Error("scene '" + scene.name + "': no sensor position found clear of every solid after " +
              std::to_string(kAttempts) + " draws; widen the sensor region or lower the clearance");
}

}  // namespace trellis
