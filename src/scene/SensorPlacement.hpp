#pragma once
// Seeded sensor poses: a pure function of (scene, seed, cloud index).
#include <cstdint>

#include "scene/Scene.hpp"

namespace trellis {

// A rotation uniform on SO(3): a unit quaternion from four normal deviates (Shoemake / Marsaglia).
Mat3 uniformRotation(class CounterRng& rng);

// Draws positions in the placement region and rotations by its policy until the position is at
// least `clearance` from every solid; throws trellis::Error after many failed draws.
Pose sampleSensorPose(const Scene& scene, std::uint64_t seed, std::uint64_t cloud);

}  // namespace trellis
