#pragma once
// The CPU reference backend: a uniform grid for the winner search and TBB loops over all cores.
// The Vulkan backend is tested against it kernel by kernel.
#include <chrono>
#include <map>

#include "fit/fit_backend.h"
#include "geometry/point_grid.h"

namespace sdm {

class CpuBackend final : public FitBackend {
 public:
  explicit CpuBackend(int threads);
  std::string name() const override { return "cpu"; }
  std::string device() const override;

  void bind(const MeshTopology& topology, std::span<const glm::uvec3> triangles, std::span<const glm::vec3> positions) override;
  void setPositions(std::span<const glm::vec3> positions) override;
  void setPositions(std::span<const std::uint32_t> vertices, std::span<const glm::vec3> positions) override;
  void getPositions(std::span<glm::vec3> positions) override;

  void findWinners(std::span<const WinnerQuery> queries, float zeta, std::span<std::int32_t> winners) override;
  void applyNeighbourhoodUpdates(const NeighbourhoodBatch& batch, std::span<glm::vec3> moved) override;
  void faceErrors(const FaceCorrespondences& correspondences, std::span<float> sumSquared) override;
  void candidateEnergies(const FaceCorrespondences& correspondences, const EnergyCandidates& candidates,
                         std::span<float> energies) override;
  std::vector<std::pair<std::string, double>> timings() const override;

  /// The grid the winner search uses (rebuilt lazily after positions change); the Vulkan backend
  /// uploads the same layout so both find the same winners.
  const PointGrid& winnerGrid();

 private:
  void addTime(const char* job, std::chrono::steady_clock::time_point since);

  int threads_;
  const MeshTopology* topology_ = nullptr;
  std::vector<glm::uvec3> triangles_;
  std::vector<glm::vec3> positions_;
  PointGrid grid_;
  bool gridStale_ = true;
  std::map<std::string, double> milliseconds_;
};

/// Cell size for the winner grid: about 1.5 vertex spacings of a surface with this bounding box.
float winnerGridCellSize(std::span<const glm::vec3> positions);

}  // namespace sdm
