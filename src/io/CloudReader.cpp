#include "io/CloudReader.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include "core/Error.hpp"
#include "core/Types.hpp"

namespace trellis {

namespace {

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& cloud, const char* name) {
  for (const auto& f : cloud.fields)
    if (f.name == name) return &f;
  return nullptr;
}

// Reads one scalar of any PCD type as double, so layouts that store labels as float still work.
double readScalar(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: { std::int8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::UINT8: return *p;
    case pcl::PCLPointField::INT16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::UINT16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::INT32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::UINT32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT32: { float v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT64: { double v; std::memcpy(&v, p, 8); return v; }
    default: return std::nan("");
  }
}

std::uint32_t structureIfPositive(double raw) {
  return static_cast<std::uint32_t>(raw > 0 ? SemanticClass::kStructure : SemanticClass::kGround);
}

}  // namespace

LabelledCloud readLabelledCloud(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path + ": no such cloud file");
  pcl::PCLPointCloud2 raw;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  pcl::PCDReader reader;
  // PCL's reader can crash on arbitrary bytes; a header that parses and fits the file comes first.
  pcl::PCLPointCloud2 header;
  int dataType = 0;
  unsigned int dataOffset = 0;
  if (reader.readHeader(path, header, origin, orientation, version, dataType, dataOffset) < 0 ||
      header.fields.empty() || header.point_step == 0 ||
      (dataType == 1 && static_cast<std::uintmax_t>(dataOffset) +
                                static_cast<std::uintmax_t>(header.width) * header.height * header.point_step >
                            std::filesystem::file_size(path)))
    throw Error(path + ": not a readable PCD file (bad or truncated header)");
  if (reader.read(path, raw, origin, orientation, version) < 0)
    throw Error(path + ": not a readable PCD file");

  const auto* x = findField(raw, "x");
  const auto* y = findField(raw, "y");
  const auto* z = findField(raw, "z");
  if (!x || !y || !z) throw Error(path + ": PCD has no x y z fields");
  const auto* label = findField(raw, "label");
  const auto* instance = findField(raw, "instance");
  const auto* intensity = findField(raw, "intensity");

  LabelledCloud cloud;
  cloud.width = raw.width;
  cloud.height = raw.height;
  if (label && instance)
    cloud.labels = LabelConvention::kTrellis;
  else if (label)
    cloud.labels = LabelConvention::kAuthorsLabel;
  else if (intensity && !findField(raw, "ring"))
    cloud.labels = LabelConvention::kAuthorsIntensity;
  else
    cloud.labels = LabelConvention::kUnlabelled;

  const std::size_t n = static_cast<std::size_t>(raw.width) * raw.height;
  if (raw.data.size() < n * raw.point_step) throw Error(path + ": PCD data is truncated");
  cloud.points.resize(n);
  if (cloud.labels != LabelConvention::kUnlabelled) cloud.classes.resize(n);
  if (cloud.labels == LabelConvention::kTrellis) cloud.instances.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = raw.data.data() + i * raw.point_step;
    cloud.points[i] = {static_cast<float>(readScalar(p + x->offset, x->datatype)),
                       static_cast<float>(readScalar(p + y->offset, y->datatype)),
                       static_cast<float>(readScalar(p + z->offset, z->datatype))};
    switch (cloud.labels) {
      case LabelConvention::kTrellis:
        cloud.classes[i] = static_cast<std::uint32_t>(readScalar(p + label->offset, label->datatype));
        cloud.instances[i] =
            static_cast<std::uint32_t>(readScalar(p + instance->offset, instance->datatype));
        break;
      case LabelConvention::kAuthorsLabel:
        cloud.classes[i] = structureIfPositive(readScalar(p + label->offset, label->datatype));
        break;
      case LabelConvention::kAuthorsIntensity:
        cloud.classes[i] =
            structureIfPositive(readScalar(p + intensity->offset, intensity->datatype));
        break;
      case LabelConvention::kUnlabelled:
        break;
    }
  }
  return cloud;
}

}  // namespace trellis
