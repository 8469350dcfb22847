#pragma once
// The compute backend the fitter drives: the CPU reference (cpu_backend.h) and the Vulkan backend
// implement the same three jobs, on positions they keep between calls.
//
//  (a) findWinners: for a batch of control points, the winner of each (eq. 16 as read in part B.1
//      and B.2): the Euclidean-closest vertex with SD(v, p) = n_p . (v - p) >= -zeta; ties go to
//      the smaller vertex index. Every query of a batch sees the same snapshot of positions.
//  (b) applyNeighbourhoodUpdates: the moves of eq. 17 for one batch, as a gather (see
//      NeighbourhoodBatch for the exact rule that resolves overlapping neighbourhoods).
//  (c) faceErrors / candidateEnergies: the per-face terms of eq. 3 and the per-vertex energy of
//      eq. 15 for the energy minimization's candidate positions.
//
// The host keeps labels, Psi (moves of anchored vertices along the target), foldover detection,
// restarts and the schedule; it tells the backend which positions it changed.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/tuning.h"

namespace sdm {

class MeshTopology;

struct WinnerQuery {
  glm::vec3 point;
  glm::vec3 normal;
};

/// One batch of eq. 17 moves in gather form. Selection k has control point targets[k] and winner
/// winners[k]; each touched vertex i lists the selections that reach it (ascending k) with weight
/// g_k = eps(t) * lambda(L(i, c_k)). From the batch's snapshot positions v (all reads happen before
/// any write), with G = sum g_k:
///   free:   v_i' = v_i + ( sum g_k (p_k - v_i) + alpha sum g_k (v_i - v_ck) ) / max(1, G)
///   anchor: proposal_i = v_i + sum g_k (p_k - v_i) / max(1, G), then the host applies Psi
///           (projection onto the target) and uploads the result.
/// With one selection per batch this is exactly the paper's sequential rule (g <= eps_s < 1); with
/// many, a vertex reached by several selections moves toward their weighted mean and never
/// overshoots, and the result does not depend on the order of the selections.
struct NeighbourhoodBatch {
  std::vector<glm::vec3> targets;        // p_k
  std::vector<std::uint32_t> winners;    // c_k
  std::vector<std::uint32_t> vertices;   // touched vertices, ascending
  std::vector<std::uint32_t> start;      // vertices.size() + 1 offsets into selection/weight
  std::vector<std::uint32_t> selection;  // k, ascending within each vertex
  std::vector<float> weight;             // g
  std::vector<std::uint8_t> anchored;    // per touched vertex
  float alpha = float(tuning::kAlpha);
};

/// Control points grouped by their corresponding face (eq. 3's Omega_m), CSR by face.
struct FaceCorrespondences {
  std::vector<std::uint32_t> start;  // faceCount + 1
  std::vector<glm::vec3> points;
};

/// Candidate positions per vertex for the energy minimization (eq. 18), CSR by vertex.
struct EnergyCandidates {
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t> start;  // vertices.size() + 1
  std::vector<glm::vec3> positions;
};

class FitBackend {
 public:
  virtual ~FitBackend() = default;
  virtual std::string name() const = 0;    // "cpu" or "vulkan"
  virtual std::string device() const = 0;  // e.g. "2 threads" or the Vulkan device name

  /// Once per fit: the template's connectivity and initial positions.
  virtual void bind(const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                    std::span<const glm::vec3> positions) = 0;
  virtual void setPositions(std::span<const glm::vec3> positions) = 0;
  virtual void setPositions(std::span<const std::uint32_t> vertices, std::span<const glm::vec3> positions) = 0;
  virtual void getPositions(std::span<glm::vec3> positions) = 0;

  /// (a) Winners for a batch; -1 where no vertex qualifies.
  virtual void findWinners(std::span<const WinnerQuery> queries, float zeta, std::span<std::int32_t> winners) = 0;
  /// (b) Applies the batch; writes per touched vertex the new position (free) or the proposal
  /// (anchored) into `moved`, which has batch.vertices.size() entries.
  virtual void applyNeighbourhoodUpdates(const NeighbourhoodBatch& batch, std::span<glm::vec3> moved) = 0;
  /// (c) Per face m: sum over p in Omega_m of H(p, f_m)^2 (distance from p to the face's plane).
  virtual void faceErrors(const FaceCorrespondences& correspondences, std::span<float> sumSquared) = 0;
  /// (c) For each candidate position of vertex i: E(v_i) = sum over m in Gamma_i, p in Omega_m of
  /// H(p, f_m)^2 with vertex i at the candidate (eq. 15).
  virtual void candidateEnergies(const FaceCorrespondences& correspondences, const EnergyCandidates& candidates,
                                 std::span<float> energies) = 0;

  /// Milliseconds spent per job so far ("winners", "updates", "face_errors", "energies").
  virtual std::vector<std::pair<std::string, double>> timings() const = 0;
};

}  // namespace sdm
