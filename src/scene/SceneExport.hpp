#pragma once
// A built scene as one mesh file with per-face labels, to look at in CloudCompare or Blender:
// binary little-endian PLY, vertex x y z (float) plus uint scalar_label (class), scalar_instance
// and scalar_part (CloudCompare's name for scalar fields), and face vertex_indices with uint
// label, instance and part (vertices of one mesh share its labels).
#include <string>

#include "trellis/scene/Scene.hpp"

namespace trellis {

// Throws trellis::Error "PATH: cannot write ..." on failure.
void writeScenePly(const std::string& path, const Scene& scene);

}  // namespace trellis
