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

TEST_CASE("the finish report says in words what is left, in the singular for one face and one attempt", "[fit][report]") {
  FinishReport report;
  FlipRepairResult flips;
  flips.flippedAfter = 1;
  flips.remaining = {12};
  report.chosen.repairs.flips = flips;
  report.badFacesPerAttempt = {1};
  report.targetCrossings = TargetCrossings{3, 0};
  nlohmann::json j = report.toJson();
  CHECK(j["fold_free"] == false);
  CHECK(j["attempts"]["first_start"] == "template's sphere map");
  CHECK_THAT(j["not_fold_free"].get<std::string>(), Catch::StartsWith("1 face is left flipped or crossing after 1 attempt: "));
  CHECK_THAT(j["not_fold_free"].get<std::string>(),
             Catch::Contains("The face involved does not lie where the target crosses itself (3 pairs of its faces meet)"));

  flips.flippedAfter = 2;
  flips.remaining = {12, 40};
  report.chosen.repairs.flips = flips;
  report.badFacesPerAttempt = {4, 2, 3};
  report.targetCrossings = TargetCrossings{1, 0};
  report.startedOnTarget = true;
  j = report.toJson();
  CHECK(j["attempts"]["first_start"] == "template on the target");
  CHECK_THAT(j["not_fold_free"].get<std::string>(),
             Catch::StartsWith("2 faces are left flipped or crossing after 3 attempts (the fewest of any attempt): "));
  CHECK_THAT(j["not_fold_free"].get<std::string>(),
             Catch::Contains("None of the 2 faces involved lies where the target crosses itself (1 pair of its faces meets)"));
  CHECK_THAT(j["not_fold_free"].get<std::string>(), !Catch::Contains("--finish-sparse-at-crossings"));
}

TEST_CASE("the finish report suggests sparse crossings where faces are left there, unless they were", "[fit][report]") {
  FinishReport report;
  FlipRepairResult flips;
  flips.intersectingAfter = 2;
  flips.remaining = {12, 40};
  report.chosen.repairs.flips = flips;
  report.badFacesPerAttempt = {2};
  report.targetCrossings = TargetCrossings{5, 2};
  CHECK_THAT(report.toJson()["not_fold_free"].get<std::string>(),
             Catch::Contains("All 2 faces involved lie where the target crosses itself (5 pairs of its faces meet), where a fit "
                             "that lies on the target can hardly help crossing (--finish-sparse-at-crossings leaves such "
                             "places to larger faces)"));
  report.sparseAtCrossings = true;
  CHECK_THAT(report.toJson()["not_fold_free"].get<std::string>(), !Catch::Contains("--finish-sparse-at-crossings"));
}
