// sdm.eval: what `sdm eval --json` reports, for a mesh and a target from Python.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "fit_inputs.h"
#include "io/mesh_io.h"
#include "option_ranges.h"
#include "pipeline/eval_job.h"

namespace sdm::python {
namespace {

// A number checked against the CLI's range for its option, as the CLI checks the option's text.
template <class T>
T checkedNumber(py::handle value, const cli::NumberRange& range, const std::string& name) {
  if (py::isinstance<py::bool_>(value) || !PyNumber_Check(value.ptr())) throw py::type_error(name + ": expected a number");
  const std::string problem = cli::checkNumber(range, py::str(value));
  if (!problem.empty()) throw py::value_error(name + ": " + problem);
  return value.cast<T>();
}

py::dict evaluate(py::object meshArg, py::object targetArg, py::object sourceArg, py::object samplesArg, py::object seedArg,
                  py::object coverageArg, bool listDefects) {
  const auto samples = checkedNumber<std::size_t>(samplesArg, cli::ranges::kSamples, "samples");
  const auto seed = checkedNumber<std::uint64_t>(seedArg, cli::ranges::kSeed, "seed");
  const auto coverage = checkedNumber<double>(coverageArg, cli::ranges::kCoverage, "coverage");
  MeshInput measured = meshInput(meshArg, "mesh", false);
  MeshInput target = meshInput(targetArg, "target", true);
  std::optional<MeshInput> source;
  if (!sourceArg.is_none()) source = meshInput(sourceArg, "source", false);
  nlohmann::json report;
  {
    py::gil_scoped_release released;
    const WeldedMesh mesh = measuredMesh(measured.mesh ? *measured.mesh : readMesh(measured.label), measured.label);
    std::vector<glm::vec3> sourcePoints;
    if (source)
      sourcePoints = sourcePositions(source->mesh ? *source->mesh : readMesh(source->label), source->label, mesh, measured.label);
    const MeasuredTarget surface =
        target.mesh ? measuredTarget(std::move(*target.mesh), target.label) : measuredTarget(target.label);
    QualityOptions options;
    options.samples = samples;
    options.seed = seed;
    options.coverageFraction = coverage;
    const std::optional<DataReference> data = surface.dataReference();
    report = evalJson(evaluateQuality(mesh.positions, mesh.triangles, surface.measured(), options, sourcePoints, data ? &*data : nullptr),
                      listDefects);
  }
  return py::module_::import("json").attr("loads")(report.dump());
}

}  // namespace

void bindEval(py::module_& m) {
  using namespace pybind11::literals;
  QualityOptions defaults;
  m.def("eval", &evaluate, "mesh"_a, "target"_a, py::kw_only(), "source"_a = py::none(), "samples"_a = defaults.samples,
        "seed"_a = defaults.seed, "coverage"_a = defaults.coverageFraction, "list_defects"_a = false,
        "How well `mesh` fits `target` (distances, coverage, flips, self-intersections, and distortion against\n"
        "`source`, the same mesh before the fit): the dict `sdm eval --json` prints. Inputs as for sdm.fit.");
}

}  // namespace sdm::python
