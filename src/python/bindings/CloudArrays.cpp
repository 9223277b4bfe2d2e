#include "trellis/python/CloudArrays.hpp"

#include <cstring>

#include <pcl/PCLPointField.h>
#include <pcl/common/io.h>

#include "trellis/core/Error.hpp"
#include "trellis/io/CloudReader.hpp"

namespace trellis::python {

namespace {

py::dtype dtypeOf(std::uint8_t datatype, const std::string& field, const std::string& name) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: return py::dtype::of<std::int8_t>();
    case pcl::PCLPointField::UINT8: return py::dtype::of<std::uint8_t>();
    case pcl::PCLPointField::INT16: return py::dtype::of<std::int16_t>();
    case pcl::PCLPointField::UINT16: return py::dtype::of<std::uint16_t>();
    case pcl::PCLPointField::INT32: return py::dtype::of<std::int32_t>();
    case pcl::PCLPointField::UINT32: return py::dtype::of<std::uint32_t>();
    case pcl::PCLPointField::FLOAT32: return py::dtype::of<float>();
    case pcl::PCLPointField::FLOAT64: return py::dtype::of<double>();
    default: throw Error(name + ": field '" + field + "' has an unknown PCD type");
  }
}

// One field of every point, in point order, shaped (rows, columns[, count]).
py::array fieldArray(const pcl::PCLPointCloud2& raw, const pcl::PCLPointField& field, const std::string& name) {
  const py::ssize_t rows = raw.height;
  const py::ssize_t columns = raw.width;
  std::vector<py::ssize_t> shape{rows, columns};
  if (field.count > 1) shape.push_back(field.count);
  py::array array(dtypeOf(field.datatype, field.name, name), shape);
  const std::size_t bytes = static_cast<std::size_t>(pcl::getFieldSize(field.datatype)) * field.count;
  auto* out = static_cast<std::uint8_t*>(array.mutable_data());
  const std::size_t points = static_cast<std::size_t>(rows * columns);
  for (std::size_t i = 0; i < points; ++i)
    std::memcpy(out + i * bytes, raw.data.data() + i * raw.point_step + field.offset, bytes);
  return array;
}

py::array_t<std::uint32_t> shapedLike(const std::vector<std::uint32_t>& values, const LabelledCloud& cloud) {
  py::array_t<std::uint32_t> array({static_cast<py::ssize_t>(cloud.height), static_cast<py::ssize_t>(cloud.width)});
  std::memcpy(array.mutable_data(), values.data(), values.size() * sizeof(std::uint32_t));
  return array;
}

const char* conventionName(LabelConvention convention) {
  switch (convention) {
    case LabelConvention::kTrellis: return "trellis";
    case LabelConvention::kAuthorsLabel: return "authors_label";
    case LabelConvention::kAuthorsIntensity: return "authors_intensity";
    case LabelConvention::kUnlabelled: break;
  }
  return "unlabelled";
}

}  // namespace

CloudParts cloudParts(pcl::PCLPointCloud2 raw, const std::string& name) {
  CloudParts parts;
  parts.name = name;
  parts.labelled = labelledCloudOf(raw, name);
  parts.raw = std::move(raw);
  return parts;
}

py::dict cloudDict(const CloudParts& parts) {
  py::dict fields;
  for (const pcl::PCLPointField& field : parts.raw.fields) {
    // PCL names padding "_"; a field of count 0 holds nothing.
    if (field.name == "_" || field.count == 0) continue;
    fields[py::str(field.name)] = fieldArray(parts.raw, field, parts.name);
  }
  const LabelledCloud& labelled = parts.labelled;
  py::dict cloud;
  cloud["name"] = parts.name;
  cloud["fields"] = fields;
  cloud["labels"] = labelled.classes.empty() ? py::object(py::none()) : py::object(shapedLike(labelled.classes, labelled));
  cloud["label_convention"] = conventionName(labelled.labels);
  cloud["scan"] = labelled.scan.known() ? py::cast(labelled.scan) : py::object(py::none());
  return cloud;
}

py::array_t<double> poseArray(const Pose& pose) {
  py::array_t<double> array({4, 4});
  auto view = array.mutable_unchecked<2>();
  const Eigen::Matrix4d matrix = pose.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) view(r, c) = matrix(r, c);
  return array;
}

py::dict drawsDict(const std::vector<DrawRecord>& draws) {
  py::dict d;
  for (const DrawRecord& draw : draws) {
    if (draw.text.empty())
      d[py::str(draw.name)] = draw.number;
    else
      d[py::str(draw.name)] = draw.text;
  }
  return d;
}

}  // namespace trellis::python
