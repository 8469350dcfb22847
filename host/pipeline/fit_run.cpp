#include "pipeline/fit_run.h"

#include <algorithm>
#include <cstdio>

#include "core/peak_memory.h"

namespace sdm {

CompletedFit completeFit(const PreparedFit& prepared, const FitOptions& options, FitBackend& backend, ProgressSink& progress) {
  CompletedFit fit;
  fit.outcome = runFit(prepared.problem, options, backend, progress);
  const nlohmann::json onData = moveOntoData(prepared, fit.outcome.positions);
  if (!onData.is_null()) fit.outcome.report["onto_data"] = onData;
  fit.mesh = fittedMesh(prepared, fit.outcome.positions);
  return fit;
}

QualityReport measureFit(const PreparedFit& prepared, const CompletedFit& fit, std::uint64_t seed) {
  QualityOptions options;
  options.seed = seed;
  const std::optional<DataReference> data = prepared.dataReference();
  return evaluateQuality(fit.outcome.positions, prepared.problem.triangles, *prepared.target, options, prepared.problem.rest,
                         data ? &*data : nullptr);
}

nlohmann::json fitReport(const PreparedFit& prepared, const CompletedFit& fit, const QualityReport& quality,
                         const FitTimes& times, const std::string& output, const std::string& backend) {
  nlohmann::json report = fit.outcome.report;
  report["inputs"] = prepared.inputs;
  if (prepared.inputs["target"].contains("preparation"))
    report["phases"]["target_preparation"] = prepared.inputs["target"]["preparation"]["seconds"];
  report["output"] = output;
  report["backend"]["selected"] = backend;
  report["quality"] = quality.toJson();
  report["quality"]["seconds"] = times.qualitySeconds;
  // Which faces are left bad, by index, so a user can find them without measuring again.
  report["quality"]["flipped_face_list"] = quality.flippedFaceList;
  report["quality"]["self_intersecting_pair_list"] = quality.selfIntersectingPairList;
  report["wall_seconds"] = times.fitSeconds;
  report["peak_memory_mb"] = peakMemoryMegabytes();
  return report;
}

std::string fitResultLine(const std::string& output, const CompletedFit& fit, const QualityReport& quality, double seconds) {
  const double diagonal = std::max(quality.targetDiagonal, 1e-30);
  const std::string against =
      quality.measuredAgainstData
          ? " (against the data; " + std::to_string(quality.verticesWithoutData) + " vertices over no data)"
          : "";
  char figures[320];
  std::snprintf(figures, sizeof figures,
                " (%zu vertices) in %.2f s: %zu flipped faces, %zu self-intersecting pairs, coverage %.2f %%, "
                "distance p95 %.3f %% max %.3f %% of the diagonal",
                fit.mesh.vertexCount(), seconds, quality.flippedFaces, quality.selfIntersectingPairs, 100.0 * quality.coverage,
                100.0 * quality.outputToTarget.p95 / diagonal, 100.0 * quality.outputToTarget.max / diagonal);
  return "wrote " + output + figures + against;
}

}  // namespace sdm
