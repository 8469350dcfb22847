#include "render/subdivision.h"

#include <unordered_map>

namespace sdm {

SubdividedMesh subdivideMidpoints(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, int levels) {
  SubdividedMesh out;
  out.positions.assign(positions.begin(), positions.end());
  out.triangles.assign(triangles.begin(), triangles.end());
  out.parentFace.resize(triangles.size());
  for (std::uint32_t f = 0; f < out.parentFace.size(); ++f) out.parentFace[f] = f;
  for (int level = 0; level < levels; ++level) {
    std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
    midpoints.reserve(out.triangles.size() * 2);
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const std::uint64_t key = a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
      const auto [it, added] = midpoints.try_emplace(key, std::uint32_t(out.positions.size()));
      if (added) out.positions.push_back(0.5f * (out.positions[a] + out.positions[b]));
      return it->second;
    };
    std::vector<glm::uvec3> finer;
    std::vector<std::uint32_t> parents;
    finer.reserve(out.triangles.size() * 4);
    parents.reserve(out.triangles.size() * 4);
    for (std::size_t f = 0; f < out.triangles.size(); ++f) {
      const glm::uvec3 t = out.triangles[f];
      const std::uint32_t ab = midpoint(t.x, t.y), bc = midpoint(t.y, t.z), ca = midpoint(t.z, t.x);
      finer.insert(finer.end(), {{t.x, ab, ca}, {ab, t.y, bc}, {ca, bc, t.z}, {ab, bc, ca}});
      parents.insert(parents.end(), 4, out.parentFace[f]);
    }
    out.triangles = std::move(finer);
    out.parentFace = std::move(parents);
  }
  return out;
}

int samplingLevelsFor(std::size_t faces) {
  if (faces <= 100000) return 2;
  if (faces <= 500000) return 1;
  return 0;
}

}  // namespace sdm
