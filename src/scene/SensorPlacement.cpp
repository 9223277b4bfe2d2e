#include "scene/SensorPlacement.hpp"

#include <cmath>

#include "core/Error.hpp"
#include "core/Rng.hpp"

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

Pose sampleSensorPose(const Scene& scene, std::uint64_t seed, std::uint64_t cloud) {
  const SensorPlacement& placement = scene.placement;
  CounterRng rng(seed, cloud, RngPurpose::kSensorPose);
  constexpr int kAttempts = 100000;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    Vec3 position;
    for (int k = 0; k < 3; ++k)
      position[k] = rng.uniform(placement.regionMin[k], placement.regionMax[k]);
    if (scene.blocked(position, placement.clearance)) continue;
    Pose pose = Pose::Identity();
    pose.translation() = position;
    switch (placement.rotation) {
      case SensorRotation::kUniform: pose.linear() = uniformRotation(rng); break;
      case SensorRotation::kUpright:
        pose.linear() = Eigen::AngleAxisd(rng.uniform(0, 2 * M_PI), Vec3::UnitZ()).matrix();
        break;
      case SensorRotation::kFixed: pose.linear() = placement.fixedRotation; break;
    }
    return pose;
  }
  throw Error("scene '" + scene.name + "': no sensor position found clear of every solid after " +
              std::to_string(kAttempts) + " draws; widen the sensor region or lower the clearance");
}

}  // namespace trellis
