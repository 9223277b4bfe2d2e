#pragma once
// The parts of the module trellis._trellis, one per concept; Module.cpp puts them together.
#include <pybind11/pybind11.h>

namespace trellis::python {

void bindReading(pybind11::module_& m);    // clouds, dataset folders, manifests (io/)
void bindGenerator(pybind11::module_& m);  // clouds made in-process (dataset/CloudFactory)
void bindSegmenting(pybind11::module_& m); // the segmenter and the evaluator (segmenter/)

}  // namespace trellis::python
