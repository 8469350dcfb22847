#include "param/vertex_colouring.h"

namespace sdm {

std::vector<std::vector<std::uint32_t>> colourVertices(const MeshTopology& topology) {
  const std::size_t n = topology.vertexCount();
  std::vector<int> colour(n, -1);
  std::vector<std::vector<std::uint32_t>> classes;
  std::vector<char> used;
  for (std::uint32_t v = 0; v < n; ++v) {
    used.assign(classes.size() + 1, 0);
    for (std::uint32_t w : topology.ring(v))
      if (colour[w] >= 0) used[std::size_t(colour[w])] = 1;
    std::size_t c = 0;
    while (used[c]) ++c;
    if (c == classes.size()) classes.emplace_back();
    colour[v] = int(c);
    classes[c].push_back(v);
  }
  return classes;
}

}  // namespace sdm
