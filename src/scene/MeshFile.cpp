#include "trellis/scene/MeshFile.hpp"

#include <filesystem>
#include <map>
#include <mutex>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "trellis/core/Error.hpp"

namespace trellis {

std::shared_ptr<const MeshGroup> loadMeshFile(const std::string& path, const Surface& surface) {
  // Cached by (path, labels): two objects naming one file share its child BVH in Embree.
  static std::mutex mutex;
  static std::map<std::tuple<std::string, std::uint32_t, float, std::uint32_t>, std::shared_ptr<const MeshGroup>> cache;
  const auto key = std::make_tuple(path, static_cast<std::uint32_t>(surface.semantic), surface.reflectivity, surface.part);
  std::lock_guard<std::mutex> lock(mutex);
  if (const auto found = cache.find(key); found != cache.end()) return found->second;

  if (!std::filesystem::exists(path)) throw Error(path + ": mesh file not found");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) throw Error(path + ": cannot read the mesh: " + importer.GetErrorString());
  auto group = std::make_shared<MeshGroup>();
  group->name = std::filesystem::path(path).filename().string();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    TriangleMesh mesh;
    mesh.surface = surface;
    mesh.vertices.reserve(in->mNumVertices);
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      mesh.vertices.emplace_back(in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z);
      if (!mesh.vertices.back().allFinite())
        throw Error(path + ": vertex " + std::to_string(v) + " of mesh " + std::to_string(m) +
                    " is not finite (NaN or infinite coordinates)");
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines have no surface
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= in->mNumVertices)
          throw Error(path + ": face " + std::to_string(f) + " of mesh " + std::to_string(m) + " names vertex " +
                      std::to_string(face.mIndices[k]) + " of " + std::to_string(in->mNumVertices));
      mesh.triangles.emplace_back(static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]),
                                  static_cast<int>(face.mIndices[2]));
    }
    if (!mesh.triangles.empty()) group->meshes.push_back(std::move(mesh));
  }
  if (group->meshes.empty()) throw Error(path + ": the mesh file holds no triangles");
  cache[key] = group;
  return group;
}

}  // namespace trellis
