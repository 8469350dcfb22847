#pragma once
// The plain form in which the target-preparation stages hand surfaces to one another: positions and
// triangles, no topology assumed. Each CGAL stage converts it to its own structure inside its file.
#include <glm/vec3.hpp>

#include <vector>

namespace sdm {

struct TriangleSoup {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;  // counter-clockwise seen from outside, once oriented
};

/// Sum of the triangles' areas.
double soupArea(const TriangleSoup& soup);

/// The connected pieces (triangles sharing vertices), vertices renumbered, largest area first.
std::vector<TriangleSoup> splitPieces(const TriangleSoup& soup);

/// The connected piece of largest area; its share of the area in `areaShare`.
TriangleSoup largestPiece(const TriangleSoup& soup, double& areaShare);

/// Renumbers vertices by position (lexicographic) and sorts the triangles, each starting at its
/// smallest index: a surface that CGAL builds in an order depending on memory addresses comes out
/// the same on every run.
void canonicalOrder(TriangleSoup& soup);

/// Turns a closed surface's triangles outward if they face in (signed volume below zero).
/// Returns whether it turned them.
bool orientOutward(TriangleSoup& closed);

}  // namespace sdm
