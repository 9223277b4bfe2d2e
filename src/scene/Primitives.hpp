#pragma once
// Closed primitive solids appended to a mesh: trees and robot visuals are built from them.
#include "trellis/core/Rng.hpp"
#include "trellis/scene/Scene.hpp"

namespace trellis {

// A capped frustum from a (radius ra) to b (radius rb), `segments` sides; rb = 0 makes a cone.
void addFrustum(TriangleMesh& mesh, const Vec3& a, const Vec3& b, double ra, double rb, int segments);

// An icosphere (80 faces) of the given radii; vertex radii jittered by +-lumpiness (0 = smooth).
void addBlob(TriangleMesh& mesh, const Vec3& centre, const Vec3& radii, double lumpiness, CounterRng& rng);

}  // namespace trellis
