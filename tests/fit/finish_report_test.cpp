// The fit report's "finish" object is written from the stages' typed results: every figure lands
// under its documented key (docs/fitting.md), and a stage that did not run leaves no key.
#include <catch2/catch.hpp>

#include "fit/finish_report.h"

using namespace sdm;

TEST_CASE("the finish report writes each stage's figures under its key, and only the stages that ran", "[fit][report]") {
  FinishReport report;
  report.targetMap = {true, 10.0, 0.5};
  report.templateMap = {false, 1.0, 0.25};
  report.chosen.start.invertedOnSphere = 0;
  report.chosen.relax.relaxed.sweeps = 20;
  report.chosen.features.rounds = 3;
  FlipRepairResult flips;
  flips.flippedBefore = 52, flips.intersectingBefore = 169, flips.flippedAfter = 1, flips.intersectingAfter = 2, flips.moves = 416;
  report.chosen.repairs.flips = flips;
  report.badFacesPerAttempt = {7, 3};
  report.parameters.retries = 2;
  report.featuresForced = 1;

  const nlohmann::json j = report.toJson();
  CHECK(j["target_sphere_map"]["method"] == "radial");
  CHECK(j["template_sphere_map"]["method"] == "progressive embedding");
  CHECK(j["template_sphere_map"]["lambda"] == 1.0);
  CHECK(j["relax"]["sweeps"] == 20);
  CHECK(j["feature_rounds"] == 3);
  CHECK(j["flip_repair"]["flipped_before"] == 52);
  CHECK(j["flip_repair"]["intersecting_after"] == 2);
  CHECK(j["flip_repair"]["moves"] == 416);
  CHECK(j["attempts"]["bad_faces"] == nlohmann::json::array({7, 3}));
  CHECK(j["attempts"]["retries"] == 2);
  CHECK(j["features_forced"] == 1);
  CHECK(report.chosen.repairs.badFaces() == 3);
  // Not run: no coverage repair, refinement, surface repair or non-uniform density.
  CHECK_FALSE(j.contains("coverage_repair"));
  CHECK_FALSE(j.contains("refinement"));
  CHECK_FALSE(j.contains("surface_repair"));
  CHECK_FALSE(j.contains("far_point_repair"));
  CHECK_FALSE(j.contains("reference_area_range"));
}

TEST_CASE("the finish report writes the far-point pass apart from the coverage passes", "[fit][report]") {
  FinishReport report;
  CoverageRepairResult coverage;
  coverage.samples = 900, coverage.uncoveredBefore = 120, coverage.uncoveredAfter = 9, coverage.moves = 40;
  report.chosen.repairs.coverage = coverage;
  CoverageRepairResult far;
  far.farFacesBefore = 30, far.farFacesAfter = 14, far.moves = 132, far.rounds = 8;
  report.chosen.repairs.farPoints = far;

  const nlohmann::json j = report.toJson();
  CHECK(j["coverage_repair"]["uncovered_before"] == 120);
  CHECK(j["coverage_repair"]["moves"] == 40);
  CHECK_FALSE(j["coverage_repair"].contains("far_faces_before"));
  CHECK(j["far_point_repair"]["far_faces_before"] == 30);
  CHECK(j["far_point_repair"]["far_faces_after"] == 14);
  CHECK(j["far_point_repair"]["moves"] == 132);
  CHECK(j["far_point_repair"]["rounds"] == 8);
}
