#include "fit/energy_minimization.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>

#include "core/tuning.h"
#include "geometry/triangle_scene.h"

namespace sdm {

FaceCorrespondences correspondFaces(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                                    std::span<const glm::vec3> points, float maxDistance) {
  const TriangleScene scene(positions, triangles);
  std::vector<std::int64_t> faceOf(points.size(), -1);
  tbb::parallel_for(std::size_t(0), points.size(), [&](std::size_t i) {
    const SurfaceHit hit = scene.nearestFootInside(points[i], maxDistance);
    if (hit.valid) faceOf[i] = hit.face;
  });
  FaceCorrespondences result;
  result.start.assign(triangles.size() + 1, 0);
  for (std::int64_t f : faceOf)
    if (f >= 0) ++result.start[std::size_t(f) + 1];
  std::partial_sum(result.start.begin(), result.start.end(), result.start.begin());
  result.points.resize(result.start.back());
  std::vector<std::uint32_t> fill(result.start.begin(), result.start.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i)  // ascending point order within each face
    if (faceOf[i] >= 0) result.points[fill[std::size_t(faceOf[i])]++] = points[i];
  return result;
}

double errorD(const MeshTopology& topology, const FaceCorrespondences& correspondences, std::span<const float> faceSums) {
  double d = 0.0;
  for (std::uint32_t v = 0; v < topology.vertexCount(); ++v) {
    const auto faces = topology.faces(v);
    double sum = 0.0;
    for (std::uint32_t f : faces) {
      const std::uint32_t count = correspondences.start[f + 1] - correspondences.start[f];
      if (count > 0) sum += double(faceSums[f]) / double(count);
    }
    if (!faces.empty()) d += sum / (3.0 * double(faces.size()));
  }
  return d;
}

float energyReach(const TargetSurface& target) {
  return float(tuning::kEnergyReachSpacings) * target.meanControlSpacing() +
         float(tuning::kEnergyReachShare) * target.diagonal();
}

EnergySweep energySweep(const MeshTopology& topology, std::span<const glm::uvec3> triangles, const TargetSurface& target,
                        FitBackend& backend, const std::vector<std::vector<std::uint32_t>>& colours, float w,
                        bool onTarget, std::span<const std::uint8_t> fixed, std::vector<glm::vec3>& positions,
                        std::vector<std::uint32_t>& hints) {
  const ControlPoints& control = target.controlPoints();
  const float reach = energyReach(target);
  backend.setPositions(positions);
  const FaceCorrespondences correspondences = correspondFaces(positions, triangles, control.positions, reach);
  std::vector<float> sums(triangles.size());
  backend.faceErrors(correspondences, sums);
  EnergySweep sweep;
  sweep.dBefore = errorD(topology, correspondences, sums);

  EnergyCandidates candidates;
  std::vector<float> energies;
  std::vector<glm::vec3> chosen;
  std::vector<std::uint32_t> chosenHint;
  for (const auto& colour : colours) {
    candidates.vertices.clear();
    candidates.start.assign(1, 0);
    candidates.positions.clear();
    std::vector<std::uint32_t> candidateHints;
    for (std::uint32_t v : colour) {
      if (!fixed.empty() && fixed[v]) continue;
      candidates.vertices.push_back(v);
      candidates.positions.push_back(positions[v]);  // staying put is always a candidate
      candidateHints.push_back(hints[v]);
      for (std::uint32_t f : topology.faces(v))
        for (std::uint32_t p = correspondences.start[f]; p < correspondences.start[f + 1]; ++p) {
          glm::vec3 candidate = positions[v] + w * (correspondences.points[p] - positions[v]);
          std::uint32_t hint = hints[v];
          if (onTarget) {
            const TargetPoint projected = target.project(candidate, hint);
            candidate = projected.point;
            hint = projected.face;
          }
          candidates.positions.push_back(candidate);
          candidateHints.push_back(hint);
        }
      candidates.start.push_back(std::uint32_t(candidates.positions.size()));
    }
    energies.resize(candidates.positions.size());
    backend.candidateEnergies(correspondences, candidates, energies);
    chosen.clear();
    std::vector<std::uint32_t> changed;
    for (std::size_t i = 0; i < candidates.vertices.size(); ++i) {
      const std::uint32_t begin = candidates.start[i], end = candidates.start[i + 1];
      std::uint32_t best = begin;
      for (std::uint32_t c = begin + 1; c < end; ++c)
        if (energies[c] < energies[best]) best = c;
      if (best == begin) continue;
      const std::uint32_t v = candidates.vertices[i];
      positions[v] = candidates.positions[best];
      hints[v] = candidateHints[best];
      changed.push_back(v);
      chosen.push_back(positions[v]);
    }
    backend.setPositions(changed, chosen);
    sweep.moved += changed.size();
  }
  backend.faceErrors(correspondences, sums);
  sweep.dAfter = errorD(topology, correspondences, sums);
  return sweep;
}

}  // namespace sdm
