#pragma once
// A template and target that crosses itself, for the CLI tests of what sdm does there.
#include "mesh/mesh.h"
#include "primitives/primitives.h"

namespace sdm::test {

/// sphere:L2 with one vertex pushed through the sphere to beyond the far side: its fan of faces
/// passes through the faces there, and the mesh is still closed, manifold and genus 0.
inline Mesh sphereThroughItself() {
  Mesh sphere = makePrimitive(parsePrimitiveSpec("sphere:L2"));
  sphere.positions[0] = -1.5f * sphere.positions[0];
  return sphere;
}

}  // namespace sdm::test
