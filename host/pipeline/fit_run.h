#pragma once
// A prepared fit run to its end, the steps `sdm fit` and `sdm batch` share: the fit itself, the
// move onto a scan's data, the output mesh, its quality figures and the report, written once.
#include <nlohmann/json.hpp>

#include <string>

#include "core/progress.h"
#include "eval/quality.h"
#include "fit/fit_backend.h"
#include "fit/fitter.h"
#include "mesh/mesh.h"
#include "pipeline/fit_job.h"

namespace sdm {

struct CompletedFit {
  FitOutcome outcome;
  Mesh mesh;  // the template's content at the fitted positions (fittedMesh)
};

/// runFit, then moveOntoData, then fittedMesh.
CompletedFit completeFit(const PreparedFit& prepared, const FitOptions& options, FitBackend& backend, ProgressSink& progress);

/// The quality figures of a completed fit, against the data where the target has some.
QualityReport measureFit(const PreparedFit& prepared, const CompletedFit& fit, std::uint64_t seed);

struct FitTimes {
  double fitSeconds = 0.0;      // from reading the inputs to the output written
  double qualitySeconds = 0.0;  // measureFit
};

/// The report `--report` writes: the fit's own report with the inputs, the output, the backend,
/// the quality figures (with the bad faces by index), the times and the process's peak memory.
nlohmann::json fitReport(const PreparedFit& prepared, const CompletedFit& fit, const QualityReport& quality,
                         const FitTimes& times, const std::string& output, const std::string& backend);

/// The one line that says what was written and how good it is ("wrote OUT (N vertices) in S s: ...").
std::string fitResultLine(const std::string& output, const CompletedFit& fit, const QualityReport& quality, double seconds);

}  // namespace sdm
