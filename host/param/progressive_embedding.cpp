#include "param/progressive_embedding.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/tuning.h"
#include "param/progressive_mesh.h"

namespace sdm {
namespace {

using glm::dmat2;
using glm::dvec2;
using glm::dvec3;

// The triangle's edges in its own plane; false for slivers, which make poor references.
bool planarEdges(const glm::vec3& a3, const glm::vec3& b3, const glm::vec3& c3, dmat2& edges, double& area) {
  const dvec3 a(a3), b(b3), c(c3);
  const dvec3 e1 = b - a, e2 = c - a;
  const dvec3 n = glm::cross(e1, e2);
  const double twice = glm::length(n), l1 = glm::length(e1);
  area = 0.5 * twice;
  if (!(twice > 0.0) || !(l1 > 0.0)) return false;
  const dvec3 u = e1 / l1, w = glm::cross(n / twice, u);
  edges = dmat2(dvec2(l1, 0.0), dvec2(glm::dot(e2, u), glm::dot(e2, w)));
  const double longest = std::max({l1, glm::length(e2), glm::length(c - b)});
  return twice > tuning::kReferenceSliverThinness * longest * longest;
}

dmat2 equilateral(double area) {
  const double side = std::sqrt(4.0 * area / std::sqrt(3.0));
  return dmat2(dvec2(side, 0.0), dvec2(0.5 * side, 0.5 * std::sqrt(3.0) * side));
}

class Embedder {
 public:
  Embedder(std::span<const glm::vec3> rest, std::span<const glm::uvec3> triangles, VertexRelaxer& relaxer,
           const ProgressiveOptions& options)
      : rest_(rest), faces_(triangles.begin(), triangles.end()), relaxer_(relaxer), options_(options),
        sphere_(rest.size(), dvec3(0.0)), vertexFaces_(rest.size()), restEdges_(triangles.size()),
        level_{sphere_, faces_, vertexFaces_, [this](std::uint32_t f, dmat2& inverse, double& area) { reference(f, inverse, area); }} {}

  std::vector<dvec3> run(const BaseRotation& base, ProgressSink& progress) {
    const ProgressiveMesh pm = simplifyToTetrahedron(rest_, faces_);
    for (const EdgeCollapse& c : pm.collapses)  // replay to reach the base state
      for (std::uint32_t f : c.changedFaces)
        for (int k = 0; k < 3; ++k)
          if (faces_[f][k] == c.removed) faces_[f][k] = c.kept;
    for (std::uint32_t f : pm.baseFaceIndices)
      for (int k = 0; k < 3; ++k) vertexFaces_[faces_[f][k]].push_back(f);
    for (std::uint32_t f : pm.baseFaceIndices) levelArea_ += restArea(f), restEdges_[f] = restEdgesOf(f);

    // A regular tetrahedron, mirrored if its faces come out negative, then turned by the caller.
    std::array<dvec3, 4> corners = {glm::normalize(dvec3(1, 1, 1)), glm::normalize(dvec3(1, -1, -1)),
                                     glm::normalize(dvec3(-1, 1, -1)), glm::normalize(dvec3(-1, -1, 1))};
    for (int k = 0; k < 4; ++k) sphere_[pm.baseVertices[std::size_t(k)]] = corners[std::size_t(k)];
    const glm::uvec3 t = faces_[pm.baseFaceIndices[0]];
    if (sphericalOrientation(sphere_[t.x], sphere_[t.y], sphere_[t.z]) < 0.0)
      for (dvec3& c : corners) c.x = -c.x;
    corners = base(pm.baseVertices, corners);
    for (int k = 0; k < 4; ++k) sphere_[pm.baseVertices[std::size_t(k)]] = glm::normalize(corners[std::size_t(k)]);
    for (std::uint32_t v : pm.baseVertices) relaxer_.placed(v, v, level_);

    std::vector<std::uint32_t> inserted(pm.baseVertices.begin(), pm.baseVertices.end());
    std::size_t lastRelaxed = inserted.size();
    for (std::size_t i = pm.collapses.size(); i-- > 0;) {
      const EdgeCollapse& c = pm.collapses[i];
      undo(c);
      inserted.push_back(c.removed);
      if (inserted.size() >= lastRelaxed + lastRelaxed / 2 && inserted.size() >= tuning::kEmbeddingFirstLevelVertices) {
        const auto colours = colourLevel(inserted);
        for (int sweep = 0; sweep < options_.levelSweeps; ++sweep)
          for (const auto& colour : colours)
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, colour.size(), 64), [&](const tbb::blocked_range<std::size_t>& r) {
              for (std::size_t k = r.begin(); k < r.end(); ++k) relaxer_.relax(colour[k], level_);
            });
        lastRelaxed = inserted.size();
      }
      if ((pm.collapses.size() - i) % 1024 == 0)
        progress.step(options_.phase, double(pm.collapses.size() - i) / double(pm.collapses.size()));
    }
    return std::move(sphere_);
  }

