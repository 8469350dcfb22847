// sdm.average: what `sdm average` computes (average_run.h) from fits in memory or on disk, with
// the mean as a Mesh and the modes, their shares and the inputs' coefficients as arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "average_run.h"
#include "bindings.h"
#include "core/peak_memory.h"
#include "core/errors.h"
#include "core/stopwatch.h"
#include "fit_inputs.h"
#include "mesh_arrays.h"
#include "python_json.h"

namespace sdm::python {
namespace {

struct AverageResult {
  PyMesh mean;
  py::array modes, varianceShares, coefficients;
  py::object report;
};

std::vector<cli::FitInput> fitInputs(py::handle fits) {
  if (py::isinstance<py::str>(fits) || py::isinstance<py::bytes>(fits) || !py::isinstance<py::sequence>(fits))
    throw py::type_error("fits: expected a list of Meshes or paths");
  std::vector<cli::FitInput> inputs;
  for (py::handle fit : fits) {
    const std::string label = "fits[" + std::to_string(inputs.size()) + "]";
    if (py::isinstance<PyMesh>(fit)) inputs.push_back({label, fromPython(fit.cast<const PyMesh&>(), label)});
    else inputs.push_back({pathText(fit), std::nullopt});
  }
  return inputs;
}

AverageResult average(py::object fits, py::object manifest, py::object align, py::object modes) {
  const auto start = Clock::now();
  std::string alignment;
  std::size_t modeCount = 0;
  CLI::App app{"sdm average", "sdm average"};
  cli::addAverageOptions(&app, alignment, modeCount);
  py::dict options;
  options["align"] = align, options["modes"] = modes;
  parseCliOptions(app, options, {}, "average");
  cli::checkFitsOrManifest(!fits.is_none(), !manifest.is_none());
  std::vector<cli::FitInput> inputs;
  if (manifest.is_none()) inputs = fitInputs(fits);
  else
    for (std::string& file : cli::readManifest(pathText(manifest)).files) inputs.push_back({std::move(file), std::nullopt});
  cli::checkFitsOrManifest(!inputs.empty(), false);  // an empty list is no fits
  std::vector<std::string> labels;
  for (const cli::FitInput& input : inputs) labels.push_back(input.label);
  cli::checkModeCount(modeCount, inputs.size());

  cli::AverageRun run;
  nlohmann::json report;
  {
    py::gil_scoped_release released;
    run = cli::averageFits(cli::readFits(std::move(inputs)), alignment, modeCount);
    report = cli::averageReport(nullptr, alignment, labels, run, false);  // nothing is written
    report["wall_seconds"] = secondsSince(start);
    report["peak_memory_mb"] = peakMemoryMegabytes();
  }
  const ShapeModes& shapeModes = run.average.modes;
  const std::size_t k = shapeModes.modes.size(), n = run.mean.vertexCount(), count = labels.size();
  // The modes as the morph targets carry them: each direction scaled to one standard deviation.
  std::vector<float> modeValues(k * n * 3);
  std::vector<double> shares(k), coefficients(count * k);
  for (std::size_t m = 0; m < k; ++m) {
    const ShapeMode& mode = shapeModes.modes[m];
    shares[m] = mode.varianceShare;
    for (std::size_t v = 0; v < n; ++v)
      for (int c = 0; c < 3; ++c) modeValues[(m * n + v) * 3 + c] = float(mode.direction[v][c] * mode.stdDev());
  }
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t m = 0; m < k; ++m) coefficients[i * k + m] = shapeModes.coefficients[i][m];
  AverageResult result;
  run.mean.morphTargets.clear();  // returned as `modes`: a Mesh holds no morph targets
  run.mean.extrasJson.clear();
  result.mean = toPython(std::move(run.mean));
  result.modes = py::array_t<float>({py::ssize_t(k), py::ssize_t(n), py::ssize_t(3)}, modeValues.data());
  result.varianceShares = py::array_t<double>({py::ssize_t(k)}, shares.data());
  result.coefficients = py::array_t<double>({py::ssize_t(count), py::ssize_t(k)}, coefficients.data());
  result.report = fromJson(report);
  return result;
}

}  // namespace

void bindAverage(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<AverageResult>(m, "AverageResult", "What sdm.average returns: the mean, its modes and the report.")
      .def_readonly("mean", &AverageResult::mean, "The first fit's content on the mean's positions, with the mean's normals")
      .def_readonly("modes", &AverageResult::modes, "(K, n, 3) float32: each mode at one standard deviation (the morph targets)")
      .def_readonly("variance_shares", &AverageResult::varianceShares, "(K,) float64: each mode's share of the variance")
      .def_readonly("coefficients", &AverageResult::coefficients, "(inputs, K) float64: each input in standard deviations")
      .def_readonly("report", &AverageResult::report, "What `sdm average --report` writes (output None, modes_written False)");
  m.def("average", &average, "fits"_a = py::none(), py::kw_only(), "manifest"_a = py::none(), "align"_a = "none",
        "modes"_a = 0,
        "Average fits of one template vertex by vertex, as `sdm average` does.\n\n"
        "fits: a list of Meshes or paths, or manifest: a batch summary (its items with status 'ok').\n"
        "align: 'none', 'rigid' or 'similarity' (Procrustes). modes: principal modes to keep (at most inputs - 1).");
}

}  // namespace sdm::python
