#pragma once
// Lowers a closed surface's genus to 0 by surgery: the shortest cycle that does not bound a disc
// (CGAL Surface_mesh_topology's shortest non-contractible cycle, Euclidean edge lengths) goes
// around a handle's thinnest part; the surface is cut open along it and both sides are closed by
// faired patches. Everything but the cut stays where it was, so the data stays on the surface.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "target/triangle_soup.h"

namespace sdm {

struct HandleCuts {
  TriangleSoup surface;         // genus 0 when `genusZero`
  std::vector<std::uint8_t> onData;  // per triangle: the input's label, 0 for the patches
  bool genusZero = false;
  long long genusBefore = 0;
  std::size_t cuts = 0;
  double longestCut = 0.0;      // length of the longest cycle cut
  std::size_t verticesAdded = 0;
  double areaAdded = 0.0;       // by the patches
};

/// `closed`: closed, manifold, connected and oriented, of genus `genus`; `onData` labels its
/// triangles (empty: all 1). Gives up (genusZero false) when a cut would split the surface or a
/// patch cannot be made.
HandleCuts cutHandles(const TriangleSoup& closed, long long genus, std::span<const std::uint8_t> onData = {});

}  // namespace sdm
