#pragma once
// Running a whole fit from the tests, as `sdm fit` does (moved onto a prepared target's data and
// measured against it), on the CPU backend or a given one.
#include <string>

#include "eval/quality.h"
#include "fit/cpu_backend.h"
#include "pipeline/fit_job.h"

namespace sdm::test {

struct FitRun {
  PreparedFit prepared;
  FitOutcome outcome;
  QualityReport quality;
};

inline FitRun runFitJob(const std::string& templateInput, const std::string& targetInput, FitOptions options,
                        const std::string& features, FitBackend& backend) {
  FitRequest request;
  request.templateInput = templateInput;
  request.targetInput = targetInput;
  request.options = options;
  request.featuresFile = features;
  FitRun run{prepareFit(request), {}, {}};
  SilentProgress progress;
  run.outcome = runFit(run.prepared.problem, request.options, backend, progress);
  moveOntoData(run.prepared, run.outcome.positions);
  QualityOptions quality;
  quality.samples = 20000;
  const std::optional<DataReference> data = run.prepared.dataReference();
  run.quality = evaluateQuality(run.outcome.positions, run.prepared.problem.triangles, *run.prepared.target, quality, {},
                                data ? &*data : nullptr);
  return run;
}

inline FitRun runFitJob(const std::string& templateInput, const std::string& targetInput, FitOptions options = {},
                        const std::string& features = {}) {
  CpuBackend backend(2);
  return runFitJob(templateInput, targetInput, options, features, backend);
}

}  // namespace sdm::test
