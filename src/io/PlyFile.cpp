#include "trellis/io/PlyFile.hpp"

#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include <pcl/PCLPointField.h>

#include "trellis/core/Error.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/io/RawPcd.hpp"

namespace trellis {

namespace {

// PLY's name and the size of a PCD field type; {nullptr, 0} for a type PLY has no name for.
std::pair<const char*, std::size_t> plyType(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: return {"char", 1};
    case pcl::PCLPointField::UINT8: return {"uchar", 1};
    case pcl::PCLPointField::INT16: return {"short", 2};
    case pcl::PCLPointField::UINT16: return {"ushort", 2};
    case pcl::PCLPointField::INT32: return {"int", 4};
    case pcl::PCLPointField::UINT32: return {"uint", 4};
    case pcl::PCLPointField::FLOAT32: return {"float", 4};
    case pcl::PCLPointField::FLOAT64: return {"double", 8};
    default: return {nullptr, 0};
  }
}

// One PLY property: `bytes` bytes at `offset` of each point.
struct Property {
  std::string name;
  const char* type;
  std::uint32_t offset;
  std::size_t bytes;
};

}  // namespace

void writeCloudPly(const std::string& path, const pcl::PCLPointCloud2& cloud, const std::string& source) {
  const pcl::PCLPointField* x = findField(cloud, "x");
  if (!x || x->datatype != pcl::PCLPointField::FLOAT32) throw Error(source + ": has no float x field");
  std::vector<Property> properties;
  for (const pcl::PCLPointField& field : cloud.fields) {
    if (field.name == "_") continue;  // PCL's padding
    const auto [type, size] = plyType(field.datatype);
    if (!type) throw Error(source + ": field '" + field.name + "' has a type PLY cannot hold");
    // CloudCompare loads a vertex property as a scalar field when it is named scalar_NAME (and
    // shows it as NAME); x, y and z keep their names.
    const bool coordinate = field.name == "x" || field.name == "y" || field.name == "z";
    const std::string name = coordinate ? field.name : "scalar_" + field.name;
    for (std::uint32_t k = 0; k < field.count; ++k)
      properties.push_back({field.count == 1 ? name : name + "_" + std::to_string(k), type,
                            field.offset + static_cast<std::uint32_t>(k * size), size});
  }
  const bool organized = cloud.height > 1;
  const std::size_t points = static_cast<std::size_t>(cloud.width) * cloud.height;
  std::vector<std::size_t> returns;
  for (std::size_t i = 0; i < points; ++i) {
    float value;
    std::memcpy(&value, cloud.data.data() + i * cloud.point_step + x->offset, sizeof value);
    if (std::isfinite(value)) returns.push_back(i);
  }

  std::string header = "ply\nformat binary_little_endian 1.0\ncomment trellis cloud from " + source + "\n";
  if (organized)
    header += "comment organized " + std::to_string(cloud.height) + " rows x " + std::to_string(cloud.width) +
              " columns; row and column give each return's pixel\n";
  header += "element vertex " + std::to_string(returns.size()) + "\n";
  for (const Property& p : properties) header += std::string("property ") + p.type + " " + p.name + "\n";
  if (organized) header += "property ushort scalar_row\nproperty ushort scalar_column\n";
  header += "end_header\n";

  std::size_t vertexBytes = organized ? 4 : 0;
  for (const Property& p : properties) vertexBytes += p.bytes;
  std::string bytes = header;
  bytes.reserve(header.size() + returns.size() * vertexBytes);
  // PLY binary_little_endian; every supported target is little-endian already.
  for (const std::size_t i : returns) {
    const char* point = reinterpret_cast<const char*>(cloud.data.data() + i * cloud.point_step);
    for (const Property& p : properties) bytes.append(point + p.offset, p.bytes);
    if (organized) {
      const std::uint16_t pixel[2] = {static_cast<std::uint16_t>(i / cloud.width),
                                      static_cast<std::uint16_t>(i % cloud.width)};
      bytes.append(reinterpret_cast<const char*>(pixel), sizeof pixel);
    }
  }
  writeFileAtomically(path, bytes);
}

}  // namespace trellis
