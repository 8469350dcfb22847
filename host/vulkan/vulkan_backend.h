#pragma once
// The Vulkan backend: the four jobs of FitBackend as compute kernels (shaders/), checked kernel
// by kernel against the CPU reference (tests/shaders). Positions and the winner grid stay on the
// device for the whole fit; a call uploads only what changed since the last one (the batch's
// arrays, the vertices the host moved, correspondences that differ) and records all its work in
// one submission. Per-kernel times come from GPU timestamps (docs/vulkan-backend.md).
#include <chrono>
#include <map>
#include <vector>

#include "command_sequence.h"
#include "compute_device.h"
#include "compute_kernel.h"
#include "device_buffer.h"
#include "fit/fit_backend.h"
#include "vulkan/device_grid.h"
#include "vulkan/kernel_push_constants.h"
#include "vulkan/kernel_set.h"

namespace sdm {

struct VulkanBackendOptions {
  engine::DeviceOptions device;
  KernelTuning tuning;
};

class VulkanBackend final : public FitBackend {
 public:
  /// Throws engine::VulkanError or engine::DeviceSelectionError when no device can be used.
  explicit VulkanBackend(const VulkanBackendOptions& options = {});

  std::string name() const override { return "vulkan"; }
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
  /// Device milliseconds per job from timestamps ("winners", "grid", "updates", "face_errors",
  /// "energies", "positions"), or host wall time where the queue has no timestamps.
  std::vector<std::pair<std::string, double>> timings() const override;

  /// What the backend did, for tests and benchmarks.
  struct Statistics {
    std::size_t submits = 0;
    std::size_t gridRebuilds = 0;
    std::size_t winnerResumePasses = 0;     // extra winner-search passes (queries past the budget)
    std::size_t positionBytesUploaded = 0;  // full uploads and changed vertices
    std::size_t correspondenceUploads = 0;
  };
  const Statistics& statistics() const { return stats_; }
  engine::ComputeDevice& computeDevice() { return device_; }
  const KernelSet& kernels() const { return kernels_; }

  /// The device's winner grid over the current positions (rebuilt first if stale), read back.
  struct GridSnapshot {
    GridLayoutData layout;
    std::vector<std::uint32_t> cellStart;   // cellCount + 1
    std::vector<std::uint32_t> cellPoints;  // vertexCount
  };
  GridSnapshot readGrid();
  /// The layout of the last grid rebuild (after a findWinners).
  const GridLayoutData& lastGridLayout() const { return lastLayout_; }

 private:
  // Each call: reserve buffers, begin, uploads, then dispatches (recordPositionScatter first).
  void recordPositionUploads();
  void recordPositionScatter();
  void uploadCorrespondences(const FaceCorrespondences& correspondences);
  void recordGridRebuildIfStale();
  void submit(const char* job, std::chrono::steady_clock::time_point started);
  void markChanged(std::uint32_t vertex, const glm::vec3& position);
  // Records `passes` dispatches over `invocations`, each adding to the sums the one before left
  // (pushFor(pass) gives its push constants): how lists longer than one CHUNK are summed.
  template <class PushFor>
  void recordPasses(engine::KernelBindings& bindings, std::uint32_t passes, std::uint32_t invocations, PushFor pushFor) {
    for (std::uint32_t pass = 0; pass < passes; ++pass) {
      if (pass > 0) sequence_.barrier(engine::Hazard::ComputeWriteComputeRead);  // this pass continues the last one's sums
      sequence_.dispatch(bindings, pushFor(pass), invocations);
    }
  }
  // The grid stays valid while vertices move less than a few cells (see winner_search.comp).
  void noteMoved(std::uint32_t vertex, const glm::vec3& position);
  bool gridNeedsRebuild() const;

  engine::ComputeDevice device_;
  KernelSet kernels_;
  DeviceGrid grid_;
  engine::CommandSequence sequence_;

  // The template, for the whole fit.
  engine::TypedBuffer<float> positions_;
  engine::TypedBuffer<std::uint32_t> triangles_, vertexFaceStart_, vertexFaces_;
  // (a) winner search.
  engine::TypedBuffer<float> queries_;
  engine::TypedBuffer<std::int32_t> winners_;
  engine::TypedBuffer<std::uint32_t> searchState_;
  // (b) neighbourhood updates.
  engine::TypedBuffer<float> targets_;
  engine::TypedBuffer<std::uint32_t> selectionWinners_, touched_, entryStart_, selection_;
  engine::TypedBuffer<float> weight_;
  engine::TypedBuffer<std::uint32_t> anchored_;
  engine::TypedBuffer<float> accumulators_, moved_;
  // Positions the host changed (setPositions), scattered on the device.
  engine::TypedBuffer<std::uint32_t> changedIndices_;
  engine::TypedBuffer<float> changedValues_;
  // (c) face errors and candidate energies.
  engine::TypedBuffer<std::uint32_t> pointStart_;
  engine::TypedBuffer<float> points_, faceSums_;
  engine::TypedBuffer<std::uint32_t> candidateVertex_;
  engine::TypedBuffer<float> candidatePositions_, energies_;

  engine::KernelBindings winnerSearch_, update_, scatterMoved_, scatterChanged_, faceError_, candidateEnergy_;

  const MeshTopology* topology_ = nullptr;
  std::uint32_t vertexCount_ = 0, faceCount_ = 0;
  // What the positions buffer holds once the pending changes are applied: the host copy that
  // lets setPositions(all) upload only the vertices that differ.
  std::vector<glm::vec3> mirror_;
  std::vector<std::int32_t> changedSlot_;  // per vertex: its entry in changedVertices_, or -1
  std::vector<std::uint32_t> changedVertices_;
  std::vector<glm::vec3> changedPositions_;
  std::uint32_t scatterCount_ = 0;  // changed vertices uploaded, to scatter in this sequence
  bool fullUploadPending_ = false, gridStale_ = true, gridRebuilt_ = false;
  GridLayoutData lastLayout_{};
  // The positions the device grid was built on, and the largest distance any vertex has moved
  // from them since (never lowered between rebuilds, so always an upper bound).
  std::vector<glm::vec3> gridPositions_;
  float gridSlack_ = 0.0f;
  // The correspondences the device holds (uploaded only when they differ).
  bool correspondencesValid_ = false;
  std::vector<std::uint32_t> uploadedPointStart_;
  std::vector<glm::vec3> uploadedPoints_;

  std::map<std::string, double> milliseconds_;
  Statistics stats_;
};

}  // namespace sdm
