#pragma once
// A closed surface through a point cloud (CGAL Point Set Processing and Poisson surface
// reconstruction, Kazhdan et al. 2006): outliers found by their distance to their neighbours,
// normals estimated by jet fitting and oriented along a minimum spanning tree (Hoppe et al. 1992)
// where the cloud has none, and the indicator function's level set meshed.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "target/triangle_soup.h"

namespace sdm {

/// Mean distance from each point to its nearest neighbours, averaged over the cloud.
double averageSpacing(std::span<const glm::vec3> points);

/// Indices of the points whose mean distance to their neighbours is at most `maxSpacings` times
/// the cloud's average spacing, ascending.
std::vector<std::uint32_t> inlierIndices(std::span<const glm::vec3> points, double maxSpacings);

/// Points moved onto the jet (local polynomial) surface fitted to their neighbours.
std::vector<glm::vec3> smoothPoints(std::span<const glm::vec3> points);

struct EstimatedNormals {
  std::vector<glm::vec3> normals;   // one per point, unit
  std::vector<std::size_t> pieces;  // points in each oriented piece of the neighbour graph, largest first
  std::size_t unoriented = 0;       // points in pieces past tuning::kMaxOrientedPieces (their jet normals' sign is arbitrary)
  /// Points outside the largest piece: their orientation does not follow from its.
  std::size_t outsideLargestPiece() const {
    std::size_t all = unoriented;
    for (std::size_t n : pieces) all += n;
    return pieces.empty() ? all : all - pieces.front();
  }
};

/// Jet-fitted normals, each piece of the points' neighbour graph oriented by a spanning tree from
/// its highest point (its normal there points up).
EstimatedNormals estimateNormals(std::span<const glm::vec3> points);

/// The Poisson surface of oriented points; empty when the reconstruction fails.
TriangleSoup poissonSurface(std::span<const glm::vec3> points, std::span<const glm::vec3> normals, double spacing);

}  // namespace sdm
