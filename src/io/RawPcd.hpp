#pragma once
// PCD files read field by field, for the readers that accept whatever fields a file brings
// (io/CloudReader for clouds, io/PredictionFolder for predictions).
#include <cstdint>
#include <string>

#include <pcl/PCLPointCloud2.h>

namespace trellis {

// The file's fields and data. PCL's reader can crash on arbitrary bytes, so the header must parse
// and fit the file first. Throws trellis::Error "PATH: not a readable PCD file (...)" for a missing,
// unreadable or truncated file.
pcl::PCLPointCloud2 readRawPcd(const std::string& path);

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& cloud, const char* name);
// One scalar of any PCD type as double (layouts store labels as float, uint8, ...); NaN for an
// unknown type.
double fieldValue(const std::uint8_t* at, std::uint8_t datatype);

}  // namespace trellis
