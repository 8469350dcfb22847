#include "primitives/ring_strips.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sdm {
namespace {

constexpr double kTurn = 2.0 * std::numbers::pi;

// Angle of vertex i of a ring, continued past the end by whole turns.
double unwrappedAngle(const VertexRing& ring, std::size_t start, std::size_t i, double reference) {
  const std::size_t n = ring.vertices.size();
  const double angle = ring.angles[(start + i) % n] + kTurn * static_cast<double>((start + i) / n);
  // Bring the starting vertex to within half a turn of the reference angle.
  const double first = ring.angles[start];
  const double shift = std::round((reference - first) / kTurn) * kTurn;
  return angle + shift;
}

// The ring vertex closest in angle to `angle`: the strip starts there so its first edge is short.
std::size_t closestInAngle(const VertexRing& ring, double angle) {
  std::size_t best = 0;
  double bestGap = kTurn;
  for (std::size_t i = 0; i < ring.angles.size(); ++i) {
    double gap = std::fmod(std::abs(ring.angles[i] - angle), kTurn);
    gap = std::min(gap, kTurn - gap);
    if (gap < bestGap - 1e-12) best = i, bestGap = gap;
  }
  return best;
}

void emit(std::uint32_t a, std::uint32_t b, std::uint32_t c, bool flip, std::vector<glm::uvec3>& triangles) {
  if (flip)
    triangles.push_back({a, c, b});
  else
    triangles.push_back({a, b, c});
}

}  // namespace

VertexRing evenRing(std::uint32_t firstVertex, int count, double phase) {
  VertexRing ring;
  for (int j = 0; j < count; ++j) {
    ring.vertices.push_back(firstVertex + static_cast<std::uint32_t>(j));
    ring.angles.push_back(phase + kTurn * j / count);
  }
  return ring;
}

void stitchRings(const VertexRing& from, const VertexRing& to, bool flip,
                 std::vector<glm::uvec3>& triangles) {
  const std::size_t na = from.vertices.size(), nb = to.vertices.size();
  auto a = [&](std::size_t i) { return from.vertices[i % na]; };
  if (nb == 1) {  // a fan around a pole
    for (std::size_t i = 0; i < na; ++i) emit(a(i), a(i + 1), to.vertices[0], flip, triangles);
    return;
  }
  if (na == 1) {
    for (std::size_t j = 0; j < nb; ++j)
      emit(from.vertices[0], to.vertices[(j + 1) % nb], to.vertices[j % nb], flip, triangles);
    return;
  }
  const std::size_t startB = closestInAngle(to, from.angles[0]);
  auto b = [&](std::size_t j) { return to.vertices[(startB + j) % nb]; };
  auto angleA = [&](std::size_t i) { return unwrappedAngle(from, 0, i, from.angles[0]); };
  auto angleB = [&](std::size_t j) { return unwrappedAngle(to, startB, j, from.angles[0]); };
  std::size_t i = 0, j = 0;
  while (i < na || j < nb) {
    const bool advanceA = j == nb || (i < na && angleA(i + 1) <= angleB(j + 1));
    if (advanceA) {
      emit(a(i), a(i + 1), b(j), flip, triangles);
      ++i;
    } else {
      emit(a(i), b(j + 1), b(j), flip, triangles);
      ++j;
    }
  }
}

}  // namespace sdm
