#pragma once
// Coarse-to-fine construction of a valid spherical configuration of a mesh (Praun & Hoppe 2003):
// the mesh is simplified to a tetrahedron, the tetrahedron is placed on the sphere, and the
// collapses are undone one by one. A returning vertex is placed just beside the vertex it had
// collapsed into, on the side where all its faces are positive (such a side always exists), and a
// VertexRelaxer then moves it and its neighbours without ever turning a face over. Each time the
// mesh has grown by half, every vertex is relaxed again, so the layout is settled coarse to fine.
//
// What "relaxed" means is the relaxer's business: distortion of the mesh's own shape on the
// sphere (a sphere map, sphere_embedding.h), or distortion measured on a target surface the
// sphere maps onto (a fit, fold_free_finish.h).
#include <algorithm>
#include <array>
#include <functional>
#include <span>
#include <vector>

#include <glm/mat2x2.hpp>
#include <glm/vec3.hpp>

#include "core/progress.h"
#include "core/tuning.h"

namespace sdm {

/// The embedding as it grows: sphere positions and the faces alive at the current level, with
/// the corners they have there.
struct EmbeddingLevel {
  std::vector<glm::dvec3>& sphere;
  std::span<const glm::uvec3> faces;  // every face of the mesh; only alive ones are listed below
  const std::vector<std::vector<std::uint32_t>>& vertexFaces;  // alive faces around each vertex
  /// The reference triangle of a face at this level (its current corners' rest triangle, scaled so
  /// the level's faces share `referenceArea`): inverse edge matrix and area.
  std::function<void(std::uint32_t face, glm::dmat2& inverse, double& area)> reference;
};

class VertexRelaxer {
 public:
  virtual ~VertexRelaxer() = default;
  /// Vertex v has just been placed on the sphere beside `parent` (or is a base vertex: parent = v).
  virtual void placed(std::uint32_t v, std::uint32_t parent, const EmbeddingLevel& level) = 0;
  /// Moves v to lower its faces' energy, keeping every face positive on the sphere. Called in
  /// parallel for vertices that share no face.
  virtual void relax(std::uint32_t v, const EmbeddingLevel& level) = 0;
};

struct ProgressiveOptions {
  int insertionPasses = tuning::kEmbeddingInsertionPasses;  // relaxations of the returning vertex and its parent
  int levelSweeps = tuning::kEmbeddingLevelSweeps;  // sweeps over all vertices each time the mesh has grown by half
  double referenceArea = 4.0 * 3.14159265358979323846;  // what the reference triangles add up to
  const char* phase = "sphere map";
};

/// Turns the base: given the four base vertices and a valid placement of them (a regular
/// tetrahedron), returns a rotation of that placement (anything else may break validity).
using BaseRotation = std::function<std::array<glm::dvec3, 4>(const std::array<std::uint32_t, 4>& baseVertices,
                                                             const std::array<glm::dvec3, 4>& placement)>;

/// Builds the configuration and returns the sphere positions.
std::vector<glm::dvec3> embedProgressively(std::span<const glm::vec3> rest, std::span<const glm::uvec3> triangles,
                                           const BaseRotation& base, VertexRelaxer& relaxer,
                                           const ProgressiveOptions& options, ProgressSink& progress);

/// det[a, b, c]: positive when the spherical triangle abc is counter-clockwise seen from outside.
/// Computed as a . ((b - a) x (c - a)), whose rounding error is relative to the triangle's size,
/// so tiny triangles keep a reliable sign.
inline double sphericalOrientation(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 u = b - a, v = c - a;
  return a.x * (u.y * v.z - u.z * v.y) - a.y * (u.x * v.z - u.z * v.x) + a.z * (u.x * v.y - u.y * v.x);
}

}  // namespace sdm

namespace sdm {

/// Positive with a margin relative to the triangle's size: its smallest height is at least
/// tuning::kPositiveHeightShare of its longest edge, so rounding the positions to float (the
/// output) cannot turn it over; the same rule as the ring optimizer's.
inline bool clearlyPositiveOnSphere(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 u = b - a, v = c - a, w = c - b;
  const double longest2 = std::max({u.x * u.x + u.y * u.y + u.z * u.z, v.x * v.x + v.y * v.y + v.z * v.z,
                                    w.x * w.x + w.y * w.y + w.z * w.z});
  return sphericalOrientation(a, b, c) > tuning::kPositiveHeightShare * longest2;
}

}  // namespace sdm
