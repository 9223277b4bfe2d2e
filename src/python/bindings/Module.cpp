// trellis._trellis: thin bindings over the C++ libraries. Every trellis::Error becomes
// trellis.Error with the library's one-line message; long calls release the GIL.
#include <pybind11/stl.h>

#include "trellis/core/Error.hpp"
#include "trellis/core/LabelledCloud.hpp"
#include "trellis/core/Types.hpp"
#include "trellis/python/Bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_trellis, m) {
  m.doc() = "Trellis's C++ libraries (use the trellis package, not this module)";
  m.attr("__version__") = TRELLIS_VERSION;
  py::register_exception<trellis::Error>(m, "Error", PyExc_RuntimeError);

  py::class_<trellis::ScanGeometry>(m, "ScanGeometry",
                                    "The scanning sensor's grid as the segmenter sees it (rows = beams).")
      .def(py::init<>())
      .def_readwrite("rows", &trellis::ScanGeometry::rows)
      .def_readwrite("columns", &trellis::ScanGeometry::columns)
      .def_readwrite("elevations_deg", &trellis::ScanGeometry::elevationsDeg, "per row, row 0 = top")
      .def_readwrite("lidar_height", &trellis::ScanGeometry::lidarHeight,
                     "m: the beams' origin above the cloud frame's origin")
      .def_readwrite("beam_radius", &trellis::ScanGeometry::beamRadius, "m: ...and off the rotation axis")
      .def("__repr__",
           [](const trellis::ScanGeometry& s) {
             return "ScanGeometry(rows=" + std::to_string(s.rows) + ", columns=" + std::to_string(s.columns) + ")";
           })
      .def(py::pickle(
          [](const trellis::ScanGeometry& s) {
            return py::make_tuple(s.rows, s.columns, s.elevationsDeg, s.lidarHeight, s.beamRadius);
          },
          [](const py::tuple& t) {
            trellis::ScanGeometry s;
            s.rows = t[0].cast<int>();
            s.columns = t[1].cast<int>();
            s.elevationsDeg = t[2].cast<std::vector<double>>();
            s.lidarHeight = t[3].cast<double>();
            s.beamRadius = t[4].cast<double>();
            return s;
          }));

  m.def("class_names", [] {
    py::dict names;
    for (int c = 0; c < trellis::kClassCount; ++c) names[py::int_(c)] = trellis::className(static_cast<trellis::SemanticClass>(c));
    return names;
  }, "Trellis's class ids and names, as every dataset.yaml writes them");

  trellis::python::bindReading(m);
  trellis::python::bindGenerator(m);
  trellis::python::bindSegmenting(m);
}
