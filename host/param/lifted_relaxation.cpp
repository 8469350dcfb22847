#include "param/lifted_relaxation.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

#include "param/ring_optimizer.h"
#include "param/sphere_embedding.h"
#include "param/vertex_colouring.h"

namespace sdm {
namespace {

using glm::dmat2;
using glm::dvec2;
using glm::dvec3;

struct TangentBasis {
  dvec3 t1, t2;
  explicit TangentBasis(const dvec3& n) {
    const dvec3 helper = std::fabs(n.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    t1 = glm::normalize(glm::cross(n, helper));
    t2 = glm::cross(n, t1);
  }
};

class LiftedRelaxer {
 public:
  LiftedRelaxer(const SphericalAtlas& atlas, const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                const ReferenceShapes& reference, LiftedMesh& mesh)
      : atlas_(atlas), topology_(topology), triangles_(triangles), reference_(reference), mesh_(mesh) {}

  void relaxVertex(std::uint32_t v, double lambda, const dvec3* pullTarget, double pullStrength) {
    const dvec3 y = mesh_.sphere[v];
    const TangentBasis sphereAxes(y);
    const dvec3 z = mesh_.surface[v];
    const TangentBasis surfaceAxes(mesh_.normal[v]);
    auto sphereChart = [&](const dvec3& p) {
      const dvec3 g = p / glm::dot(p, y) - y;
      return dvec2(glm::dot(g, sphereAxes.t1), glm::dot(g, sphereAxes.t2));
    };
    auto surfaceChart = [&](const dvec3& p) { return dvec2(glm::dot(p - z, surfaceAxes.t1), glm::dot(p - z, surfaceAxes.t2)); };

    const auto faces = topology_.faces(v);
    if (faces.size() > 64) return;
    RingFace energyFaces[64], validityFaces[64];
    double nearest = std::numeric_limits<double>::infinity(), ringArea = 0.0, spacing = 0.0;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const glm::uvec3 t = triangles_[faces[i]];
      for (int k = 0; k < 3; ++k) {
        if (t[k] == v) {
          energyFaces[i].corner = validityFaces[i].corner = k;
          continue;
        }
        if (!(glm::dot(mesh_.sphere[t[k]], y) > 1e-9)) return;  // a ring this wide is left alone
        validityFaces[i].corners[k] = sphereChart(mesh_.sphere[t[k]]);
        energyFaces[i].corners[k] = surfaceChart(mesh_.surface[t[k]]);
        const double d = glm::length(validityFaces[i].corners[k]);
        nearest = std::min(nearest, d);
        spacing += 0.5 * d;
      }
      energyFaces[i].referenceInverse = reference_.inverse[faces[i]];
      energyFaces[i].area = reference_.area[faces[i]];
      validityFaces[i].referenceInverse = dmat2(1.0);
      validityFaces[i].area = 1.0;
      ringArea += reference_.area[faces[i]];
    }
    spacing /= double(faces.size());

    AtlasPoint last = mesh_.at[v];
    MappedVertex mapping;
    const glm::dmat3x2 lift = atlas_.liftJacobian(y, last.face, sphereAxes.t1, sphereAxes.t2);
    // d(surface chart)/d(delta): project the lift's derivative onto the surface tangent axes.
    const dvec2 row1 = lift * surfaceAxes.t1, row2 = lift * surfaceAxes.t2;
    mapping.jacobian = glm::transpose(dmat2(row1, row2));
    mapping.position = [&](const dvec2& delta) {
      const dvec3 moved = glm::normalize(y + delta.x * sphereAxes.t1 + delta.y * sphereAxes.t2);
      last = atlas_.locate(moved, last.face);
      return surfaceChart(atlas_.lift(last));
    };
    RingEnergy energy;
    energy.eps = 0.0;
    energy.lambda = lambda;
    energy.keepValid = true;
    RingPull pull;
    if (pullTarget && pullStrength > 0.0 && glm::dot(*pullTarget, y) > 1e-6) {
      pull.target = sphereChart(*pullTarget);
      pull.weight = pullStrength * ringArea / std::max(spacing * spacing, 1e-300);
    }
    const RingMove move = optimizeMappedRing({energyFaces, faces.size()}, {validityFaces, faces.size()}, mapping, energy,
                                             pull, 0.5 * nearest, 2);
    if (!move.moved) return;
    mesh_.sphere[v] = glm::normalize(y + move.delta.x * sphereAxes.t1 + move.delta.y * sphereAxes.t2);
    mesh_.at[v] = atlas_.locate(mesh_.sphere[v], mesh_.at[v].face);
    mesh_.surface[v] = atlas_.lift(mesh_.at[v]);
    mesh_.normal[v] = atlas_.liftNormal(mesh_.at[v]);
  }

 private:
  const SphericalAtlas& atlas_;
  const MeshTopology& topology_;
  std::span<const glm::uvec3> triangles_;
  const ReferenceShapes& reference_;
  LiftedMesh& mesh_;
};

}  // namespace

void liftAll(const SphericalAtlas& atlas, LiftedMesh& mesh) {
  const std::size_t n = mesh.sphere.size();
  mesh.at.resize(n);
  mesh.surface.resize(n);
  mesh.normal.resize(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
    mesh.at[v] = atlas.locate(mesh.sphere[v], mesh.at[v].face);
    mesh.surface[v] = atlas.lift(mesh.at[v]);
    mesh.normal[v] = atlas.liftNormal(mesh.at[v]);
  });
}

LiftedRelaxResult relaxLifted(const SphericalAtlas& atlas, const MeshTopology& topology,
                              std::span<const glm::uvec3> triangles, const ReferenceShapes& reference,
                              std::span<const std::uint8_t> fixed, std::span<const glm::dvec3> pullTargets,
                              std::span<const double> pullBoost, LiftedMesh& mesh, const LiftedRelaxOptions& options,
                              ProgressSink& progress) {
  const auto started = std::chrono::steady_clock::now();
  LiftedRelaxer relaxer(atlas, topology, triangles, reference, mesh);
  const auto colours = colourVertices(topology);
  LiftedRelaxResult result;
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    const double fade = options.pullSweeps > 0 ? std::max(0.0, 1.0 - double(sweep) / options.pullSweeps) : 0.0;
    for (const auto& colour : colours)
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, colour.size(), 32), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const std::uint32_t v = colour[i];
          if (!fixed.empty() && fixed[v]) continue;
          const double boost = pullBoost.empty() ? 1.0 : pullBoost[v];
          const double strength = options.pull * (boost > 1.0 ? boost : fade * boost);
          relaxer.relaxVertex(v, options.lambda, pullTargets.empty() ? nullptr : &pullTargets[v], strength);
        }
      });
    result.sweeps = sweep + 1;
    progress.step("relaxing", double(result.sweeps) / options.sweeps);
  }
  result.invertedOnSphere = countInvertedOnSphere(mesh.sphere, triangles);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace sdm
