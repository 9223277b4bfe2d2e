#pragma once
// Reads a scene YAML (scenes/README.md) into a built Scene; every problem is one
// "FILE:LINE: what is wrong" trellis::Error.
#include <string>

#include "scene/Scene.hpp"

namespace trellis {

Scene loadSceneFile(const std::string& path);

}  // namespace trellis
