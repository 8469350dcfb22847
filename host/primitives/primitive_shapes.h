#pragma once
// One builder per primitive kind, behind makePrimitive's dispatch. Each builder assumes the spec
// has passed validatePrimitiveSpec and returns a mesh centred at spec.center with per-vertex
// outward unit normals.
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

/// Limits enforced by validatePrimitiveSpec.
inline constexpr int kMaxIcosphereLevel = 10;  // 10,485,762 vertices
inline constexpr int kMinSegments = 3;
inline constexpr int kMaxSegments = 100000;
inline constexpr int kMaxBoxResolution = 2000;
inline constexpr int kMinImplicitResolution = 24;   // below this, limbs are narrower than ~2 cells
inline constexpr int kMaxImplicitResolution = 400;  // the sample grid grows with its cube

}  // namespace sdm
