#include "trellis/io/RawPcd.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include "trellis/core/Error.hpp"

namespace trellis {

namespace {
template <typename T>
double valueAt(const std::uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof(T));
  return static_cast<double>(value);
}
}  // namespace

pcl::PCLPointCloud2 readRawPcd(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": no such file");
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 header;
  int dataType = 0;
  unsigned int dataOffset = 0;
  if (reader.readHeader(path, header, origin, orientation, version, dataType, dataOffset) < 0 ||
      header.fields.empty() || header.point_step == 0 ||
      (dataType == 1 && static_cast<std::uintmax_t>(dataOffset) +
                                static_cast<std::uintmax_t>(header.width) * header.height * header.point_step >
                            std::filesystem::file_size(path, ec)))
    throw Error(path + ": not a readable PCD file (bad or truncated header)");
  pcl::PCLPointCloud2 raw;
  if (reader.read(path, raw, origin, orientation, version) < 0) throw Error(path + ": not a readable PCD file");
  if (raw.data.size() < static_cast<std::size_t>(raw.width) * raw.height * raw.point_step)
    throw Error(path + ": PCD data is truncated");
  for (const auto& f : raw.fields)
    if (f.offset + static_cast<std::size_t>(pcl::getFieldSize(f.datatype)) * std::max<std::uint32_t>(f.count, 1) >
        raw.point_step)
      throw Error(path + ": PCD field '" + f.name + "' lies outside the point");
  return raw;
}

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& cloud, const char* name) {
  for (const auto& f : cloud.fields)
    if (f.name == name) return &f;
  return nullptr;
}

double fieldValue(const std::uint8_t* at, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: return valueAt<std::int8_t>(at);
    case pcl::PCLPointField::UINT8: return valueAt<std::uint8_t>(at);
    case pcl::PCLPointField::INT16: return valueAt<std::int16_t>(at);
    case pcl::PCLPointField::UINT16: return valueAt<std::uint16_t>(at);
    case pcl::PCLPointField::INT32: return valueAt<std::int32_t>(at);
    case pcl::PCLPointField::UINT32: return valueAt<std::uint32_t>(at);
    case pcl::PCLPointField::FLOAT32: return valueAt<float>(at);
    case pcl::PCLPointField::FLOAT64: return valueAt<double>(at);
    default: return std::nan("");
  }
}

}  // namespace trellis
