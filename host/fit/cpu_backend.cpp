#include "fit/cpu_backend.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <thread>

#include "core/tuning.h"
#include "fit/fit_kernels.h"
#include "geometry/mesh_topology.h"

namespace sdm {

float winnerGridCellSize(std::span<const glm::vec3> positions) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 e = glm::max(hi - lo, glm::vec3(1e-12f));
  // A closed surface in this box has an area of the order of the box's surface.
  const float boxArea = 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
  return float(tuning::kWinnerGridCellSpacings) * std::sqrt(boxArea / float(std::max<std::size_t>(positions.size(), 1)));
}

CpuBackend::CpuBackend(int threads) : threads_(threads > 0 ? threads : int(std::thread::hardware_concurrency())) {}

std::string CpuBackend::device() const { return std::to_string(threads_) + " threads"; }

void CpuBackend::bind(const MeshTopology& topology, std::span<const glm::uvec3> triangles, std::span<const glm::vec3> positions) {
  topology_ = &topology;
  triangles_.assign(triangles.begin(), triangles.end());
  setPositions(positions);
}

void CpuBackend::setPositions(std::span<const glm::vec3> positions) {
  positions_.assign(positions.begin(), positions.end());
  gridStale_ = true;
}

void CpuBackend::setPositions(std::span<const std::uint32_t> vertices, std::span<const glm::vec3> positions) {
  for (std::size_t i = 0; i < vertices.size(); ++i) positions_[vertices[i]] = positions[i];
  if (!vertices.empty()) gridStale_ = true;
}

void CpuBackend::getPositions(std::span<glm::vec3> positions) {
  std::copy(positions_.begin(), positions_.end(), positions.begin());
}

const PointGrid& CpuBackend::winnerGrid() {
  if (gridStale_) {
    grid_.build(positions_, winnerGridCellSize(positions_));
    gridStale_ = false;
  }
  return grid_;
}

void CpuBackend::findWinners(std::span<const WinnerQuery> queries, float zeta, std::span<std::int32_t> winners) {
  const auto started = std::chrono::steady_clock::now();
  const PointGrid& grid = winnerGrid();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 16), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t q = range.begin(); q < range.end(); ++q) {
      const WinnerQuery& query = queries[q];
      winners[q] = grid.nearest(query.point, [&](std::uint32_t v) {
        return kernels::signedDistance(positions_[v], query.point, query.normal) >= -zeta;
      });
    }
  });
  addTime("winners", started);
}

void CpuBackend::applyNeighbourhoodUpdates(const NeighbourhoodBatch& batch, std::span<glm::vec3> moved) {
  const auto started = std::chrono::steady_clock::now();
  // Every move reads the snapshot; writes happen after all moves are known.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, batch.vertices.size(), 64), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) moved[i] = kernels::neighbourhoodMove(batch, i, positions_);
  });
  for (std::size_t i = 0; i < batch.vertices.size(); ++i)
    if (!batch.anchored[i]) positions_[batch.vertices[i]] = moved[i];
  if (!batch.vertices.empty()) gridStale_ = true;
  addTime("updates", started);
}

void CpuBackend::faceErrors(const FaceCorrespondences& correspondences, std::span<float> sumSquared) {
  const auto started = std::chrono::steady_clock::now();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles_.size(), 256), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t f = range.begin(); f < range.end(); ++f) {
      const glm::uvec3 t = triangles_[f];
      float sum = 0.0f;
      for (std::uint32_t i = correspondences.start[f]; i < correspondences.start[f + 1]; ++i) {
        const float h = kernels::planeDistance(correspondences.points[i], positions_[t.x], positions_[t.y], positions_[t.z]);
        sum += h * h;
      }
      sumSquared[f] = sum;
    }
  });
  addTime("face_errors", started);
}

void CpuBackend::candidateEnergies(const FaceCorrespondences& correspondences, const EnergyCandidates& candidates,
                                   std::span<float> energies) {
  const auto started = std::chrono::steady_clock::now();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidates.vertices.size(), 16), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      const std::uint32_t v = candidates.vertices[i];
      for (std::uint32_t c = candidates.start[i]; c < candidates.start[i + 1]; ++c) {
        const glm::vec3 moved = candidates.positions[c];
        float energy = 0.0f;
        for (std::uint32_t f : topology_->faces(v)) {
          const glm::uvec3 t = triangles_[f];
          const glm::vec3 a = t.x == v ? moved : positions_[t.x];
          const glm::vec3 b = t.y == v ? moved : positions_[t.y];
          const glm::vec3 d = t.z == v ? moved : positions_[t.z];
          for (std::uint32_t p = correspondences.start[f]; p < correspondences.start[f + 1]; ++p) {
            const float h = kernels::planeDistance(correspondences.points[p], a, b, d);
            energy += h * h;
          }
        }
        energies[c] = energy;
      }
    }
  });
  addTime("energies", started);
}

void CpuBackend::addTime(const char* job, std::chrono::steady_clock::time_point since) {
  milliseconds_[job] += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

std::vector<std::pair<std::string, double>> CpuBackend::timings() const {
  return {milliseconds_.begin(), milliseconds_.end()};
}

}  // namespace sdm
