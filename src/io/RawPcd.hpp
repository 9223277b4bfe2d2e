#pragma once
// PCD files read field by field, for the readers that accept whatever fields a file brings
// (io/CloudReader for clouds, io/PredictionFolder for predictions).
#include <cstdint>
#include <string>

#include <pcl/PCLPointCloud2.h>

namespace trellis {

// The file's fields and data. PCL's reader can crash on arbitrary bytes and allocates what the
// header claims, so the header must parse and its points fit the file's bytes first (ascii: two
// characters a value; binary_compressed: LZF's largest expansion). Throws trellis::Error
// "PATH: ..." for a missing, unreadable or truncated file, a header claiming more points than the
// file holds, and fields of an unknown SIZE/TYPE or named twice.
pcl::PCLPointCloud2 readRawPcd(const std::string& path);

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& cloud, const char* name);
// One scalar of any PCD type as double (layouts store labels as float, uint8, ...); NaN for an
// unknown type.
double fieldValue(const std::uint8_t* at, std::uint8_t datatype);

}  // namespace trellis
