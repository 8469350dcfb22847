#include "param/lifted_relaxation.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

#include "core/stopwatch.h"
#include "core/tuning.h"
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

}  // namespace

/// Moves one template vertex on the sphere, measuring its faces on the atlas's surface.
class LiftedVertexRelaxer {
 public:
  LiftedVertexRelaxer(const SphericalAtlas& atlas, LiftedMesh& mesh) : atlas_(atlas), mesh_(mesh) {}

  template <typename FaceList, typename Reference>
  void relaxVertex(std::uint32_t v, std::vector<dvec3>& sphere, std::span<const glm::uvec3> triangles,
                   const FaceList& faces, const Reference& reference, double lambda, double eps,
                   const dvec3* pullTarget, double pullStrength) {
    const dvec3 y = sphere[v];
    const TangentBasis axes(y);
    auto chart = [&](const dvec3& p) {  // gnomonic: great circles are lines, orientation is kept
      const dvec3 g = p / glm::dot(p, y) - y;
      return dvec2(glm::dot(g, axes.t1), glm::dot(g, axes.t2));
    };
    if (faces.size() > 64) return;
    struct Face {
      RingFace onSphere;     // for orientation and the sphere-side shape term
      dvec3 corners[3];      // on the target (the moving corner is filled per trial)
      dvec3 normals[3];      // the target's normals there
      dvec3 spheres[3];      // the corners on the sphere
      double ratios[3];      // the sphere map's area ratio (target / sphere) under each corner
      dmat2 referenceInverse;
      double area;
      bool wasClear;
    };
    Face ring[64];
    double nearest = std::numeric_limits<double>::infinity(), ringArea = 0.0, spacing = 0.0;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const glm::uvec3 t = triangles[faces[i]];
      Face& face = ring[i];
      for (int k = 0; k < 3; ++k) {
        if (t[k] == v) {
          face.onSphere.corner = k;
          continue;
        }
        if (!(glm::dot(sphere[t[k]], y) > 1e-9)) return;  // a ring this wide is left alone
        face.onSphere.corners[k] = chart(sphere[t[k]]);
        face.corners[k] = mesh_.surface[t[k]];
        face.normals[k] = mesh_.normal[t[k]];
        face.spheres[k] = sphere[t[k]];
        face.ratios[k] = atlas_.areaRatio(mesh_.at[t[k]].face);
        const double d = glm::length(face.onSphere.corners[k]);
        nearest = std::min(nearest, d);
        spacing += 0.5 * d;
      }
      reference(faces[i], face.referenceInverse, face.area);
      ringArea += face.area;
    }
    spacing /= double(faces.size());
    // The sphere-side shape term (tuning::kSphereShapeWeight): an equilateral reference keeps
    // spherical triangles from going flat so that later moves have room.
    static const dmat2 equilateralInverse = glm::inverse(dmat2(dvec2(1.0, 0.0), dvec2(0.5, 0.8660254037844386)));
    const double shapeWeight = tuning::kSphereShapeWeight * ringArea / double(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i) {
      ring[i].onSphere.referenceInverse = equilateralInverse;
      ring[i].onSphere.area = shapeWeight;
      ring[i].wasClear = clearlyPositiveInChart(ring[i].onSphere, dvec2(0.0));
    }
    dvec2 pullPoint(0.0);
    double pullWeight = 0.0;
    if (pullTarget && pullStrength > 0.0 && glm::dot(*pullTarget, y) > 1e-6) {
      pullPoint = chart(*pullTarget);
      pullWeight = pullStrength * ringArea / std::max(spacing * spacing, 1e-300);
    }

