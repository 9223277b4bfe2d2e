#include "trellis/io/CloudReader.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "trellis/core/Error.hpp"
#include "trellis/core/Types.hpp"
#include "trellis/io/RawPcd.hpp"

namespace trellis {

namespace {

// Coordinates beyond this (or not finite) are no return: no lidar measures them, and the
// segmenter's cell arithmetic needs bounded coordinates.
constexpr double kFarthestCoordinate = 1.0e6;  // m

float coordinate(double raw) {
  return std::abs(raw) <= kFarthestCoordinate ? static_cast<float>(raw) : std::numeric_limits<float>::quiet_NaN();
}

// A Trellis label or instance must be a whole number that fits uint32 (NaN was read as class 0).
double labelValue(double raw, const char* field, std::size_t point, const std::string& path) {
  if (!(raw >= 0 && raw <= 4294967295.0) || raw != std::floor(raw))
    throw Error(path + ": point " + std::to_string(point) + " has " + field + " " + std::to_string(raw) +
                "; labels must be whole numbers 0..4294967295");
  return raw;
}

// The authors' layouts only tell structure (> 0) from ground; NaN tells neither.
double authorsLabel(double raw, const char* field, std::size_t point, const std::string& path) {
  if (std::isnan(raw))
    throw Error(path + ": point " + std::to_string(point) + " has " + field + " NaN, which is no label");
  return raw;
}

std::uint32_t structureIfPositive(double raw) {
  return static_cast<std::uint32_t>(raw > 0 ? SemanticClass::kStructure : SemanticClass::kGround);
}

}  // namespace

LabelledCloud readLabelledCloud(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder, not a cloud file");
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": no such cloud file");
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
    cloud.points[i] = {coordinate(fieldValue(p + x->offset, x->datatype)),
                       coordinate(fieldValue(p + y->offset, y->datatype)),
                       coordinate(fieldValue(p + z->offset, z->datatype))};
    const auto labelAt = [&](const pcl::PCLPointField* f) {
      return labelValue(fieldValue(p + f->offset, f->datatype), f->name.c_str(), i, source);
    };
    switch (cloud.labels) {
      case LabelConvention::kTrellis:
        cloud.classes[i] = static_cast<std::uint32_t>(labelAt(label));
        cloud.instances[i] = static_cast<std::uint32_t>(labelAt(instance));
        break;
      case LabelConvention::kAuthorsLabel:
        cloud.classes[i] = structureIfPositive(authorsLabel(fieldValue(p + label->offset, label->datatype), "label", i, source));
        break;
      case LabelConvention::kAuthorsIntensity:
        cloud.classes[i] = structureIfPositive(
            authorsLabel(fieldValue(p + intensity->offset, intensity->datatype), "intensity", i, source));
        break;
      case LabelConvention::kUnlabelled:
        break;
    }
  }
  return cloud;
}

}  // namespace trellis
