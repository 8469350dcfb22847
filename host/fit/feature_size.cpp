#include "fit/feature_size.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "geometry/mesh_topology.h"
#include "geometry/self_intersection.h"
#include "geometry/triangle_geometry.h"

namespace sdm {

std::vector<float> localFeatureSize(const TargetSurface& target) {
  const auto positions = target.positions();
  const auto normals = target.vertexNormals();
  const auto triangles = target.triangles();
  const float diagonal = target.diagonal();
  // Rays start a little off the vertex, so that they do not find its own faces again.
  const float start = 1e-4f * diagonal;
  auto faceNormal = [&](std::uint32_t f) {
    const glm::uvec3 t = triangles[f];
    return glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
  };
  std::vector<float> size(positions.size(), diagonal);
  tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t v) {
    const glm::vec3 n = normals[v];
    if (!(glm::dot(n, n) > 0.0f)) return;
    // On a closed surface the inward ray meets the back of the opposite side and the outward
    // ray the front of another part: both normals face away from n.
    // A hit from the other side means the target crosses itself there; that ray says nothing
    // about thickness or gap.
    const RayHit outward = target.scene().intersect(positions[v], n, start, diagonal);
    const RayHit inward = target.scene().intersect(positions[v], -n, start, diagonal);
    float nearest = diagonal;
    if (outward.valid && glm::dot(faceNormal(outward.face), n) < 0.0f) nearest = std::min(nearest, outward.t);
    if (inward.valid && glm::dot(faceNormal(inward.face), n) < 0.0f) nearest = std::min(nearest, inward.t);
    size[v] = 0.5f * nearest;
  });
  return size;
}

namespace {

// An equilateral face of area A / F has edge sqrt(4 A / (sqrt(3) F)).
double uniformEdge(const TargetSurface& target, std::size_t templateFaces) {
  return std::sqrt(4.0 * double(target.area()) / (std::sqrt(3.0) * double(std::max<std::size_t>(templateFaces, 1))));
}

}  // namespace

std::vector<double> featureSizeDensity(const TargetSurface& target, std::size_t templateFaces,
                                       const FeatureDensityOptions& options) {
  const std::vector<float> lfs = localFeatureSize(target);
  const double h = uniformEdge(target, templateFaces);
  std::vector<double> density(lfs.size());
  for (std::size_t v = 0; v < lfs.size(); ++v) {
    const double ratio = h / std::max(options.edgeRatio * double(lfs[v]), 1e-30);
    density[v] = std::clamp(ratio * ratio, 1.0, options.maxDensity);
  }
  const MeshTopology topology(target.positions().size(), target.triangles());
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<double> next(density.size());
    for (std::size_t v = 0; v < density.size(); ++v) {
      double sum = 0.0;
      const auto ring = topology.ring(std::uint32_t(v));
      for (std::uint32_t u : ring) sum += density[u];
      next[v] = ring.empty() ? density[v] : std::max(density[v], sum / double(ring.size()));
    }
    density = std::move(next);
  }
  return density;
}

std::size_t sparseAtCrossings(const TargetSurface& target, std::size_t templateFaces, std::vector<double>& density,
                              double reach, double sparse) {
  if (target.isPointCloud()) return 0;
  const TriangleScene& scene = target.scene();
  const std::vector<FacePair> pairs = findSelfIntersections(scene);
  if (pairs.empty()) return 0;
  std::vector<std::uint32_t> crossing;
  for (const auto& [f, g] : pairs) crossing.push_back(f), crossing.push_back(g);
  std::sort(crossing.begin(), crossing.end());
  crossing.erase(std::unique(crossing.begin(), crossing.end()), crossing.end());
  const float distance = float(reach * uniformEdge(target, templateFaces));
  const auto corners = scene.positions();
  const auto triangles = scene.triangles();
  std::vector<std::uint8_t> near(density.size(), 0);
  for (std::uint32_t g : crossing) {
    const glm::uvec3 t = triangles[g];
    const glm::vec3 a = corners[t.x], b = corners[t.y], c = corners[t.z];
    const glm::vec3 centre = (a + b + c) / 3.0f;
    const float radius = std::max({glm::length(a - centre), glm::length(b - centre), glm::length(c - centre)}) + distance;
    scene.forEachFaceNear(centre, radius, [&](std::uint32_t f) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = triangles[f][k];
        if (!near[v] && closestPointOnTriangle(corners[v], a, b, c).distanceSquared <= distance * distance) near[v] = 1;
      }
    });
  }
  std::size_t count = 0;
  for (std::size_t v = 0; v < density.size(); ++v)
    if (near[v]) density[v] = sparse, ++count;
  return count;
}

}  // namespace sdm
