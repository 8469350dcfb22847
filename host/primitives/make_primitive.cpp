#include "primitives/primitive_shapes.h"
#include "primitives/primitives.h"

namespace sdm {

Mesh makePrimitive(const PrimitiveSpec& spec) {
  validatePrimitiveSpec(spec, describePrimitiveSpec(spec));
  if (spec.kind == "sphere") return makeIcosphere(spec);
  if (spec.kind == "ellipsoid") return makeEllipsoid(spec);
  if (spec.kind == "cylinder") return makeCylinder(spec);
  if (spec.kind == "capsule") return makeCapsule(spec);
  if (spec.kind == "box") return makeBox(spec);
  if (spec.kind == "humanoid") return makeHumanoid(spec);
  return makeQuadruped(spec);  // validatePrimitiveSpec accepts no other kind
}

}  // namespace sdm
