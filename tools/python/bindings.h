#pragma once
// The parts of the `sdm` Python module, one per topic; module.cpp puts them together.
#include <pybind11/pybind11.h>

namespace sdm::python {

namespace py = pybind11;

void bindMesh(py::module_& m);  // Mesh, load, save, primitive, point_cloud
void bindFit(py::module_& m);   // fit, FitResult
void bindEval(py::module_& m);  // eval
void bindBatch(py::module_& m);  // batch
void bindAverage(py::module_& m);  // average, AverageResult

}  // namespace sdm::python
