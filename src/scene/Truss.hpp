#pragma once
// Parametric trusses (the successor papers' test structures, ARCHITECTURE.md, "Scenes"): nx x ny x nz cubic
// cells of side `nodeLength`, bars of square section `barWidth`, a joint cube of the bar width at
// every node; `crossed` adds diagonal braces on the vertical faces.
#include <vector>

#include "trellis/core/Types.hpp"

namespace trellis {

enum class Bracing { kNone, kDiagonal, kX };  // none, one alternating diagonal per face, both

struct TrussSpec {
  int nx = 2, ny = 2, nz = 3;
  double nodeLength = 2.0;
  double barWidth = 0.15;
  Bracing bracing = Bracing::kNone;
  bool outerFacesOnly = true;  // braces on the outside faces only, as a lattice tower
};

struct TrussBar {
  Vec3 from, to;
  std::uint32_t part;
};

struct TrussGeometry {
  std::vector<TrussBar> bars;
  std::vector<Vec3> joints;  // node centres
};

// Truss frame: footprint centred on the origin, base nodes at z = 0. Orthogonal bars end at the
// joint cubes' faces; braces run node centre to node centre (their ends hide inside the cubes).
TrussGeometry trussGeometry(const TrussSpec& spec);

}  // namespace trellis
