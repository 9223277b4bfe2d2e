#pragma once
// Clouds as PLY for viewers without a PCD reader (CloudCompare as Debian ships it): binary
// little-endian, one vertex per return with every field of the PCD as a vertex property of the
// same type (CloudCompare loads each as a scalar field), plus `row` and `column` of the pixel in
// an organized cloud so the layout survives. No-return points (NaN x) are left out.
#include <string>

#include <pcl/PCLPointCloud2.h>

namespace trellis {

// Writes atomically; `source` goes into a header comment. Throws trellis::Error naming the file.
void writeCloudPly(const std::string& path, const pcl::PCLPointCloud2& cloud, const std::string& source);

}  // namespace trellis
