#pragma once
// Reads a labelled cloud from PCD in any layout users bring: Trellis's own (ouster-ros fields plus
// label/instance) and the ICINCO 2023 authors' (PointXYZL, PointXYZLNormal, PointXYZI with the
// label in intensity; 0 = ground/environment, > 0 = structure face id).
#include <string>

#include <pcl/PCLPointCloud2.h>

#include "trellis/core/LabelledCloud.hpp"

namespace trellis {

// Coordinates that are not finite or lie beyond 1e6 m (1000 km) are read as NaN (no return).
// Throws trellis::Error "PATH: what is wrong" for a missing, unreadable or field-less file, and for
// a label that is no class: NaN, or in Trellis's layout not a whole number 0..2^32-1.
LabelledCloud readLabelledCloud(const std::string& path);
// The same for fields already in memory (e.g. a generated cloud through pcl::toPCLPointCloud2);
// `source` names them in errors.
LabelledCloud labelledCloudOf(const pcl::PCLPointCloud2& raw, const std::string& source);

}  // namespace trellis
