#include "shape/procrustes.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "core/tuning.h"
#include "geometry/best_rotation.h"

namespace sdm {
namespace {

glm::dvec3 centroid(std::span<const glm::dvec3> points) {
  glm::dvec3 sum(0.0);
  for (const glm::dvec3& p : points) sum += p;
  return points.empty() ? sum : sum / double(points.size());
}

// Root mean square distance of the points from their centroid: the shape's size.
double rmsRadius(std::span<const glm::dvec3> points) {
  const glm::dvec3 c = centroid(points);
  double sum = 0.0;
  for (const glm::dvec3& p : points) sum += glm::dot(p - c, p - c);
  return points.empty() ? 0.0 : std::sqrt(sum / double(points.size()));
}

std::vector<glm::dvec3> transformed(std::span<const glm::dvec3> points, const SimilarityTransform& t) {
  std::vector<glm::dvec3> out(points.size());
  for (std::size_t v = 0; v < points.size(); ++v) out[v] = t.apply(points[v]);
  return out;
}

std::vector<glm::dvec3> meanOf(const std::vector<std::vector<glm::dvec3>>& shapes) {
  std::vector<glm::dvec3> mean(shapes.front().size(), glm::dvec3(0.0));
  for (const auto& shape : shapes)
    for (std::size_t v = 0; v < mean.size(); ++v) mean[v] += shape[v];
  for (glm::dvec3& p : mean) p /= double(shapes.size());
  return mean;
}

// The mean's move between iterations (RMS over the vertices), as a share of its size.
double relativeChange(std::span<const glm::dvec3> before, std::span<const glm::dvec3> after) {
  double sum = 0.0;
  for (std::size_t v = 0; v < before.size(); ++v) sum += glm::dot(after[v] - before[v], after[v] - before[v]);
  const double size = rmsRadius(after);
  const double move = std::sqrt(sum / double(before.size()));
  return size > 0.0 ? move / size : move;
}

}  // namespace

SimilarityTransform bestFit(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to,
                            Alignment alignment) {
  SimilarityTransform t;
  if (alignment == Alignment::None || from.empty()) return t;
  const glm::dvec3 cFrom = centroid(from), cTo = centroid(to);
  std::vector<glm::dvec3> a(from.size()), b(to.size());
  for (std::size_t v = 0; v < from.size(); ++v) a[v] = from[v] - cFrom, b[v] = to[v] - cTo;
  t.rotation = bestRotation(a, b);
  if (alignment == Alignment::Similarity) {
    // Umeyama's scale: sum (R a) . b over sum a . a.
    double along = 0.0, spread = 0.0;
    for (std::size_t v = 0; v < a.size(); ++v) along += glm::dot(t.rotation * a[v], b[v]), spread += glm::dot(a[v], a[v]);
    if (spread > 0.0) t.scale = along / spread;
  }
  t.translation = cTo - t.scale * (t.rotation * cFrom);
  return t;
}

ProcrustesResult alignShapes(std::span<const std::span<const glm::vec3>> shapes, Alignment alignment) {
  ProcrustesResult result;
  std::vector<std::vector<glm::dvec3>> inputs;
  inputs.reserve(shapes.size());
  for (const auto& shape : shapes) inputs.emplace_back(shape.begin(), shape.end());
  if (inputs.empty()) return result;
  result.transforms.assign(inputs.size(), SimilarityTransform{});

  if (alignment != Alignment::None) {
    double meanSize = 0.0;
    for (const auto& shape : inputs) meanSize += rmsRadius(shape) / double(inputs.size());
    std::vector<glm::dvec3> reference = inputs.front();
    for (int iteration = 1; iteration <= tuning::kProcrustesMaxIterations; ++iteration) {
      std::vector<std::vector<glm::dvec3>> aligned;
      aligned.reserve(inputs.size());
      for (const auto& shape : inputs)
        aligned.push_back(transformed(shape, bestFit(shape, reference, alignment)));
      std::vector<glm::dvec3> mean = meanOf(aligned);
      if (alignment == Alignment::Similarity) {
        const double size = rmsRadius(mean);
        const glm::dvec3 c = centroid(mean);
        if (size > 0.0)
          for (glm::dvec3& p : mean) p = c + (p - c) * (meanSize / size);
      }
      mean = transformed(mean, bestFit(mean, inputs.front(), Alignment::Rigid));
      result.iterations = iteration;
      result.lastChange = relativeChange(reference, mean);
      reference = std::move(mean);
      if (result.lastChange < tuning::kProcrustesTolerance) break;
    }
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      result.transforms[i] = bestFit(inputs[i], reference, alignment);
      inputs[i] = transformed(inputs[i], result.transforms[i]);
    }
  }
  result.mean = meanOf(inputs);
  result.aligned = std::move(inputs);
  return result;
}

}  // namespace sdm
