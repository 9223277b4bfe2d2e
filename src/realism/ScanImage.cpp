#include "trellis/realism/ScanImage.hpp"

#include <cmath>

#include "trellis/core/Error.hpp"
#include "trellis/io/RawPcd.hpp"

namespace trellis {

ScanImage readScanImage(const std::string& path) {
  const pcl::PCLPointCloud2 raw = readRawPcd(path);
  if (raw.height < 2)
    throw Error(path + ": not an organized scan (HEIGHT " + std::to_string(raw.height) +
                "); write clouds with the organized layout (trellis generate's default)");
  const auto* x = findField(raw, "x");
  const auto* y = findField(raw, "y");
  const auto* z = findField(raw, "z");
  if (!x || !y || !z) throw Error(path + ": PCD has no x y z fields");
  const auto* range = findField(raw, "range");
  const auto* reflectivity = findField(raw, "reflectivity");
  const pcl::PCLPointField* nearIr = findField(raw, "near_ir");
  if (!nearIr) nearIr = findField(raw, "ambient");

  ScanImage image;
  image.rows = static_cast<int>(raw.height);
  image.columns = static_cast<int>(raw.width);
  const std::size_t n = static_cast<std::size_t>(raw.width) * raw.height;
  image.rangeM.resize(n);
  image.xyz.resize(n);
  if (reflectivity) image.reflectivity.resize(n);
  if (nearIr) image.nearIr.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = raw.data.data() + i * raw.point_step;
    const Eigen::Vector3f point(static_cast<float>(fieldValue(p + x->offset, x->datatype)),
                                static_cast<float>(fieldValue(p + y->offset, y->datatype)),
                                static_cast<float>(fieldValue(p + z->offset, z->datatype)));
    const bool returned = point.allFinite();
    image.xyz[i] = returned ? point : Eigen::Vector3f::Constant(NAN);
    const double metres = range ? fieldValue(p + range->offset, range->datatype) * 1e-3 : point.norm();
    image.rangeM[i] = returned && std::isfinite(metres) ? static_cast<float>(metres) : 0.0f;
    if (reflectivity)
      image.reflectivity[i] = static_cast<float>(fieldValue(p + reflectivity->offset, reflectivity->datatype));
    if (nearIr) image.nearIr[i] = static_cast<float>(fieldValue(p + nearIr->offset, nearIr->datatype));
  }
  return image;
}

}  // namespace trellis
