#include "trellis/scene/SceneExport.hpp"

#include <cstring>
#include <fstream>

#include "trellis/core/Error.hpp"

namespace trellis {

namespace {
template <typename T>
void put(std::ofstream& out, T value) {
  // PLY binary_little_endian; every supported target is little-endian already.
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}
// Each mesh has one surface, so its vertices carry its labels too, for viewers that show only
// vertex properties: CloudCompare loads no face properties, and loads a vertex property as a
// scalar field when it is named scalar_NAME (shown as NAME).
void putLabels(std::ofstream& out, const Surface& surface) {
  put<std::uint32_t>(out, static_cast<std::uint32_t>(surface.semantic));
  put<std::uint32_t>(out, surface.instance);
  put<std::uint32_t>(out, surface.part);
}
}  // namespace

void writeScenePly(const std::string& path, const Scene& scene) {
  const std::vector<TriangleMesh> meshes = scene.worldMeshes();
  std::size_t vertices = 0, faces = 0;
  for (const auto& m : meshes) {
    vertices += m.vertices.size();
    faces += m.triangles.size();
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot write the scene mesh");
  out << "ply\nformat binary_little_endian 1.0\n"
      << "comment trellis scene '" << scene.name << "'\n"
      << "comment label: 0 none 1 ground 2 structure 3 parallelepiped 4 tree 5 robot 6 other\n"
      << "comment part: 1 vertical 2 horizontal 3 diagonal 4 joint 5 trunk 6 branch 7 foliage\n"
      << "element vertex " << vertices << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "property uint scalar_label\nproperty uint scalar_instance\nproperty uint scalar_part\n"
      << "element face " << faces << "\nproperty list uchar int vertex_indices\n"
      << "property uint label\nproperty uint instance\nproperty uint part\nend_header\n";
  for (const auto& m : meshes)
    for (const auto& v : m.vertices) {
      put(out, v.x());
      put(out, v.y());
      put(out, v.z());
      putLabels(out, m.surface);
    }
  std::int32_t base = 0;
  for (const auto& m : meshes) {
    for (const auto& t : m.triangles) {
      put<std::uint8_t>(out, 3);
      for (int k = 0; k < 3; ++k) put<std::int32_t>(out, base + t[k]);
      putLabels(out, m.surface);
    }
    base += static_cast<std::int32_t>(m.vertices.size());
  }
  if (!out) throw Error(path + ": cannot write the scene mesh");
}

}  // namespace trellis
