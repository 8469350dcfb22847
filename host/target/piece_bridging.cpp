#include "target/piece_bridging.h"

#include <glm/geometric.hpp>

#include <array>
#include <limits>

#include "geometry/triangle_geometry.h"
#include "geometry/triangle_scene.h"

namespace sdm {
namespace {

struct Nearest {
  std::size_t piece = 0;
  std::uint32_t vertex = 0;  // in the piece
  SurfaceHit hit;            // on the joined surface
};

// The vertex of the remaining pieces nearest to the joined surface; nothing when a vertex lies
// inside it or nearer than `minGap` (the pieces touch or nest).
std::optional<Nearest> nearestPiece(const BridgedPieces& joined, const std::vector<ClosedPiece>& pieces,
                                    const std::vector<std::uint8_t>& done, double minGap) {
  const TriangleScene scene(joined.surface.positions, joined.surface.triangles);
  std::optional<Nearest> best;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (done[i]) continue;
    const TriangleSoup& piece = pieces[i].surface;
    for (std::uint32_t v = 0; v < piece.positions.size(); ++v) {
      const SurfaceHit hit = scene.closestPoint(piece.positions[v]);
      if (!hit.valid) continue;
      const glm::uvec3 t = joined.surface.triangles[hit.face];
      const glm::vec3 n = triangleAreaVector(joined.surface.positions[t.x], joined.surface.positions[t.y], joined.surface.positions[t.z]);
      if (hit.distance < minGap || glm::dot(piece.positions[v] - hit.point, n) <= 0.0f) return std::nullopt;
      if (!best || hit.distance < best->hit.distance) best = Nearest{i, v, hit};
    }
  }
  return best;
}

}  // namespace

std::optional<BridgedPieces> bridgePieces(const std::vector<ClosedPiece>& pieces, double minGap) {
  if (pieces.empty()) return std::nullopt;
  BridgedPieces joined{pieces.front().surface, pieces.front().onData, 0, 0.0};
  std::vector<std::uint8_t> done(pieces.size(), 0);
  done[0] = 1;
  for (std::size_t round = 1; round < pieces.size(); ++round) {
    const std::optional<Nearest> nearest = nearestPiece(joined, pieces, done, minGap);
    if (!nearest) return std::nullopt;
    const ClosedPiece& piece = pieces[nearest->piece];
    done[nearest->piece] = 1;
    // The piece's face at its nearest vertex that faces the joined surface best.
    const glm::vec3 b = piece.surface.positions[nearest->vertex], target = nearest->hit.point;
    std::size_t faceB = 0;
    float facing = -std::numeric_limits<float>::infinity();
    for (std::size_t f = 0; f < piece.surface.triangles.size(); ++f) {
      const glm::uvec3 t = piece.surface.triangles[f];
      if (t.x != nearest->vertex && t.y != nearest->vertex && t.z != nearest->vertex) continue;
      const float d = glm::dot(triangleNormal(piece.surface.positions[t.x], piece.surface.positions[t.y], piece.surface.positions[t.z]),
                               glm::normalize(target - b));
      if (d > facing) facing = d, faceB = f;
    }
    const std::uint32_t offset = std::uint32_t(joined.surface.positions.size());
    const glm::uvec3 a = joined.surface.triangles[nearest->hit.face];
    const glm::uvec3 bFace = piece.surface.triangles[faceB] + offset;
    joined.surface.positions.insert(joined.surface.positions.end(), piece.surface.positions.begin(), piece.surface.positions.end());
    for (std::size_t f = 0; f < piece.surface.triangles.size(); ++f) {
      if (f == faceB) continue;
      joined.surface.triangles.push_back(piece.surface.triangles[f] + offset);
      joined.onData.push_back(piece.onData[f]);
    }
    joined.surface.triangles.erase(joined.surface.triangles.begin() + std::ptrdiff_t(nearest->hit.face));
    joined.onData.erase(joined.onData.begin() + std::ptrdiff_t(nearest->hit.face));
    // The two triangles face each other: a's corners pair with b's in reverse order, turned so
    // that the tube's sides are shortest.
    const auto& p = joined.surface.positions;
    int bestShift = 0;
    float shortest = std::numeric_limits<float>::infinity();
    for (int shift = 0; shift < 3; ++shift) {
      float length = 0.0f;
      for (int i = 0; i < 3; ++i) length += glm::length(p[a[i]] - p[bFace[(shift - i + 3) % 3]]);
      if (length < shortest) shortest = length, bestShift = shift;
    }
    auto partner = [&](int i) { return bFace[(bestShift - i + 6) % 3]; };
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a0 = a[i], a1 = a[(i + 1) % 3], b0 = partner(i), b1 = partner(i + 1);
      joined.surface.triangles.push_back({a0, a1, b1});
      joined.surface.triangles.push_back({a0, b1, b0});
      joined.onData.insert(joined.onData.end(), {0, 0});
    }
    ++joined.bridges;
    joined.longestBridge = std::max(joined.longestBridge, double(shortest) / 3.0);
  }
  return joined;
}

}  // namespace sdm
