#pragma once
// Small meshes built in code, each with a known topology, for validation and algorithm tests.
#include <string>

#include "mesh/mesh.h"

namespace sdm::test {

/// Regular tetrahedron, outward, closed, genus 0.
Mesh tetrahedron();
/// Unit octahedron, outward, closed, genus 0.
Mesh octahedron();
/// Torus as a rows x columns quad grid split into triangles: closed, genus 1.
Mesh torus(int rows = 8, int columns = 12);
/// A unit cube as OBJ text whose six faces each map the whole texture (vt 1..4 at each face's
/// corners, in order): 8 `v` lines, seams along every edge; `distinctCorners` is the number of
/// distinct (vertex, texture coordinate) pairs, the vertex count once split at the seams.
struct SeamedCube {
  std::string text;
  std::size_t distinctCorners = 0;
};
SeamedCube seamedCubeObj();
/// Signed volume (positive for a closed, outward mesh).
double signedVolume(const Mesh& mesh);

}  // namespace sdm::test
