#include "fit/finish_report.h"

#include <string>

namespace sdm {
namespace {

const char* mapMethod(bool radial) { return radial ? "radial" : "progressive embedding"; }

// "1 face", "2 faces": n and the noun that goes with it.
std::string counted(std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

// The sentence of a fit that is not fold-free: how many faces are left after how many attempts,
// and whether they lie where the target crosses itself.
std::string notFoldFree(std::size_t left, std::size_t attempts, std::size_t involved, const std::optional<TargetCrossings>& crossings,
                        bool sparseAtCrossings) {
  std::string words = counted(left, "face is", "faces are") + " left flipped or crossing after " +
                      (attempts == 1 ? std::string("1 attempt") : std::to_string(attempts) + " attempts (the fewest of any attempt)") +
                      ": the template's vertices could not be placed fold-free there. ";
  const std::string tooThin = "most often, parts there are too thin for the template's faces";
  if (!crossings || crossings->pairs == 0) {
    words += "The target does not cross itself: " + tooThin;
  } else {
    const std::size_t there = crossings->facesThere;
    const std::string where =
        " where the target crosses itself (" + counted(crossings->pairs, "pair of its faces meets", "pairs of its faces meet") + ")";
    if (there == 0)
      words += (involved == 1 ? std::string("The face involved does not lie") : "None of the " + std::to_string(involved) + " faces involved lies") +
               where + ": " + tooThin;
    else if (there == involved) words += (involved == 1 ? std::string("The face involved lies") : "All " + std::to_string(involved) + " faces involved lie") + where;
    else words += std::to_string(there) + " of the " + std::to_string(involved) + " faces involved lie" + where;
    if (there > 0) words += ", where a fit that lies on the target can hardly help crossing";
    if (there > 0 && !sparseAtCrossings) words += " (--finish-sparse-at-crossings leaves such places to larger faces)";
    if (there > 0 && there < involved) words += "; for the others, " + tooThin;
  }
  return words + " (quality.flipped_face_list and quality.self_intersecting_pair_list say where)";
}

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

  j["attempts"] = {{"bad_faces", badFacesPerAttempt},
                   {"retries", parameters.retries},
                   {"first_start", startedOnTarget ? "template on the target" : "template's sphere map"}};
  // Said in words where the template's vertices could not be placed fold-free on this target: the
  // attempt kept has the fewest bad faces of all, the first included.
  const std::size_t left = a.repairs.badFaces();
  j["fold_free"] = left == 0;
  if (left > 0) {
    const std::size_t involved = a.repairs.flips ? a.repairs.flips->remaining.size() : 0;
    j["not_fold_free"] = notFoldFree(left, badFacesPerAttempt.size(), involved, targetCrossings, sparseAtCrossings);
    if (targetCrossings)
      j["target_crossings"] = {{"pairs", targetCrossings->pairs}, {"bad_faces_there", targetCrossings->facesThere},
                               {"bad_faces", involved}};
  }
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
