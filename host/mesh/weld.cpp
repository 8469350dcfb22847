#include "mesh/weld.h"

#include <cstring>
#include <unordered_map>

namespace sdm {
namespace {

struct PositionKey {
  std::uint32_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};

std::uint32_t canonicalBits(float value) {
  if (value == 0.0f) value = 0.0f;  // -0 and +0 weld together
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

struct PositionKeyHash {
  std::size_t operator()(const PositionKey& key) const {
    std::uint64_t h = key.x * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) + key.y * 0xBF58476D1CE4E5B9ull;
    h ^= (h >> 31) + key.z * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
};

}  // namespace

Welding weldByPosition(std::span<const glm::vec3> positions) {
  Welding welding;
  welding.toWelded.resize(positions.size());
  std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> firstIndex;
  firstIndex.reserve(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3& p = positions[i];
    const PositionKey key{canonicalBits(p.x), canonicalBits(p.y), canonicalBits(p.z)};
    auto [it, inserted] = firstIndex.try_emplace(key, static_cast<std::uint32_t>(welding.firstFileVertex.size()));
    if (inserted) welding.firstFileVertex.push_back(static_cast<std::uint32_t>(i));
    welding.toWelded[i] = it->second;
  }
  return welding;
}

namespace {

// Union-find over small index sets.
std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Splits welded vertices whose faces form several fans that share no file vertex.
void unweldPinches(const Mesh& mesh, Welding& welding) {
  const std::size_t fileCount = mesh.positions.size();
  std::vector<std::uint32_t> copies(welding.weldedCount(), 0);
  for (std::uint32_t w : welding.toWelded) ++copies[w];
  // Corners at welded vertices that more than one file vertex landed on.
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> corners;  // welded -> face * 3 + k
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t file = mesh.triangles[f][k];
      if (file < fileCount && copies[welding.toWelded[file]] > 1) corners[welding.toWelded[file]].push_back(f * 3 + k);
    }
  for (auto& [welded, list] : corners) {
    const std::size_t n = list.size();
    std::vector<std::uint32_t> parent(n);
    for (std::uint32_t i = 0; i < n; ++i) parent[i] = i;
    // Corners are in one fan when their faces share a spoke (an edge out of this point) or the
    // same file vertex.
    std::unordered_map<std::uint64_t, std::uint32_t> firstWithKey;
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t f = list[i] / 3, k = list[i] % 3;
      const glm::uvec3 t = mesh.triangles[f];
      const std::uint64_t keys[3] = {(std::uint64_t(1) << 63) | t[k],
                                     welding.toWelded[t[(k + 1) % 3]], welding.toWelded[t[(k + 2) % 3]]};
      for (std::uint64_t key : keys) {
        auto [it, inserted] = firstWithKey.try_emplace(key, i);
        if (!inserted) parent[findRoot(parent, i)] = findRoot(parent, it->second);
      }
    }
    std::unordered_map<std::uint32_t, std::uint32_t> idOfRoot;
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t root = findRoot(parent, i);
      const std::uint32_t file = mesh.triangles[list[i] / 3][list[i] % 3];
      auto [it, inserted] = idOfRoot.try_emplace(root, welded);
      if (inserted && idOfRoot.size() > 1) {
        it->second = static_cast<std::uint32_t>(welding.firstFileVertex.size());
        welding.firstFileVertex.push_back(file);
      }
      welding.toWelded[file] = it->second;
    }
  }
  // Each welded vertex's first file vertex, now that some file vertices moved to new ids.
  std::fill(welding.firstFileVertex.begin(), welding.firstFileVertex.end(), UINT32_MAX);
  for (std::uint32_t i = 0; i < fileCount; ++i)
    if (welding.firstFileVertex[welding.toWelded[i]] == UINT32_MAX) welding.firstFileVertex[welding.toWelded[i]] = i;
}

}  // namespace

WeldedMesh weld(const Mesh& mesh) {
  WeldedMesh result;
  result.welding = weldByPosition(mesh.positions);
  unweldPinches(mesh, result.welding);
  result.positions.reserve(result.welding.weldedCount());
  for (std::uint32_t fileVertex : result.welding.firstFileVertex) result.positions.push_back(mesh.positions[fileVertex]);
  result.triangles.reserve(mesh.triangles.size());
  for (const glm::uvec3& t : mesh.triangles)
    result.triangles.emplace_back(result.welding.toWelded[t.x], result.welding.toWelded[t.y], result.welding.toWelded[t.z]);
  return result;
}

void scatterWeldedPositions(const Welding& welding, std::span<const glm::vec3> welded,
                            std::vector<glm::vec3>& filePositions) {
  filePositions.resize(welding.toWelded.size());
  for (std::size_t i = 0; i < welding.toWelded.size(); ++i) filePositions[i] = welded[welding.toWelded[i]];
}

}  // namespace sdm
