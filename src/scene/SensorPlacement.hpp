#pragma once
// Seeded sensor poses: a pure function of (scene, seed, cloud index).
#include <cstdint>

#include "trellis/scene/Scene.hpp"

namespace trellis {

// A rotation uniform on SO(3): a unit quaternion from four normal deviates (Shoemake / Marsaglia).
Mat3 uniformRotation(class CounterRng& rng);

// z within maxTiltDeg of up, uniform over that spherical cap, yaw uniform in [0, 2 pi).
Mat3 tiltedRotation(class CounterRng& rng, double maxTiltDeg);

// Draws poses by the scene's placement until one is at least `clearance` from every solid and
// above the ground; throws trellis::Error after many failed draws.
//  - free: position uniform in the region (z above the ground there if `aboveGround`);
//  - on_structure: a point on a face of a member, raised by the mount height along the face's
//    outward normal, jittered; the sensor's z axis is that normal, its yaw about it uniform.
// `attempt` > 0 draws from a further stream, for callers that reject a pose for reasons of
// their own (a robot's lidar inside a solid).
Pose sampleSensorPose(const Scene& scene, std::uint64_t seed, std::uint64_t cloud, std::uint64_t attempt = 0);

}  // namespace trellis
