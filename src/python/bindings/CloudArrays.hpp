#pragma once
// Clouds as Python sees them: every PCD field as a numpy array of the cloud's organized shape
// (rows, columns), beside the semantic classes io/CloudReader derives from them. The same path
// serves clouds read from files and clouds made in-process, so both look alike.
#include <string>

#include <pcl/PCLPointCloud2.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "trellis/core/LabelledCloud.hpp"
#include "trellis/core/Types.hpp"
#include "trellis/io/Manifest.hpp"

namespace trellis::python {

namespace py = pybind11;

// What the C++ side knows of one cloud, gathered without the GIL.
struct CloudParts {
  std::string name;
  pcl::PCLPointCloud2 raw;
  LabelledCloud labelled;  // its classes and, where known, the scan geometry
};

// The parts of `raw`, named `name` in errors. Needs no GIL.
CloudParts cloudParts(pcl::PCLPointCloud2 raw, const std::string& name);

// {"name", "fields": {field: (rows, cols) array}, "labels": (rows, cols) uint32 or None,
//  "label_convention", "scan": ScanGeometry or None}: the keyword arguments of trellis.Cloud.
py::dict cloudDict(const CloudParts& parts);

// A 4x4 float64 array of a pose (world from the cloud's frame).
py::array_t<double> poseArray(const Pose& pose);

// What the scene drew for a cloud: {"objects[0].count": 20.0, "terrain": "hills", ...}.
py::dict drawsDict(const std::vector<DrawRecord>& draws);

}  // namespace trellis::python
