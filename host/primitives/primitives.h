#pragma once
// Built-in shapes, usable as templates and as targets: `sphere`, `sphere:L5`, `cylinder:r=0.5,h=2`.
//
// Every primitive is closed, genus 0, outward-oriented (positive signed volume) and free of
// degenerate faces. Shapes with a closed form also give an AnalyticSurface so that a fit onto
// them can put vertices exactly on the surface.
//
// Shapes and their defaults (z is up / the axis; everything is centred at `center`; meshes carry
// outward unit vertex normals; the same spec always gives the bit-identical mesh):
//   sphere     radius 1; icosphere of level 4 (2,562 vertices), every vertex exactly on the radius.
//   ellipsoid  semi-axes 1 x 0.75 x 0.5 along x, y, z; the level-4 icosphere scaled by them.
//   cylinder   radius 1, height 2 along z, 64 vertices around; closed by flat caps made of
//              concentric rings (2,306 vertices).
//   capsule    radius 1, total height 2 along z (the defaults give a sphere; the straight part is
//              height - 2*radius, so height must be at least the diameter), 64 vertices around.
//   box        edge lengths 1 x 1 x 1; `resolution` (48) cells along the longest edge and
//              proportionally many along the others, so cells stay near square (13,826 vertices).
//   humanoid   "Cylinderman": height 2 (feet to top of head) along z, 0.8*height wide along x
//              (arms held 45 degrees out from the body, legs apart), 0.24*height deep along y.
//              A smooth blend of capsules polygonized on a grid of `resolution` (48) cells across
//              the height and remeshed (about 3,900 vertices; resolution 24 to 400).
//   quadruped  "Animal": body (without head and tail) size.x = 1 long along x, head and neck
//              towards +x, tail towards -x, four legs; 1.455 x 0.37 x 1.05 overall, each axis
//              scaled by size. Built like the humanoid (about 8,500 vertices at resolution 48;
//              with a non-uniform size the cells follow the most squeezed axis).
// Limits (primitive_shapes.h): level 0 to 10, segments 3 to 4096, box resolution 1 to 1300,
// humanoid and quadruped resolution 24 to 400; radius, height, radii and size 1e-06 to 1e+06; the
// centre at most 1000 times the shape's smallest length from the origin; at most 10,485,762
// vertices (the level-10 sphere's), checked before anything is made.
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace sdm {

struct PrimitiveSpec {
  std::string kind;  // sphere ellipsoid cylinder capsule box humanoid quadruped
  glm::vec3 center{0.0f};
  int level = 4;                       // icosphere subdivision: 10*4^level+2 vertices (sphere, ellipsoid)
  float radius = 1.0f;                 // sphere, cylinder, capsule
  glm::vec3 radii{1.0f, 0.75f, 0.5f};  // ellipsoid semi-axes
  float height = 2.0f;                 // cylinder and capsule: total height along z; humanoid: total height
  glm::vec3 size{1.0f};                // box edge lengths; quadruped: body length along x is size.x
  int segments = 64;                   // cylinder/capsule: vertices around the axis
  int resolution = 48;  // box: cells per edge; humanoid/quadruped: grid cells across the height
};

/// Kinds that parsePrimitiveSpec accepts.
const std::vector<std::string>& primitiveKinds();

/// True when `text` names a primitive ("sphere", "sphere:L5", "box:size=1x2x3").
bool looksLikePrimitiveSpec(const std::string& text);

/// Parses "kind[:key=value,...]". Keys: L or level, r or radius, radii=AxBxC, h or height,
/// size=AxBxC (or one number), segments, res or resolution, center=XxYxZ; "sphere:L5" is short
/// for level=5. Throws InputError naming the bad part.
PrimitiveSpec parsePrimitiveSpec(const std::string& text);

Mesh makePrimitive(const PrimitiveSpec& spec);

/// The closest point on a surface and its outward unit normal.
struct SurfacePoint {
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
};

class AnalyticSurface {
 public:
  virtual ~AnalyticSurface() = default;
  virtual SurfacePoint closestPoint(const glm::vec3& query) const = 0;
  /// Negative inside, positive outside (exact Euclidean distance where the shape allows).
  virtual float signedDistance(const glm::vec3& query) const = 0;
};

/// Exact closest-point queries for sphere, ellipsoid, cylinder (capped), capsule and box; null for
/// shapes without a closed form (humanoid, quadruped), which are used through their mesh.
std::unique_ptr<AnalyticSurface> makeAnalyticSurface(const PrimitiveSpec& spec);

}  // namespace sdm
