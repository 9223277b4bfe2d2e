#pragma once
// Reads a scene YAML (scenes/README.md); every problem is one "FILE:LINE: what is wrong"
// trellis::Error.
#include <string>

#include "trellis/scene/SceneTemplate.hpp"

namespace trellis {

// The template: shared meshes built, distributions kept. Draw it once per cloud.
SceneTemplate loadSceneTemplate(const std::string& path);

// The scene of cloud 0 at seed 0 (what a scene without distributions always is).
Scene loadSceneFile(const std::string& path);

}  // namespace trellis
