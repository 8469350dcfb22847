#include "eval/quality.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "eval/paper_error.h"
#include "fit/energy_minimization.h"
#include "geometry/self_intersection.h"
#include "geometry/surface_sampling.h"
#include "geometry/triangle_scene.h"
#include "surface/data_support.h"
#include "surface/face_orientation.h"

namespace sdm {
namespace {

// Separate random streams for the two surfaces, distinct for every seed (2s and 2s + 1), so that
// changing the seed never reuses another seed's samples.
enum class SampleStream : std::uint64_t { Output = 0, Target = 1 };
std::uint64_t streamSeed(std::uint64_t seed, SampleStream stream) { return seed * 2 + std::uint64_t(stream); }

// A surface's vertices followed by `samples` area-uniform points on it.
std::vector<glm::vec3> verticesAndSamples(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                          std::size_t samples, std::uint64_t seed) {
  std::vector<glm::vec3> points(positions.begin(), positions.end());
  const std::vector<glm::vec3> random = sampleSurface(positions, triangles, samples, seed);
  points.insert(points.end(), random.begin(), random.end());
  return points;
}

template <typename Distance>
std::vector<float> distancesOf(std::span<const glm::vec3> points, Distance distance) {
  std::vector<float> result(points.size());
  tbb::parallel_for(std::size_t(0), points.size(), [&](std::size_t i) { result[i] = distance(points[i]); });
  return result;
}

nlohmann::json distanceJson(const DistanceStats& d, double diagonal) {
  const auto percent = [diagonal](double value) { return diagonal > 0.0 ? 100.0 * value / diagonal : 0.0; };
  return {{"max", d.max},
          {"p95", d.p95},
          {"mean", d.mean},
          {"max_percent", percent(d.max)},
          {"p95_percent", percent(d.p95)},
          {"mean_percent", percent(d.mean)}};
}

}  // namespace

nlohmann::json QualityReport::toJson() const {
  nlohmann::json j;
  j["faces"] = faces;
  j["flipped_faces"] = flippedFaces;
  j["degenerate_faces"] = degenerateFaces;
  j["self_intersecting_pairs"] = selfIntersectingPairs;
  j["target_diagonal"] = targetDiagonal;
  j["output_to_target"] = distanceJson(outputToTarget, targetDiagonal);
  j["target_to_output"] = distanceJson(targetToOutput, targetDiagonal);
  j["coverage"] = coverage;
  j["coverage_distance"] = coverageDistance;
  j["error_d"] = errorD;
  j["measured_against"] = measuredAgainstData ? "data" : "target";
  if (measuredAgainstData) j["vertices_without_data"] = verticesWithoutData;
  if (distortion) {
    j["distortion"] = {{"mean_angle_error_degrees", distortion->meanAngleError},
                       {"max_angle_error_degrees", distortion->maxAngleError},
                       {"mean_area_log", distortion->meanAreaLog},
                       {"max_area_log", distortion->maxAreaLog},
                       {"mean_conformal", distortion->meanConformal},
                       {"max_conformal", distortion->maxConformal}};
  } else {
    j["distortion"] = nullptr;
  }
  return j;
}

QualityReport evaluateQuality(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                              const TargetSurface& target, const QualityOptions& options,
                              std::span<const glm::vec3> sourcePositions, const DataReference* reference) {
  if (!sourcePositions.empty() && sourcePositions.size() != positions.size())
    throw std::invalid_argument("evaluateQuality: " + std::to_string(sourcePositions.size()) + " source positions for " +
                                std::to_string(positions.size()) + " vertices");
  QualityReport report;
  report.faces = triangles.size();
  const TargetSurface* data = reference ? &reference->data : nullptr;
  const TargetSurface& measured = data ? *data : target;
  report.targetDiagonal = measured.diagonal();
  report.measuredAgainstData = data != nullptr;
  const std::optional<DataSupport> support = reference ? std::optional<DataSupport>(std::in_place, *reference) : std::nullopt;

  FaceOrientation orientation = classifyFaceOrientation(positions, triangles, target, support ? &*support : nullptr);
  report.flippedFaces = orientation.flipped.size();
  report.flippedFaceList = std::move(orientation.flipped);
  report.degenerateFaces = orientation.degenerate.size();

  const TriangleScene outputScene(positions, triangles);
  const std::vector<FacePair> crossing = findSelfIntersections(outputScene);
  report.selfIntersectingPairs = crossing.size();
  report.selfIntersectingPairList.assign(crossing.begin(), crossing.end());

  // Output -> target: how far the mesh strays from the target (from the data, where data lies
  // under the mesh).
  std::vector<glm::vec3> outputPoints =
      verticesAndSamples(positions, triangles, options.samples, streamSeed(options.seed, SampleStream::Output));
  if (support) {
    std::vector<std::uint8_t> over(outputPoints.size(), 0);
    tbb::parallel_for(std::size_t(0), outputPoints.size(), [&](std::size_t i) { over[i] = support->over(outputPoints[i]); });
    report.verticesWithoutData = std::size_t(std::count(over.begin(), over.begin() + std::ptrdiff_t(positions.size()), std::uint8_t(0)));
    std::vector<glm::vec3> supported;
    for (std::size_t i = 0; i < outputPoints.size(); ++i)
      if (over[i]) supported.push_back(outputPoints[i]);
    outputPoints = std::move(supported);
  }
  const std::vector<float> toTarget = distancesOf(outputPoints, [&](const glm::vec3& p) { return measured.closest(p).distance; });
  report.outputToTarget = summarizeDistances(toTarget);

  // Target -> output: what of the target the mesh misses. A point cloud contributes its points;
  // an exact target's samples are moved from its tessellation onto the closed-form surface.
  std::vector<glm::vec3> targetPoints = verticesAndSamples(measured.positions(), measured.triangles(), options.samples,
                                                           streamSeed(options.seed, SampleStream::Target));
  if (measured.isExact())
    tbb::parallel_for(std::size_t(0), targetPoints.size(), [&](std::size_t i) { targetPoints[i] = target.closest(targetPoints[i]).point; });
  const std::vector<float> toOutput =
      distancesOf(targetPoints, [&](const glm::vec3& p) { return outputScene.closestPoint(p).distance; });
  report.targetToOutput = summarizeDistances(toOutput);
  report.coverageDistance = options.coverageFraction * report.targetDiagonal;
  report.coverage = fractionWithin(toOutput, report.coverageDistance);

  report.errorD = paperErrorD(positions, triangles, target,
                              options.errorDMaxDistance > 0.0 ? float(options.errorDMaxDistance) : energyReach(target));
  if (!sourcePositions.empty()) report.distortion = measureDistortion(sourcePositions, positions, triangles);
  return report;
}

std::vector<float> vertexDistances(std::span<const glm::vec3> positions, const TargetSurface& target) {
  return distancesOf(positions, [&](const glm::vec3& p) { return target.closest(p).distance; });
}

}  // namespace sdm
