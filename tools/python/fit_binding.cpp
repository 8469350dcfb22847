// sdm.fit: what `sdm fit` runs (fit_run.h), with the inputs from Python and the result as arrays.
#include <pybind11/pybind11.h>
#include <tbb/global_control.h>

#include "bindings.h"
#include "core/stopwatch.h"
#include "fit_flags.h"
#include "fit_inputs.h"
#include "mesh_arrays.h"
#include "pipeline/fit_run.h"
#include "python_progress.h"
#include "vulkan/backend_factory.h"

namespace sdm::python {
namespace {

struct FitResult {
  PyMesh mesh;
  py::dict report;
};

py::dict toDict(const nlohmann::json& json) { return py::module_::import("json").attr("loads")(json.dump()); }

FitResult fit(py::object templateArg, py::object targetArg, py::object seed, py::object method, py::object features,
              py::object backend, py::object progress, py::kwargs kwargs) {
  py::dict options = py::dict(kwargs);
  options["seed"] = seed, options["method"] = method, options["backend"] = backend;
  const cli::FitFlags flags = fitFlags(options);
  FitRequest request;
  MeshInput templ = meshInput(templateArg, "template", false);
  MeshInput target = meshInput(targetArg, "target", true);
  request.templateInput = templ.label;
  request.targetInput = target.label;
  request.targetMesh = std::move(target.mesh);
  if (!features.is_none()) request.featuresFile = pathText(features);
  if (!progress.is_none() && !PyCallable_Check(progress.ptr())) throw py::type_error("progress: expected a callable or None");
  applyFitFlags(flags, request);

  PythonProgress sink(progress);
  nlohmann::json report;
  CompletedFit fit;
  {
    py::gil_scoped_release released;
    const int threads = cli::fitThreads(flags);
    tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    std::string backendDescription;
    const std::unique_ptr<FitBackend> fitBackend = makeBackend(flags.backend, flags.device, threads, backendDescription);
    const auto started = Clock::now();
    const PreparedTemplate preparedTemplate =
        templ.mesh ? prepareTemplate(std::move(*templ.mesh), templ.label) : prepareTemplate(templ.label);
    const PreparedFit prepared = prepareFit(preparedTemplate, request);
    resolveParameters(request.options, prepared.problem.start.size(), prepared.target->controlPoints().size());
    fit = completeFit(prepared, request.options, *fitBackend, sink);
    FitTimes times;
    times.fitSeconds = secondsSince(started);
    const auto measuring = Clock::now();
    const QualityReport quality = measureFit(prepared, fit, request.options.seed);
    times.qualitySeconds = secondsSince(measuring);
    report = fitReport(prepared, fit, quality, times, "", backendDescription);
    report["output"] = nullptr;  // nothing is written: the result is returned
  }
  return {toPython(std::move(fit.mesh)), toDict(report)};
}

}  // namespace

void bindFit(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<FitResult>(m, "FitResult", "What sdm.fit returns: the fitted mesh, its arrays and the report.")
      .def_readonly("mesh", &FitResult::mesh, "The template's content at the fitted positions (a Mesh with every attribute)")
      .def_property_readonly("vertices", [](const FitResult& r) { return r.mesh.vertices; }, "(n, 3) float32 fitted positions")
      .def_property_readonly("faces", [](const FitResult& r) { return r.mesh.faces; }, "(m, 3) uint32: the template's faces")
      .def_property_readonly("error", [](const FitResult& r) { return r.mesh.attributes["_ERROR"]; },
                             "(n,) float32: each vertex's distance to the surface fitted")
      .def_readonly("report", &FitResult::report, "What `sdm fit --report` writes (output is None)");
  m.def("fit", &fit, "template"_a, "target"_a, py::kw_only(), "seed"_a = py::none(), "method"_a = "sdm",
        "features"_a = py::none(), "backend"_a = "auto", "progress"_a = py::none(),
        "Fit `template` onto `target` keeping the template's connectivity, as `sdm fit` does.\n\n"
        "template, target: a Mesh, a (vertices, faces) pair, a path or a primitive spec ('sphere:L5'); the target may\n"
        "also be an (n, 3) array of points or sdm.point_cloud(points, normals). features: a feature file (JSON).\n"
        "progress: a callable taking the events of `--progress json` as dicts. **options: the CLI's fit options in\n"
        "snake_case (finish_retries=0, eta0=2, density='uniform', threads=1, ...).");
}

}  // namespace sdm::python