    AtlasPoint last = mesh_.at[v];
    auto energy = [&](const dvec2& delta, bool& valid) {
      valid = true;
      double total = pullWeight * glm::dot(delta - pullPoint, delta - pullPoint);
      for (std::size_t i = 0; i < faces.size(); ++i) {
        const Face& face = ring[i];
        // A clearly positive face stays so; one that starts nearly flat may only open.
        if (!clearlyPositiveInChart(face.onSphere, delta) &&
            (face.wasClear || chartOrientation(face.onSphere, delta) < chartOrientation(face.onSphere, dvec2(0.0)))) {
          valid = false;
          return 0.0;
        }
        total += shapeEnergy(face.onSphere, delta);
      }
      const dvec3 moved = glm::normalize(y + delta.x * axes.t1 + delta.y * axes.t2);
      last = atlas_.locate(moved, last.face);
      const dvec3 z = atlas_.lift(last), zn = atlas_.liftNormal(last);
      const double movedRatio = atlas_.areaRatio(last.face);
      for (std::size_t i = 0; i < faces.size(); ++i) {
        const Face& face = ring[i];
        const int c = face.onSphere.corner;
        dvec3 n(0.0);
        double ratio = 0.0;
        for (int k = 0; k < 3; ++k) n += k == c ? zn : face.normals[k], ratio += k == c ? movedRatio : face.ratios[k];
        const double length = glm::length(n);
        const dvec3 a = c == 0 ? z : face.corners[0], b = c == 1 ? z : face.corners[1], d = c == 2 ? z : face.corners[2];
        const dvec3 sa = c == 0 ? moved : face.spheres[0], sb = c == 1 ? moved : face.spheres[1],
                    sc = c == 2 ? moved : face.spheres[2];
        // The target area the face covers: its spherical area times the map's local area ratio.
        const double covered = 0.5 * glm::length(glm::cross(sb - sa, sc - sa)) * ratio / 3.0;
        total += length > 1e-12 ? liftedFaceEnergy(a, b, d, n / length, face.referenceInverse, face.area, covered, lambda, eps)
                                : ownPlaneEnergy(a, b, d, face.referenceInverse, face.area, lambda);
      }
      return total;
    };
    const RingMove move = optimizeByDifferences(energy, 1e-3 * nearest, 0.5 * nearest, 2);
    if (!move.moved) return;
    sphere[v] = glm::normalize(y + move.delta.x * axes.t1 + move.delta.y * axes.t2);
    update(v, sphere[v], mesh_.at[v].face);
  }

  /// Locates and lifts vertex v at sphere point y, walking from `hint`.
  void update(std::uint32_t v, const dvec3& y, std::uint32_t hint) {
    mesh_.at[v] = atlas_.locate(y, hint);
    mesh_.surface[v] = atlas_.lift(mesh_.at[v]);
    mesh_.normal[v] = atlas_.liftNormal(mesh_.at[v]);
  }

 private:
  const SphericalAtlas& atlas_;
  LiftedMesh& mesh_;
};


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
  LiftedVertexRelaxer relaxer(atlas, mesh);
  auto referenceOf = [&](std::uint32_t f, dmat2& inverse, double& area) {
    inverse = reference.inverse[f];
    area = reference.area[f];
  };
  const auto colours = colourVertices(topology);
  LiftedRelaxResult result;
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    const double fade = options.pullSweeps > 0 ? std::max(0.0, 1.0 - double(sweep) / options.pullSweeps) : 0.0;
    const double eps = std::max(options.epsEnd, options.epsStart * std::pow(tuning::kLiftedEpsDecay, sweep));
    for (const auto& colour : colours)
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, colour.size(), 32), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const std::uint32_t v = colour[i];
          if (!fixed.empty() && fixed[v]) continue;
          const double boost = pullBoost.empty() ? 1.0 : pullBoost[v];
          const double strength = options.pull * (boost > 1.0 ? boost : fade * boost);
          relaxer.relaxVertex(v, mesh.sphere, triangles, topology.faces(v), referenceOf, options.lambda, eps,
                              pullTargets.empty() ? nullptr : &pullTargets[v], strength);
        }
      });
    result.sweeps = sweep + 1;
    progress.step("relaxing", double(result.sweeps) / options.sweeps);
  }
  result.invertedOnSphere = countInvertedOnSphere(mesh.sphere, triangles);
  result.seconds = secondsSince(started);
  return result;
}

}  // namespace sdm

