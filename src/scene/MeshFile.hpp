#pragma once
// Mesh files through assimp (OBJ, STL, PLY, DAE, glTF/GLB, and the rest assimp reads), loaded
// once per path and shared by every placement.
#include <memory>
#include <string>

#include "trellis/scene/Scene.hpp"

namespace trellis {

// Every mesh of the file, node transforms applied, triangulated, labelled `surface`. Throws
// trellis::Error "PATH: ..." when the file is missing, unreadable or holds no triangles.
std::shared_ptr<const MeshGroup> loadMeshFile(const std::string& path, const Surface& surface);

}  // namespace trellis