 private:
  // Greedy colouring of the current level: vertices of one colour share no face, so they can be
  // relaxed in parallel without reading each other (and the result does not depend on threads).
  std::vector<std::vector<std::uint32_t>> colourLevel(const std::vector<std::uint32_t>& vertices) {
    colour_.assign(sphere_.size(), -1);
    std::vector<std::vector<std::uint32_t>> classes;
    std::vector<char> used;
    for (std::uint32_t v : vertices) {
      used.assign(classes.size() + 1, 0);
      for (std::uint32_t f : vertexFaces_[v])
        for (int k = 0; k < 3; ++k)
          if (const int c = colour_[faces_[f][k]]; c >= 0) used[std::size_t(c)] = 1;
      std::size_t c = 0;
      while (used[c]) ++c;
      if (c == classes.size()) classes.emplace_back();
      colour_[v] = int(c);
      classes[c].push_back(v);
    }
    return classes;
  }

  double restArea(std::uint32_t f) const {
    const glm::uvec3 t = faces_[f];
    return 0.5 * glm::length(glm::cross(dvec3(rest_[t.y] - rest_[t.x]), dvec3(rest_[t.z] - rest_[t.x])));
  }

  // The face's rest triangle with its current corners, in its own plane (an equilateral one of the
  // same area for a sliver); kept per face, since every relaxation of a corner asks for it.
  dmat2 restEdgesOf(std::uint32_t f) const {
    const glm::uvec3 t = faces_[f];
    dmat2 edges;
    double a = 0.0;
    if (!planarEdges(rest_[t.x], rest_[t.y], rest_[t.z], edges, a)) edges = equilateral(std::max(a, 1e-30));
    return edges;
  }

  void reference(std::uint32_t f, dmat2& inverse, double& area) const {
    const double scale = std::sqrt(options_.referenceArea / std::max(levelArea_, 1e-300));
    const dmat2 edges = scale * restEdges_[f];
    inverse = glm::inverse(edges);
    area = std::max(0.5 * (edges[0][0] * edges[1][1] - edges[1][0] * edges[0][1]), 1e-300);
  }

  void undo(const EdgeCollapse& c) {
    const std::uint32_t u = c.removed, v = c.kept;
    for (std::uint32_t f : c.changedFaces) levelArea_ -= restArea(f);
    for (std::uint32_t f : c.changedFaces) {
      for (int k = 0; k < 3; ++k)
        if (faces_[f][k] == v) faces_[f][k] = u;
      std::erase(vertexFaces_[v], f);
      vertexFaces_[u].push_back(f);
      levelArea_ += restArea(f);
      restEdges_[f] = restEdgesOf(f);
    }
    for (std::uint32_t f : c.deletedFaces) {
      for (int k = 0; k < 3; ++k) vertexFaces_[faces_[f][k]].push_back(f);
      levelArea_ += restArea(f);
      restEdges_[f] = restEdgesOf(f);
    }
    place(u, v);
    relaxer_.placed(u, v, level_);
    for (int pass = 0; pass < options_.insertionPasses; ++pass) {
      relaxer_.relax(u, level_);
      relaxer_.relax(v, level_);
    }
  }

