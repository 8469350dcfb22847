#pragma once
// The last step of the fold-free finish: faces that come out flipped after the lift (their
// normal against the target's normal at the target point closest to their centre) or that
// intersect other faces - what `sdm eval` counts - get their vertices moved on the sphere,
// within the star where every face around the vertex stays positive, so the fit stays
// one-to-one, to wherever the faces around the vertex agree best with the target's normals and
// cross the fewest other faces.
#include <cstdint>
#include <span>
#include <vector>

#include "core/progress.h"

#include "geometry/mesh_topology.h"
#include "param/lifted_relaxation.h"
#include "param/spherical_atlas.h"
#include "surface/target_surface.h"

namespace sdm {

struct FlipRepairResult {
  std::size_t flippedBefore = 0, flippedAfter = 0;  // flipped or degenerate faces
  std::size_t intersectingBefore = 0, intersectingAfter = 0;  // self-intersecting face pairs
  std::vector<std::uint32_t> remaining;  // faces still flipped, degenerate or crossing another, ascending
  std::size_t moves = 0;
  std::size_t passedOver = 0;  // tries of vertices whose last try found nothing and nothing near has moved since
  int rounds = 0;
  double seconds = 0.0;
};

/// Where a vertex may go. onSphere: within its star on the sphere, every face around it kept
/// positive there (the fit stays one-to-one with the sphere). onSurface: anywhere on the target
/// near its ring, judged only by what `sdm eval` counts (a move is kept when the faces around
/// the vertex get better and none more of them flipped or crossing); the faces may then turn on
/// the sphere, so this is the last step, for faces the sphere's moves cannot mend.
enum class RepairMoves { onSphere, onSurface };

/// Whether a pass tries again a vertex whose last try found nothing although nothing it looked at
/// has moved since (unchanged_stars.h): it would find nothing again, so the repair passes over it;
/// trying every vertex is for checking that passing over changes nothing.
enum class RetriedStars { skipUnchanged, tryAll };

/// What a flip repair left: its flipped (or degenerate) faces and crossing pairs, ascending, and
/// the corners' positions and target faces they were measured at. Handed to the next repair of
/// the same mesh, it lets that one measure again only the faces with a corner that differs (the
/// lists come out the same as measuring every face; the whole-mesh crossing search is most of a
/// repair's start on a large mesh).
struct FlipRepairMemo {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> cornerFaces;
  std::vector<std::uint32_t> flipped;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> crossing;
};

/// Up to `rounds` passes over the vertices of flipped and intersecting faces (vertices with `fixed`
/// set stay). `progress`, when given, hears of each pass (and may stop the fit there by throwing).
/// `memo`, when given, is read (if it is for this mesh) and then holds what this repair left.
FlipRepairResult repairFlips(const SphericalAtlas& atlas, const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                             const TargetSurface& target, std::span<const std::uint8_t> fixed, LiftedMesh& mesh, int rounds,
                             RepairMoves moves = RepairMoves::onSphere, ProgressSink* progress = nullptr,
                             RetriedStars skip = RetriedStars::skipUnchanged, FlipRepairMemo* memo = nullptr);

}  // namespace sdm
