#include "param/sphere_embedding.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/stopwatch.h"
#include "core/tuning.h"
#include "param/progressive_embedding.h"
#include "param/ring_optimizer.h"
#include "param/vertex_colouring.h"

namespace sdm {
namespace {

using glm::dmat2;
using glm::dvec2;
using glm::dvec3;


// The gnomonic chart at unit vector x: central projection onto the tangent plane, in which great
// circles are straight lines, so orientation is preserved for points in x's hemisphere.
struct GnomonicChart {
  dvec3 x, t1, t2;
  explicit GnomonicChart(const dvec3& at) : x(at) {
    const dvec3 helper = std::fabs(at.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    t1 = glm::normalize(glm::cross(at, helper));
    t2 = glm::cross(at, t1);
  }
  bool visible(const dvec3& p) const { return glm::dot(p, x) > 1e-9; }
  dvec2 map(const dvec3& p) const {
    const dvec3 g = p / glm::dot(p, x) - x;
    return {glm::dot(g, t1), glm::dot(g, t2)};
  }
  dvec3 unmap(const dvec2& g) const { return glm::normalize(x + g.x * t1 + g.y * t2); }
};

// A face's energy on the sphere, seen in the gnomonic chart at its own centre (valid for any
// face smaller than a hemisphere): for vertices whose ring is too wide for one chart.
double faceEnergyOnSphere(const dvec3& a, const dvec3& b, const dvec3& c, const dmat2& referenceInverse, double area,
                          double lambda, bool& valid) {
  valid = clearlyPositiveOnSphere(a, b, c);
  if (!valid) return 0.0;
  const GnomonicChart chart(glm::normalize(a + b + c));
  const dvec2 pa = chart.map(a), pb = chart.map(b), pc = chart.map(c);
  return distortionEnergy(dmat2(pb - pa, pc - pa) * referenceInverse, area, RingEnergy{0.0, lambda, true});
}

// Moves vertex w when some neighbour is far around the sphere: numerical Newton steps over its
// tangent offset, each face measured in its own chart. Rare, so the cost does not matter.
template <typename FacesOf, typename ReferenceOf>
bool relaxWideVertex(std::uint32_t w, std::vector<dvec3>& sphere, std::span<const glm::uvec3> faces, const FacesOf& facesOf,
                     const ReferenceOf& referenceFor, double lambda) {
  const GnomonicChart own(sphere[w]);
  const dvec3 start = sphere[w];
  double nearest = std::numeric_limits<double>::infinity();
  for (std::uint32_t f : facesOf(w))
    for (int k = 0; k < 3; ++k)
      if (faces[f][k] != w) nearest = std::min(nearest, glm::length(sphere[faces[f][k]] - start));
  auto energy = [&](const dvec2& delta, bool& valid) {
    const dvec3 moved = own.unmap(delta);
    double total = 0.0;
    valid = true;
    for (std::uint32_t f : facesOf(w)) {
      const glm::uvec3 t = faces[f];
      const dvec3 a = t.x == w ? moved : sphere[t.x], b = t.y == w ? moved : sphere[t.y], c = t.z == w ? moved : sphere[t.z];
      dmat2 inverse;
      double area;
      referenceFor(f, inverse, area);
      bool ok = true;
      total += faceEnergyOnSphere(a, b, c, inverse, area, lambda, ok);
      if (!ok) {
        valid = false;
        return 0.0;
      }
    }
    return total;
  };
  const RingMove move = optimizeByDifferences(energy, 1e-4 * nearest, 0.5 * nearest, 2);
  if (!move.moved) return false;
  sphere[w] = own.unmap(move.delta);
  return true;
}

// Moves vertex w by damped Newton steps in its gnomonic chart; every face stays positive.
template <typename FacesOf, typename ReferenceOf>
bool relaxVertex(std::uint32_t w, std::vector<dvec3>& sphere, std::span<const glm::uvec3> faces, const FacesOf& facesOf,
                 const ReferenceOf& referenceFor, double lambda, const dvec3* pullTarget, double pullWeight) {
  const GnomonicChart chart(sphere[w]);
  RingFace ring[128];
  std::size_t count = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::uint32_t f : facesOf(w)) {
    if (count == 128) return false;
    const glm::uvec3 t = faces[f];
    RingFace& face = ring[count++];
    for (int k = 0; k < 3; ++k) {
      if (t[k] == w) {
        face.corner = k;
        face.corners[k] = dvec2(0.0);
        continue;
      }
      if (!(glm::dot(sphere[t[k]], sphere[w]) > tuning::kCommonChartCosine)) {  // a ring this wide has no good common chart
        return relaxWideVertex(w, sphere, faces, facesOf, referenceFor, lambda);
      }
      face.corners[k] = chart.map(sphere[t[k]]);
      nearest = std::min(nearest, glm::length(face.corners[k]));
    }
    referenceFor(f, face.referenceInverse, face.area);
  }
  RingEnergy energy;
  energy.eps = 0.0;
  energy.lambda = lambda;
  energy.keepValid = true;
  RingPull pull;
  if (pullTarget && pullWeight > 0.0 && chart.visible(*pullTarget)) {
    pull.target = chart.map(*pullTarget);
    pull.weight = pullWeight;
  }
  const RingMove move = optimizeRing({ring, count}, dvec2(0.0), energy, pull, 0.5 * nearest, 2);
  if (!move.moved) return false;
  sphere[w] = chart.unmap(move.delta);
  return true;
}

// Relaxes a vertex by the distortion of the mesh's own triangles on the sphere.
class OwnShapeRelaxer final : public VertexRelaxer {
 public:
  explicit OwnShapeRelaxer(double lambda) : lambda_(lambda) {}
  void placed(std::uint32_t, std::uint32_t, const EmbeddingLevel&) override {}
  void relax(std::uint32_t v, const EmbeddingLevel& level) override {
    auto facesOf = [&](std::uint32_t w) -> const std::vector<std::uint32_t>& { return level.vertexFaces[w]; };
    relaxVertex(v, level.sphere, level.faces, facesOf, level.reference, lambda_, nullptr, 0.0);
  }

