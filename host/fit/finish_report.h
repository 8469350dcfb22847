#pragma once
// What the fold-free finish did, stage by stage (finish_stages.h), and the one place that writes
// it into the fit report's "finish" object (docs/report.md gives its schema).
#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <vector>

#include "fit/finish_stages.h"
#include "surface/target_crossings.h"

namespace sdm {

struct SphereMapStage {
  bool radial = false;
  double lambda = 0.0;
  double seconds = 0.0;
};

/// One attempt: every stage's result from the turn on.
struct FinishAttempt {
  StartStage start;
  RelaxStage relax;
  FeatureStage features;
  RepairStage repairs;
};

/// The parameters the finish ran with (FinishOptions' numbers).
struct FinishParameters {
  int sweeps = 0, pullSweeps = 0;
  double lambda = 0.0, sphereEta = 0.0;
  int flipRepairRounds = 0, coverageRepairRounds = 0, refinePasses = 0, retries = 0;
};

struct FinishReport {
  SphereMapStage targetMap;
  bool targetMapAlongsideLearning = false;
  SphereMapStage templateMap;
  bool templateMapShared = false;  // computed once for a batch of fits, before this one
  /// The first attempt started from the template's own positions on the target, not from its
  /// sphere map (fold_free_finish.cpp, onTargetStart); the retries start from the sphere map.
  bool startedOnTarget = false;
  FinishAttempt chosen;                      // the attempt with the fewest bad faces
  std::vector<std::size_t> badFacesPerAttempt;
  std::size_t featuresForced = 0;            // features put on their points although a face turned over
  /// Where the chosen attempt leaves bad faces: how many of them lie where the target crosses itself.
  std::optional<TargetCrossings> targetCrossings;
  bool sparseAtCrossings = false;            // FinishOptions::sparseAtCrossings
  FinishParameters parameters;
  double seconds = 0.0;                      // the whole finish, every attempt

  nlohmann::json toJson() const;
};

}  // namespace sdm
