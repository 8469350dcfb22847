#include "fit/data_snap.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

#include "core/stopwatch.h"
#include "core/tuning.h"
#include "geometry/triangle_geometry.h"

namespace sdm {
namespace {

using tuning::kSnapMaxMendedFaces;
using tuning::kSnapMaxRounds;
using tuning::kSnapMinNormalCosine;

// True when the face has turned against or collapsed from its orientation before the snap.
bool spoiled(const glm::vec3& before, std::span<const glm::vec3> p, const glm::uvec3& t) {
  const glm::dvec3 a(p[t.x]), b(p[t.y]), c(p[t.z]);
  if (isDegenerateTriangle(a, b, c)) return true;
  return glm::dot(glm::dvec3(triangleAreaVector(p[t.x], p[t.y], p[t.z])), glm::dvec3(before)) <= 0.0;
}

}  // namespace

SnapResult snapOntoData(std::vector<glm::vec3>& positions, std::span<const glm::uvec3> triangles, const TargetSurface& proxy,
                        const TargetSurface& data, float reach, std::span<const std::uint8_t> fixed,
                        const BadFaces& badFaces) {
  const auto started = std::chrono::steady_clock::now();
  SnapResult result;
  const std::vector<glm::vec3> before = positions;
  std::vector<glm::vec3> normalBefore(triangles.size());
  std::vector<std::uint8_t> goodBefore(triangles.size());
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) {
    const glm::uvec3 t = triangles[f];
    normalBefore[f] = triangleAreaVector(before[t.x], before[t.y], before[t.z]);
    goodBefore[f] = !isDegenerateTriangle(glm::dvec3(before[t.x]), glm::dvec3(before[t.y]), glm::dvec3(before[t.z]));
  });
  std::vector<std::uint8_t> badBefore(triangles.size(), 0);
  for (std::uint32_t f : badFaces(before)) badBefore[f] = 1;
  std::vector<std::uint8_t> moved(positions.size(), 0);
  tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t v) {
    if (!fixed.empty() && fixed[v]) return;
    const TargetPoint onData = data.closest(before[v]);
    if (!(onData.distance <= reach)) return;
    const TargetPoint onProxy = proxy.closest(before[v]);
    if (glm::dot(onData.normal, onProxy.normal) < kSnapMinNormalCosine) return;
    positions[v] = onData.point;
    moved[v] = 1;
  });
  std::vector<std::uint32_t> badNow;  // the last round's bad faces, when it moved nothing back
  for (; result.rounds < kSnapMaxRounds; ++result.rounds) {
    std::vector<std::uint8_t> revert(positions.size(), 0);
    bool any = false;
    auto moveBack = [&](std::uint32_t f) {
      const glm::uvec3 t = triangles[f];
      if (!(moved[t.x] || moved[t.y] || moved[t.z])) return;
      for (int k = 0; k < 3; ++k) revert[t[k]] = moved[t[k]];
      any = true;
    };
    for (std::uint32_t f = 0; f < triangles.size(); ++f)
      if (goodBefore[f] && spoiled(normalBefore[f], positions, triangles[f])) moveBack(f);
    // The faces' local check passed everywhere: the report's own rule, which also sees crossings.
    if (!any) {
      badNow = badFaces(positions);
      for (std::uint32_t f : badNow)
        if (!badBefore[f]) moveBack(f);
    }
    if (!any) break;
    for (std::size_t v = 0; v < positions.size(); ++v)
      if (revert[v]) positions[v] = before[v], moved[v] = 0, ++result.reverted;
  }
  if (result.rounds == kSnapMaxRounds) {
    // Not settled: the snap is undone rather than left with bad faces it made.
    for (std::size_t v = 0; v < positions.size(); ++v)
      if (moved[v]) positions[v] = before[v], moved[v] = 0, ++result.reverted;
    result.undone = true;
  }
  if (!result.undone) {
    // Faces left bad against the data (a wrap bridging a concavity passes data that faces
    // elsewhere): their vertices try the data's closest point whatever its normal, and keep it
    // when every face bad then was bad before, and fewer are.
    std::vector<std::uint32_t> bad = std::move(badNow);
    const std::vector<std::uint32_t> tried(bad.begin(), bad.begin() + std::ptrdiff_t(std::min(bad.size(), kSnapMaxMendedFaces)));
    for (std::uint32_t f : tried) {
      if (!std::binary_search(bad.begin(), bad.end(), f)) continue;
      std::vector<std::pair<std::uint32_t, glm::vec3>> saved;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = triangles[f][k];
        if (moved[v] || (!fixed.empty() && fixed[v])) continue;
        const TargetPoint onData = data.closest(positions[v]);
        if (!(onData.distance <= reach)) continue;
        saved.emplace_back(v, positions[v]);
        positions[v] = onData.point;
      }
      if (saved.empty()) continue;
      std::vector<std::uint32_t> now = badFaces(positions);
      if (now.size() < bad.size() && std::includes(bad.begin(), bad.end(), now.begin(), now.end())) {
        for (const auto& [v, p] : saved) moved[v] = 1;
        result.mended += bad.size() - now.size();
        bad = std::move(now);
      } else {
        for (const auto& [v, p] : saved) positions[v] = p;
      }
    }
  }
  for (std::uint8_t m : moved) result.moved += m;
  result.seconds = secondsSince(started);
  return result;
}

}  // namespace sdm
