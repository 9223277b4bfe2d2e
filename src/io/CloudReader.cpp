#include "trellis/io/CloudReader.hpp"

#include <filesystem>

#include "trellis/core/Error.hpp"
#include "trellis/core/Types.hpp"
#include "trellis/io/RawPcd.hpp"

namespace trellis {

namespace {

std::uint32_t structureIfPositive(double raw) {
  return static_cast<std::uint32_t>(raw > 0 ? SemanticClass::kStructure : SemanticClass::kGround);
}

}  // namespace

LabelledCloud readLabelledCloud(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path + ": no such cloud file");
  return labelledCloudOf(readRawPcd(path), path);
}

LabelledCloud labelledCloudOf(const pcl::PCLPointCloud2& raw, const std::string& source) {
  const auto* x = findField(raw, "x");
  const auto* y = findField(raw, "y");
  const auto* z = findField(raw, "z");
  if (!x || !y || !z) throw Error(source + ": PCD has no x y z fields");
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
  cloud.points.resize(n);
  if (cloud.labels != LabelConvention::kUnlabelled) cloud.classes.resize(n);
  if (cloud.labels == LabelConvention::kTrellis) cloud.instances.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = raw.data.data() + i * raw.point_step;
    cloud.points[i] = {static_cast<float>(fieldValue(p + x->offset, x->datatype)),
                       static_cast<float>(fieldValue(p + y->offset, y->datatype)),
                       static_cast<float>(fieldValue(p + z->offset, z->datatype))};
    switch (cloud.labels) {
      case LabelConvention::kTrellis:
        cloud.classes[i] = static_cast<std::uint32_t>(fieldValue(p + label->offset, label->datatype));
        cloud.instances[i] =
            static_cast<std::uint32_t>(fieldValue(p + instance->offset, instance->datatype));
        break;
      case LabelConvention::kAuthorsLabel:
        cloud.classes[i] = structureIfPositive(fieldValue(p + label->offset, label->datatype));
        break;
      case LabelConvention::kAuthorsIntensity:
        cloud.classes[i] =
            structureIfPositive(fieldValue(p + intensity->offset, intensity->datatype));
        break;
      case LabelConvention::kUnlabelled:
        break;
    }
  }
  return cloud;
}

}  // namespace trellis
