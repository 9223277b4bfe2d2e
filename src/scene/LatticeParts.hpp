#pragma once
// Part ids of lattice members by direction (Scene.hpp's Part), shared by lattices and trusses.
#include <string>
#include <vector>

#include "trellis/core/Types.hpp"

namespace trellis {

// kVertical for members within ~2.6 deg of vertical, kHorizontal within ~0.06 deg of level,
// else kDiagonal.
std::uint32_t partOf(const Vec3& from, const Vec3& to);

// Role words of part ids (scenes/README.md's table), for sensor member filters: leg -> 1, ...
struct PartRole {
  const char* word;
  std::uint32_t part;
};
const std::vector<PartRole>& partRoles();

}  // namespace trellis
