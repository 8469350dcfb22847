#include "param/sphere_learning.h"

#include <glm/geometric.hpp>

#include <chrono>
#include <cmath>

#include "core/random.h"
#include "core/stopwatch.h"
#include "core/tuning.h"
#include "geometry/point_grid.h"
#include "geometry/ring_neighbourhood.h"
#include "param/progressive_embedding.h"

namespace sdm {
namespace {

using glm::dvec3;

class SphereLearner {
 public:
  SphereLearner(const MeshTopology& topology, std::span<const glm::uvec3> triangles, std::vector<dvec3>& sphere)
      : topology_(topology), triangles_(triangles), sphere_(sphere), neighbourhood_(topology) {}

  // The nearest vertex to q: the grid's answer (positions may have moved since it was built),
  // refined by walking to closer ring neighbours.
  std::uint32_t winner(const dvec3& q) {
    std::int32_t start = grid_.nearest(glm::vec3(q), [](std::uint32_t) { return true; });
    std::uint32_t best = start < 0 ? 0u : std::uint32_t(start);
    double bestDistance = glm::length(sphere_[best] - q);
    for (bool improved = true; improved;) {
      improved = false;
      for (std::uint32_t w : topology_.ring(best)) {
        const double d = glm::length(sphere_[w] - q);
        if (d < bestDistance) bestDistance = d, best = w, improved = true;
      }
    }
    return best;
  }

  void rebuildGrid() {
    single_.resize(sphere_.size());
    for (std::size_t i = 0; i < sphere_.size(); ++i) single_[i] = glm::vec3(sphere_[i]);
    grid_.build(single_, 2.0f * std::sqrt(4.0f * 3.14159265f / float(std::max<std::size_t>(single_.size(), 1))));
  }

  // Moves vertex v a fraction g of the way toward q, as far as keeps its faces positive.
  void move(std::uint32_t v, const dvec3& q, double g, SphereLearningResult& stats) {
    const dvec3 from = sphere_[v];
    for (int tries = 0; tries < 4; ++tries, g *= 0.5) {
      sphere_[v] = glm::normalize(from + g * (q - from));
      if (positiveAround(v)) {
        ++stats.moves;
        if (tries > 0) ++stats.shortened;
        return;
      }
    }
    sphere_[v] = from;
    ++stats.refused;
  }

  void pull(std::uint32_t c, const dvec3& q, double eps, double sigma, SphereLearningResult& stats) {
    neighbourhood_.collect(c, ringCutoff(sigma), members_);
    const double inverseSigma2 = 1.0 / (sigma * sigma);
    for (const RingMember& m : members_) {
      const double g = eps * std::exp(-0.5 * double(m.ring) * double(m.ring) * inverseSigma2);
      if (g > 1e-4) move(m.vertex, q, g, stats);
    }
  }

 private:
  bool positiveAround(std::uint32_t v) const {
    for (std::uint32_t f : topology_.faces(v)) {
      const glm::uvec3 t = triangles_[f];
      if (!clearlyPositiveOnSphere(sphere_[t.x], sphere_[t.y], sphere_[t.z])) return false;
    }
    return true;
  }

  const MeshTopology& topology_;
  std::span<const glm::uvec3> triangles_;
  std::vector<dvec3>& sphere_;
  RingNeighbourhood neighbourhood_;
  std::vector<RingMember> members_;
  std::vector<glm::vec3> single_;
  PointGrid grid_;
};

}  // namespace

SphereLearningResult learnOnSphere(const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                                   std::vector<glm::dvec3>& sphere, std::span<const glm::dvec3> points,
                                   std::span<const double> weights, std::span<const SphereFeature> features,
                                   const SphereLearningOptions& options, ProgressSink& progress) {
  const auto started = std::chrono::steady_clock::now();
  SphereLearningResult stats;
  SphereLearner learner(topology, triangles, sphere);
  std::vector<double> all(weights.begin(), weights.end());
  double mean = 0.0;
  for (double w : weights) mean += w;
  mean /= double(std::max<std::size_t>(weights.size(), 1));
  for (std::size_t k = 0; k < features.size(); ++k) all.push_back(tuning::kFeatureDrawWeight * mean);
  const WeightedSampler sampler(all);
  Random random(options.seed);
  const std::size_t total = options.selections;
  for (std::size_t t = 0; t < total; ++t) {
    if (t % 256 == 0) learner.rebuildGrid();
    const double u = double(t) / double(total);
    const double eps = options.epsStart * std::pow(options.epsEnd / options.epsStart, u);
    const double sigma = options.sigmaStart * std::pow(options.sigmaEnd / options.sigmaStart, u);
    const std::uint32_t drawn = sampler.draw(random);
    if (drawn < points.size()) {
      const dvec3& q = points[drawn];
      learner.pull(learner.winner(q), q, eps, sigma, stats);
    } else {
      const SphereFeature& f = features[drawn - points.size()];
      learner.pull(f.vertex, f.point, eps, sigma, stats);
    }
    ++stats.selections;
    if (t % 4096 == 0) progress.step("learning on the sphere", u);
  }
  progress.done("learning on the sphere");
  stats.seconds = secondsSince(started);
  return stats;
}

}  // namespace sdm
