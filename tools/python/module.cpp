// The `sdm` Python module: meshes as NumPy arrays in and out, and the CLI's fit, eval, batch and average.
// sdm's bad-input errors (InputError) are ValueError with the CLI's one-line message; other
// failures, a Vulkan device's included, are RuntimeError.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "core/errors.h"
#include "core/version.h"

PYBIND11_MODULE(sdm, m) {
  m.doc() = "sdm: fit a triangle mesh onto a target surface keeping its connectivity (Self-organizing Deformable Model)";
  m.attr("__version__") = sdm::kSdmVersion;
  pybind11::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const sdm::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  sdm::python::bindMesh(m);
  sdm::python::bindFit(m);
  sdm::python::bindEval(m);
  sdm::python::bindBatch(m);
  sdm::python::bindAverage(m);
}
