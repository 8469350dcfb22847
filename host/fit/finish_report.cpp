#include "fit/finish_report.h"

namespace sdm {
namespace {

const char* mapMethod(bool radial) { return radial ? "radial" : "progressive embedding"; }

}  // namespace

nlohmann::json FinishReport::toJson() const {
  nlohmann::json j;
  j["target_sphere_map"] = {{"method", mapMethod(targetMap.radial)},
                            {"lambda", targetMap.lambda},
                            {"seconds", targetMap.seconds},
                            {"alongside_learning", targetMapAlongsideLearning}};
  j["template_sphere_map"] = {{"method", mapMethod(templateMap.radial)},
                              {"lambda", templateMap.lambda},
                              {"seconds", templateMap.seconds},
                              {"shared_by_the_batch", templateMapShared}};

  const FinishAttempt& a = chosen;
  const SphereLearningResult& learning = a.start.learning;
  j["sphere_learning"] = {{"selections", learning.selections}, {"moves", learning.moves},
                          {"shortened", learning.shortened},   {"refused", learning.refused},
                          {"seconds", learning.seconds},       {"inverted_on_sphere", a.start.invertedOnSphere}};
  if (a.relax.referenceAreaRange) j["reference_area_range"] = {a.relax.referenceAreaRange->first, a.relax.referenceAreaRange->second};
  j["relax"] = {{"sweeps", a.relax.relaxed.sweeps},
                {"inverted_on_sphere", a.relax.relaxed.invertedOnSphere},
                {"seconds", a.relax.relaxed.seconds}};
  j["feature_rounds"] = a.features.rounds;
  const RepairStage& r = a.repairs;
  if (r.flips)
    j["flip_repair"] = {{"flipped_before", r.flips->flippedBefore},         {"flipped_after", r.flips->flippedAfter},
                        {"intersecting_before", r.flips->intersectingBefore}, {"intersecting_after", r.flips->intersectingAfter},
                        {"moves", r.flips->moves},                           {"rounds", r.flips->rounds},
                        {"passed_over", r.flips->passedOver},                {"seconds", r.flips->seconds}};
  if (r.coverage)
    j["coverage_repair"] = {{"samples", r.coverage->samples},   {"uncovered_before", r.coverage->uncoveredBefore},
                            {"uncovered_after", r.coverage->uncoveredAfter}, {"moves", r.coverage->moves},
                            {"rounds", r.coverage->rounds},     {"seconds", r.coverage->seconds}};
  if (r.farPoints)
    j["far_point_repair"] = {{"far_faces_before", r.farPoints->farFacesBefore}, {"far_faces_after", r.farPoints->farFacesAfter},
                             {"moves", r.farPoints->moves},                     {"rounds", r.farPoints->rounds},
                             {"seconds", r.farPoints->seconds}};
  // Its seconds include the flip repairs it runs (also summed in flip_repair.seconds).
  if (r.refinement) j["refinement"] = {{"passes", r.refinement->passes}, {"kept", r.refinement->kept}, {"seconds", r.refinement->seconds}};
  if (r.surface)
    j["surface_repair"] = {{"flipped_before", r.surface->flippedBefore}, {"intersecting_before", r.surface->intersectingBefore},
                           {"flipped_after", r.surface->flippedAfter},   {"intersecting_after", r.surface->intersectingAfter},
                           {"moves", r.surface->moves},                  {"seconds", r.surface->seconds}};

  j["attempts"] = {{"bad_faces", badFacesPerAttempt}, {"retries", parameters.retries}};
  // Said in words where the template's vertices could not be placed fold-free on this target: the
  // attempt kept has the fewest bad faces of all, the first included.
  const std::size_t left = a.repairs.badFaces();
  j["fold_free"] = left == 0;
  if (left > 0)
    j["not_fold_free"] = std::to_string(left) + " faces are left flipped or crossing after " +
                         std::to_string(badFacesPerAttempt.size()) +
                         " attempts (the fewest of any attempt): the template's vertices could not be placed fold-free "
                         "there (a target that crosses itself, or parts too thin for the template's faces; "
                         "quality.flipped_face_list and quality.self_intersecting_pair_list say where)";
  j["features_forced"] = featuresForced;
  j["parameters"] = {{"sweeps", parameters.sweeps},
                     {"pull_sweeps", parameters.pullSweeps},
                     {"lambda", parameters.lambda},
                     {"sphere_eta", parameters.sphereEta},
                     {"flip_repair_rounds", parameters.flipRepairRounds},
                     {"coverage_repair_rounds", parameters.coverageRepairRounds},
                     {"refine_passes", parameters.refinePasses},
                     {"retries", parameters.retries}};
  j["seconds"] = seconds;
  return j;
}

}  // namespace sdm
