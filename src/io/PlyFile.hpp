#pragma once
// Clouds as PLY for viewers without a PCD reader (CloudCompare as Debian ships it): binary
// little-endian, one vertex per return: x y z, then every other field of the PCD as a vertex
// property of the same type named scalar_FIELD (the name CloudCompare loads as a scalar field
// FIELD), plus scalar_row and scalar_column, the pixel of each return in an organized cloud, so
// the layout survives. No-return points (NaN x) are left out.
#include <string>

#include <pcl/PCLPointCloud2.h>

namespace trellis {

// Writes atomically; `source` goes into a header comment. Throws trellis::Error naming the file.
void writeCloudPly(const std::string& path, const pcl::PCLPointCloud2& cloud, const std::string& source);

}  // namespace trellis
