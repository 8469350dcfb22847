#pragma once
// One template vertex of a lifted fit, moved on the sphere within its star (every face around it
// stays positive there, so the fit stays one-to-one), and measured on the target the way
// `sdm eval` measures it: faces flipped against the target's normals, degenerate or sliver faces,
// and faces crossing others. The finish's repairs (flip_repair.h, coverage_repair.h) decide which
// moves to keep.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "core/tuning.h"
#include "geometry/face_box_grid.h"
#include "geometry/outward_box.h"
#include "geometry/mesh_topology.h"
#include "param/lifted_relaxation.h"
#include "param/spherical_atlas.h"
#include "surface/target_surface.h"

namespace sdm {

/// Flipped or degenerate as `sdm eval` counts them.
/// `cornerFaces`: as for faceOnTarget.
bool isFlippedOrDegenerate(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const TargetSurface& target,
                           std::span<const std::uint32_t> cornerFaces = {});

/// The faces (ascending) that `sdm eval` counts as flipped or degenerate.
std::vector<std::uint32_t> flippedOrDegenerateFaces(std::span<const glm::uvec3> triangles, const LiftedMesh& mesh,
                                                    const TargetSurface& target);

class StarMover {
 public:
  StarMover(const SphericalAtlas& atlas, const MeshTopology& topology, std::span<const glm::uvec3> triangles,
            const TargetSurface& target, LiftedMesh& mesh)
      : atlas_(atlas), topology_(topology), triangles_(triangles), target_(target), mesh_(mesh) {}

  /// Whether badnessAround counts crossings of other faces (off at first). Turning it on grids the
  /// faces where they are now; the mover keeps the grid up to date as it moves vertices.
  void countCrossings(bool on);

  /// What `sdm eval` would count among a star's faces: faces flipped or degenerate, and
  /// crossings of other faces.
  struct Defects {
    std::size_t flipped = 0, crossings = 0;
    bool noWorseThan(const Defects& other) const { return flipped <= other.flipped && crossings <= other.crossings; }
  };

  /// Every face that may cross a face of v's star while v stays within the box of `places`:
  /// gathered once, then what badnessAround tests its candidates against.
  struct Neighbourhood {
    OutwardBox box;  // of the ring and the places: v anywhere inside, its faces stay inside
    bool holds(const glm::vec3& p) const { return box.holds(p); }
    std::vector<OutwardBox> boxes;
    std::vector<std::uint32_t> faces;
  };
  void gatherAround(std::uint32_t v, std::span<const glm::vec3> places, Neighbourhood& out) const;

  /// Flipped-face badness of v's faces with v at `moved`, on target face `movedOn` (0 when all
  /// agree with the target with room), plus one for each other face they cross. Stops counting
  /// once the sum reaches `bound`; with `defects`, counts everything and fills them in as well.
  /// With `near`, gathered for v, the crossings are looked for there when it holds `moved`.
  /// Calls from several threads may run at once (while nothing moves).
  double badnessAround(std::uint32_t v, const glm::vec3& moved, std::uint32_t movedOn,
                       double bound = std::numeric_limits<double>::infinity(), Defects* defects = nullptr,
                       const Neighbourhood* near = nullptr) const;

  /// Sphere points inside v's star at several depths: toward each neighbour, toward the middle of
  /// each edge of the ring, toward the ring's centre (the positivity test refuses what leaves it).
  /// `depths`: fractions of the way there.
  std::vector<glm::dvec3> starCandidates(std::uint32_t v, std::span<const double> depths = tuning::kStarDepths) const;

  /// Target points near v's ring: v moved in space toward each neighbour, each ring edge's middle
  /// and the ring's centre (same depths as starCandidates), then projected onto the target by a
  /// walk from where v is (so it stays on the same sheet of a thin part).
  std::vector<AtlasPoint> surfaceCandidates(std::uint32_t v, std::span<const double> depths = tuning::kStarDepths) const;

  /// Whether every face around v stays clearly positive on the sphere with v at y.
  bool positiveAround(std::uint32_t v, const glm::dvec3& y) const;

  /// v's place on the target when it moves to sphere point y.
  AtlasPoint locate(std::uint32_t v, const glm::dvec3& y) const { return atlas_.locate(y, mesh_.at[v].face); }
  glm::vec3 lift(const AtlasPoint& at) const { return glm::vec3(atlas_.lift(at)); }

  /// Commits the move of v to sphere point y, found at `at`.
  void moveTo(std::uint32_t v, const glm::dvec3& y, const AtlasPoint& at);
  /// Commits the move of v to a target point; its sphere point follows through the atlas (the
  /// faces around it may then turn on the sphere).
  void moveTo(std::uint32_t v, const AtlasPoint& at) { moveTo(v, atlas_.toSphere(at.face, at.bary), at); }

 private:
  glm::vec3 at(std::uint32_t u, std::uint32_t v, const glm::vec3& moved) const {
    return u == v ? moved : glm::vec3(mesh_.surface[u]);
  }
  std::size_t intersections(const glm::uvec3& t, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                            const Neighbourhood* near) const;

  const SphericalAtlas& atlas_;
  const MeshTopology& topology_;
  std::span<const glm::uvec3> triangles_;
  const TargetSurface& target_;
  LiftedMesh& mesh_;
  void regrid();

  // Candidates for the crossing tests: the faces as gridded, and the faces moved since.
  bool crossings_ = false;
  FaceBoxGrid grid_;
  std::vector<glm::vec3> gridded_;
  std::vector<std::uint32_t> movedFaces_;
  // Every face's box where it is now, rounded outward to float: a face whose box this one misses
  // misses it in double too, and is passed over before anything else of it is read.
  std::vector<OutwardBox> boxes_;
  void rebox(std::uint32_t face);
  // Per face, the query that last saw it (a query may meet one face more than once); one set per
  // thread, so that candidates can be measured side by side.
  struct SeenMarks {
    std::vector<std::uint32_t> by;
    std::uint32_t query = 0;
    void nextQuery(std::size_t faces) {
      if (by.size() != faces || ++query == 0) by.assign(faces, 0), query = 1;
    }
  };
  mutable tbb::enumerable_thread_specific<SeenMarks> seen_;
};

}  // namespace sdm