  // u goes just beside v. With u at v, every face around u is positive except the two of the
  // split edge (they have no area); a short step in a direction that opens both, and does not close
  // any face that is nearly flat already, makes all of them positive. Directions are tried around
  // the circle, preferring the one that allows the longest step.
  void place(std::uint32_t u, std::uint32_t v) {
    const dvec3 base = sphere_[v];
    dvec3 opening(0.0);
    double nearest = std::numeric_limits<double>::infinity();
    for (std::uint32_t f : vertexFaces_[u]) {
      glm::uvec3 t = faces_[f];
      while (t.x != u) t = glm::uvec3(t.y, t.z, t.x);
      for (std::uint32_t w : {t.y, t.z})
        if (w != v) nearest = std::min(nearest, glm::length(sphere_[w] - base));
      if (t.y == v || t.z == v) {
        const dvec3 n = glm::cross(sphere_[t.y], sphere_[t.z]);
        const double length = glm::length(n);
        if (length > 0.0) opening += n / length;
      }
    }
    if (!std::isfinite(nearest)) nearest = 1e-3;
    const dvec3 helper = std::fabs(base.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    const dvec3 t1 = glm::normalize(glm::cross(base, helper)), t2 = glm::cross(base, t1);
    opening -= glm::dot(opening, base) * base;
    const double start = glm::length(opening) > 0.0 ? std::atan2(glm::dot(opening, t2), glm::dot(opening, t1)) : 0.0;
    double bestStep = 0.0;
    dvec3 best = base;
    const double longestStep = tuning::kEmbeddingPlacementStep * nearest;
    for (int i = 0; i < tuning::kEmbeddingDirections && bestStep < longestStep; ++i) {
      // Alternate around the opening direction: 0, +1, -1, +2, -2, ... steps of the circle.
      const int k = (i + 1) / 2 * (i % 2 ? 1 : -1);
      const double angle = start + 2.0 * M_PI * double(k) / tuning::kEmbeddingDirections;
      const dvec3 d = std::cos(angle) * t1 + std::sin(angle) * t2;
      for (double step = longestStep; step > bestStep && step > 1e-300; step *= 0.5) {
        sphere_[u] = glm::normalize(base + step * d);
        if (allPositive(u)) {
          bestStep = step;
          best = sphere_[u];
          break;
        }
      }
    }
    sphere_[u] = best;  // base itself only if no direction worked (not expected)
  }

  bool allPositive(std::uint32_t u) const {
    for (std::uint32_t f : vertexFaces_[u]) {
      const glm::uvec3 t = faces_[f];
      if (!clearlyPositiveOnSphere(sphere_[t.x], sphere_[t.y], sphere_[t.z])) return false;
    }
    return true;
  }

  std::span<const glm::vec3> rest_;
  std::vector<glm::uvec3> faces_;
  VertexRelaxer& relaxer_;
  const ProgressiveOptions& options_;
  std::vector<dvec3> sphere_;
  std::vector<std::vector<std::uint32_t>> vertexFaces_;
  std::vector<dmat2> restEdges_;  // per alive face, restEdgesOf(face)
  double levelArea_ = 0.0;
  EmbeddingLevel level_;
  std::vector<int> colour_;
};

}  // namespace

std::vector<glm::dvec3> embedProgressively(std::span<const glm::vec3> rest, std::span<const glm::uvec3> triangles,
                                           const BaseRotation& base, VertexRelaxer& relaxer,
                                           const ProgressiveOptions& options, ProgressSink& progress) {
  return Embedder(rest, triangles, relaxer, options).run(base, progress);
}

}  // namespace sdm
