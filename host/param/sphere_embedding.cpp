#include "param/sphere_embedding.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "param/progressive_mesh.h"
#include "param/ring_optimizer.h"
#include "param/vertex_colouring.h"

namespace sdm {
namespace {

using glm::dmat2;
using glm::dvec2;
using glm::dvec3;

double orientation(const dvec3& a, const dvec3& b, const dvec3& c) { return glm::dot(a, glm::cross(b, c)); }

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

// Reference triangle of a face in its own plane: the edge matrix and its area.
bool referenceOf(const glm::vec3& a3, const glm::vec3& b3, const glm::vec3& c3, dmat2& edges, double& area) {
  const dvec3 a(a3), b(b3), c(c3);
  const dvec3 e1 = b - a, e2 = c - a;
  const dvec3 n = glm::cross(e1, e2);
  const double twice = glm::length(n);
  const double l1 = glm::length(e1);
  if (!(twice > 0.0) || !(l1 > 0.0)) return false;
  const dvec3 u = e1 / l1, w = glm::cross(n / twice, u);
  edges = dmat2(dvec2(l1, 0.0), dvec2(glm::dot(e2, u), glm::dot(e2, w)));
  area = 0.5 * twice;
  // Slivers make poor references: treat faces with a tiny angle as equilateral.
  const double longest = std::max({l1, glm::length(e2), glm::length(c - b)});
  return twice > 1e-3 * longest * longest;
}

dmat2 equilateral(double area) {
  const double side = std::sqrt(4.0 * area / std::sqrt(3.0));
  return dmat2(dvec2(side, 0.0), dvec2(0.5 * side, 0.5 * std::sqrt(3.0) * side));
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
      if (!chart.visible(sphere[t[k]])) return false;  // a ring this wide is left alone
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

class Embedder {
 public:
  Embedder(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, const SphereMapOptions& options)
      : positions_(positions), original_(triangles), faces_(triangles.begin(), triangles.end()), options_(options),
        sphere_(positions.size(), dvec3(0.0)), vertexFaces_(positions.size()) {}

  SphereMap run(ProgressSink& progress);

 private:
  auto facesOf() const {
    return [this](std::uint32_t v) -> const std::vector<std::uint32_t>& { return vertexFaces_[v]; };
  }
  // Reference of a face at the current level: its current corners' 3D triangle, scaled to the
  // sphere's area in proportion.
  auto referenceFor() const {
    return [this](std::uint32_t f, dmat2& inverse, double& area) {
      const glm::uvec3 t = faces_[f];
      dmat2 edges;
      double a = 0.0;
      const double scale = std::sqrt(4.0 * M_PI / totalArea_);
      if (!referenceOf(positions_[t.x], positions_[t.y], positions_[t.z], edges, a)) edges = equilateral(std::max(a, 1e-30));
      edges = scale * edges;
      inverse = glm::inverse(edges);
      area = std::max(0.5 * (edges[0][0] * edges[1][1] - edges[1][0] * edges[0][1]), 1e-30);
    };
  }

  void embedBase(const ProgressiveMesh& pm) {
    const dvec3 corners[4] = {glm::normalize(dvec3(1, 1, 1)), glm::normalize(dvec3(1, -1, -1)),
                              glm::normalize(dvec3(-1, 1, -1)), glm::normalize(dvec3(-1, -1, 1))};
    for (int k = 0; k < 4; ++k) sphere_[pm.baseVertices[std::size_t(k)]] = corners[k];
    // The four base faces must be positive; a mirror image fixes all of them at once.
    const glm::uvec3 t = faces_[pm.baseFaceIndices[0]];
    if (orientation(sphere_[t.x], sphere_[t.y], sphere_[t.z]) < 0.0)
      for (int k = 0; k < 4; ++k) sphere_[pm.baseVertices[std::size_t(k)]].x *= -1.0;
  }

  void undo(const EdgeCollapse& c) {
    const std::uint32_t u = c.removed, v = c.kept;
    for (std::uint32_t f : c.changedFaces) {
      for (int k = 0; k < 3; ++k)
        if (faces_[f][k] == v) faces_[f][k] = u;
      std::erase(vertexFaces_[v], f);
      vertexFaces_[u].push_back(f);
    }
    for (std::uint32_t f : c.deletedFaces)
      for (int k = 0; k < 3; ++k) vertexFaces_[faces_[f][k]].push_back(f);
    place(u, v);
    // Relax the returning vertex and its neighbourhood.
    for (int pass = 0; pass < options_.insertionPasses; ++pass) {
      relaxVertex(u, sphere_, faces_, facesOf(), referenceFor(), options_.lambda, nullptr, 0.0);
      relaxVertex(v, sphere_, faces_, facesOf(), referenceFor(), options_.lambda, nullptr, 0.0);
    }
  }

  // u goes just beside v, on the side where both faces of the split edge are positive; every other
  // face around u is positive there because it was positive with v in u's place.
  void place(std::uint32_t u, std::uint32_t v) {
    const dvec3 base = sphere_[v];
    dvec3 direction(0.0);
    double nearest = std::numeric_limits<double>::infinity();
    for (std::uint32_t f : vertexFaces_[u]) {
      glm::uvec3 t = faces_[f];
      while (t.x != u) t = glm::uvec3(t.y, t.z, t.x);
      nearest = std::min({nearest, glm::length(sphere_[t.y] - base) + (t.y == v) * 1e30,
                          glm::length(sphere_[t.z] - base) + (t.z == v) * 1e30});
      if (t.y == v || t.z == v) {
        const dvec3 n = glm::cross(sphere_[t.y], sphere_[t.z]);
        const double length = glm::length(n);
        if (length > 0.0) direction += n / length;
      }
    }
    direction -= glm::dot(direction, base) * base;
    if (!(glm::length(direction) > 0.0)) direction = glm::cross(base, std::fabs(base.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0));
    direction = glm::normalize(direction);
    double step = 0.3 * (std::isfinite(nearest) ? nearest : 1e-3);
    for (int tries = 0; tries < 80; ++tries, step *= 0.5) {
      sphere_[u] = glm::normalize(base + step * direction);
      if (allPositive(u)) return;
    }
    // Not expected: leave it beside v; the final count will report the inverted faces.
  }

  void relaxAll(const std::vector<std::uint32_t>& vertices) {
    for (std::uint32_t w : vertices) relaxVertex(w, sphere_, faces_, facesOf(), referenceFor(), options_.lambda, nullptr, 0.0);
  }

  bool allPositive(std::uint32_t u) const {
    for (std::uint32_t f : vertexFaces_[u]) {
      const glm::uvec3 t = faces_[f];
      if (!(orientation(sphere_[t.x], sphere_[t.y], sphere_[t.z]) > 0.0)) return false;
    }
    return true;
  }

  std::span<const glm::vec3> positions_;
  std::span<const glm::uvec3> original_;
  std::vector<glm::uvec3> faces_;
  const SphereMapOptions& options_;
  std::vector<dvec3> sphere_;
  std::vector<std::vector<std::uint32_t>> vertexFaces_;
  double totalArea_ = 1.0;
};

SphereMap Embedder::run(ProgressSink& progress) {
  const auto started = std::chrono::steady_clock::now();
  const ProgressiveMesh pm = simplifyToTetrahedron(positions_, original_);
  // Replay the collapses on our copy of the faces to reach the base state.
  for (const EdgeCollapse& c : pm.collapses)
    for (std::uint32_t f : c.changedFaces)
      for (int k = 0; k < 3; ++k)
        if (faces_[f][k] == c.removed) faces_[f][k] = c.kept;
  std::vector<std::uint8_t> alive(faces_.size(), 0);
  for (std::uint32_t f : pm.baseFaceIndices) alive[f] = 1;
  for (std::uint32_t f = 0; f < faces_.size(); ++f)
    if (alive[f])
      for (int k = 0; k < 3; ++k) vertexFaces_[faces_[f][k]].push_back(f);
  totalArea_ = 0.0;
  for (const glm::uvec3& t : original_) {
    dmat2 e;
    double a = 0.0;
    referenceOf(positions_[t.x], positions_[t.y], positions_[t.z], e, a);
    totalArea_ += a;
  }
  embedBase(pm);

  // Coarse-to-fine: whenever the mesh has grown by half since the last time, relax all of it,
  // so that vertices spread over the whole sphere and not only around where they were inserted.
  std::vector<std::uint32_t> inserted(pm.baseVertices.begin(), pm.baseVertices.end());
  std::size_t lastRelaxed = inserted.size();
  for (std::size_t i = pm.collapses.size(); i-- > 0;) {
    const EdgeCollapse& c = pm.collapses[i];
    undo(c);
    inserted.push_back(c.removed);
    if (inserted.size() >= lastRelaxed + lastRelaxed / 2 && inserted.size() >= 64) {
      for (int sweep = 0; sweep < options_.levelSweeps; ++sweep) relaxAll(inserted);
      lastRelaxed = inserted.size();
    }
    if ((pm.collapses.size() - i) % 2048 == 0)
      progress.step("sphere map", double(pm.collapses.size() - i) / double(pm.collapses.size()));
  }
  SphereMap result;
  result.positions = std::move(sphere_);
  result.invertedFaces = countInvertedOnSphere(result.positions, original_);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}


}  // namespace

std::size_t countInvertedOnSphere(std::span<const glm::dvec3> sphere, std::span<const glm::uvec3> triangles) {
  std::size_t inverted = 0;
  for (const glm::uvec3& t : triangles) inverted += !(orientation(sphere[t.x], sphere[t.y], sphere[t.z]) > 0.0);
  return inverted;
}

SphereMap embedOnSphere(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                        const SphereMapOptions& options, ProgressSink& progress) {
  SphereMap map = Embedder(positions, triangles, options).run(progress);
  if (options.finalSweeps > 0) {
    const MeshTopology topology(positions.size(), triangles);
    const ReferenceShapes reference = referenceShapes(positions, triangles, 4.0 * M_PI);
    relaxOnSphere(map.positions, triangles, topology, reference, options.lambda, options.finalSweeps, {});
    map.invertedFaces = countInvertedOnSphere(map.positions, triangles);
  }
  progress.done("sphere map");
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
  for (int sweep = 0; sweep < sweeps; ++sweep)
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

}  // namespace sdm
