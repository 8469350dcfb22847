#pragma once
// Small meshes built in code, each with a known topology, for validation and algorithm tests.
#include "mesh/mesh.h"

namespace sdm::test {

/// Regular tetrahedron, outward, closed, genus 0.
Mesh tetrahedron();
/// Unit octahedron, outward, closed, genus 0.
Mesh octahedron();
/// Torus as a rows x columns quad grid split into triangles: closed, genus 1.
Mesh torus(int rows = 8, int columns = 12);
/// Signed volume (positive for a closed, outward mesh).
double signedVolume(const Mesh& mesh);

}  // namespace sdm::test
