#pragma once
// Topological neighbourhoods: vertices within R edges of a winner and their ring distance
// L(i, c) (breadth-first search on the template's connectivity). Scratch space is per thread, so
// a batch's neighbourhoods are gathered in parallel.
#include <cstdint>
#include <vector>

#include "core/tuning.h"
#include "geometry/mesh_topology.h"

namespace sdm {

struct RingMember {
  std::uint32_t vertex;
  std::uint32_t ring;  // L(vertex, centre)
};

class RingNeighbourhood {
 public:
  explicit RingNeighbourhood(const MeshTopology& topology) : topology_(topology), stamp_(topology.vertexCount(), 0) {}

  /// Vertices with L(v, centre) <= maxRing, centre first, by increasing ring. Reuses `out`.
  void collect(std::uint32_t centre, std::uint32_t maxRing, std::vector<RingMember>& out);

 private:
  const MeshTopology& topology_;
  std::vector<std::uint32_t> stamp_;  // stamp_[v] == generation_: already collected
  std::uint32_t generation_ = 0;
};

/// The neighbourhood's cut-off for a Gaussian of width sigma (eq. 10): lambda(L) >= 0.01.
inline std::uint32_t ringCutoff(double sigma) { return static_cast<std::uint32_t>(sigma * tuning::kRingCutoffSigmas); }

}  // namespace sdm
