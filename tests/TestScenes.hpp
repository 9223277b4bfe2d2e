#pragma once
// Small scenes and sensors built in code, shared by the generator's tests.
#include "trellis/scene/Builders.hpp"
#include "trellis/sensor/SensorSpec.hpp"

namespace trellis::test {

// A noiseless, ideal sensor: beams leave the rotation axis, lidar frame = sensor frame, no
// quantization, no range gate beyond [0, maxRange].
inline SensorSpec idealSensor(int beams = 128, int columns = 512, double maxRange = 300.0) {
  SensorSpec s;
  s.altitudeDeg = uniformAltitudes(beams, 22.5, -22.5);
  s.azimuthDeg.assign(static_cast<std::size_t>(beams), 0.0);
  s.pixelShiftByRow.assign(static_cast<std::size_t>(beams), 0);
  s.beamOriginM = 0;
  s.columns = columns;
  s.minRange = 0;
  s.maxRange = maxRange;
  s.rangeNoiseSigma = 0;
  s.rangeResolution = 0;
  return s;
}

inline Scene groundOnly(double size = 1000.0) {
  Scene scene;
  addGroundPlane(scene, {size, size}, 0.0, 0.3f);
  return scene;
}

inline Pose poseAt(const Vec3& position, const Mat3& rotation = Mat3::Identity()) {
  Pose pose = Pose::Identity();
  pose.translation() = position;
  pose.linear() = rotation;
  return pose;
}

}  // namespace trellis::test