 private:
  double lambda_;
};

}  // namespace

int fullResolutionSweeps(std::size_t vertices) {
  return int(std::clamp<std::size_t>(tuning::kSphereMapSweepMoves / std::max<std::size_t>(vertices, 1),
                                     tuning::kSphereMapMinSweeps, tuning::kSphereMapMaxSweeps));
}

std::size_t countInvertedOnSphere(std::span<const glm::dvec3> sphere, std::span<const glm::uvec3> triangles) {
  std::size_t inverted = 0;
  for (const glm::uvec3& t : triangles) inverted += !(sphericalOrientation(sphere[t.x], sphere[t.y], sphere[t.z]) > 0.0);
  return inverted;
}

SphereMap embedOnSphere(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                        const SphereMapOptions& options, ProgressSink& progress) {
  const auto started = std::chrono::steady_clock::now();
  OwnShapeRelaxer relaxer(options.lambda);
  ProgressiveOptions progressive;
  auto asPlaced = [](const std::array<std::uint32_t, 4>&, const std::array<dvec3, 4>& placement) { return placement; };
  SphereMap map;
  map.positions = embedProgressively(positions, triangles, asPlaced, relaxer, progressive, progress);
  const int finalSweeps = options.finalSweeps.value_or(fullResolutionSweeps(positions.size()));
  if (finalSweeps > 0) {
    const MeshTopology topology(positions.size(), triangles);
    const ReferenceShapes reference = referenceShapes(positions, triangles, 4.0 * M_PI);
    relaxOnSphere(map.positions, triangles, topology, reference, options.lambda, finalSweeps, {});
  }
  map.invertedFaces = countInvertedOnSphere(map.positions, triangles);
  map.seconds = secondsSince(started);
  progress.done(progressive.phase);
  return map;
}

void relaxOnSphere(std::vector<glm::dvec3>& sphere, std::span<const glm::uvec3> triangles, const MeshTopology& topology,
                   const ReferenceShapes& reference, double lambda, int sweeps, std::span<const std::uint8_t> fixed,
                   const SpherePull& pull) {
  const auto colours = colourVertices(topology);
  auto facesOf = [&](std::uint32_t v) { return topology.faces(v); };
  auto referenceFor = [&](std::uint32_t f, dmat2& inverse, double& area) {
    inverse = reference.inverse[f];
    area = reference.area[f];
  };
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (const auto& colour : colours)
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, colour.size(), 64), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const std::uint32_t v = colour[i];
          if (!fixed.empty() && fixed[v]) continue;
          const dvec3* target = pull.targets.empty() ? nullptr : &pull.targets[v];
          relaxVertex(v, sphere, triangles, facesOf, referenceFor, lambda, target, pull.weight);
        }
      });
  }
}

}  // namespace sdm
