#pragma once
// One builder per primitive kind, behind makePrimitive's dispatch. Each builder assumes the spec
// has passed validatePrimitiveSpec and returns a mesh centred at spec.center with per-vertex
// outward unit normals.
#include <optional>
#include <string>

#include "mesh/mesh.h"
#include "primitives/primitives.h"

namespace sdm {

/// Throws InputError (prefixed with `label`) when a value is out of range for spec.kind:
/// a non-positive size, a level beyond what fits in memory, a capsule shorter than its diameter.
void validatePrimitiveSpec(const PrimitiveSpec& spec, const std::string& label);

/// "sphere:L=4,r=1,center=0x0x0": the spec written back, for error messages.
std::string describePrimitiveSpec(const PrimitiveSpec& spec);

Mesh makeIcosphere(const PrimitiveSpec& spec);
Mesh makeEllipsoid(const PrimitiveSpec& spec);
Mesh makeCylinder(const PrimitiveSpec& spec);
Mesh makeCapsule(const PrimitiveSpec& spec);
Mesh makeBox(const PrimitiveSpec& spec);
Mesh makeHumanoid(const PrimitiveSpec& spec);
Mesh makeQuadruped(const PrimitiveSpec& spec);

/// Vertices makePrimitive makes for a spec that passed validatePrimitiveSpec's other checks,
/// computed (in double, so never overflowing) without making the mesh; none for humanoid and
/// quadruped, whose sampling grids are bounded by their resolution instead.
std::optional<double> plannedVertexCount(const PrimitiveSpec& spec);
double cylinderVertexCount(const PrimitiveSpec& spec);
double capsuleVertexCount(const PrimitiveSpec& spec);
double boxVertexCount(const PrimitiveSpec& spec);

// Limits enforced by validatePrimitiveSpec (README's primitive line and primitives.h list them).
/// The level-10 sphere: 10,485,762 vertices, about 1 GB to make and write.
inline constexpr int kMaxIcosphereLevel = 10;
inline constexpr int kMinSegments = 3;
/// The default cylinder (radius 1, height 2) has 9,248,770 vertices at 4,096 segments.
inline constexpr int kMaxSegments = 4096;
/// A cube has 10,140,002 vertices at resolution 1,300.
inline constexpr int kMaxBoxResolution = 1300;
inline constexpr int kMinImplicitResolution = 24;   // below this, limbs are narrower than ~2 cells
inline constexpr int kMaxImplicitResolution = 400;  // the sample grid grows with its cube
/// No primitive has more vertices than the largest sphere: `sdm primitive sphere:L10 -o p.ply`
/// peaks at 0.99 GB and takes 2.5 s on this project's 2-core Debian 12 machine.
inline constexpr double kMaxPrimitiveVertices = 10485762;
/// Radius, height, radii and size: within these, squared lengths and their products stay far
/// inside float's range.
inline constexpr float kMinPrimitiveLength = 1e-6f;
inline constexpr float kMaxPrimitiveLength = 1e6f;
/// A centre at most this many times the shape's smallest length from the origin: floats keep
/// the shape's vertices apart (sphere:L10 at 10^4 radii from the origin has no degenerate face,
/// at 10^5 it has 4,096: `sdm primitive sphere:L10,center=1e5x0x0 -o q.ply && sdm info q.ply`).
inline constexpr float kMaxCentreOffset = 1000.0f;

}  // namespace sdm
