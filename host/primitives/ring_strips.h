#pragma once
// Triangle strips between two rings of vertices around a common axis: the shared building block of
// cylinder sides and caps and capsule hemispheres. Rings may have different vertex counts; the
// strip advances on whichever ring's next vertex comes first in angle, so triangles stay close
// to the local spacing instead of fanning out.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace sdm {

/// Vertices around the axis, in increasing angle. A ring of one vertex is a pole or cap centre.
struct VertexRing {
  std::vector<std::uint32_t> vertices;
  std::vector<double> angles;  // radians, increasing, spanning less than one turn
};

/// A ring of `count` vertices at angles phase + 2*pi*j/count, numbered from `firstVertex`.
VertexRing evenRing(std::uint32_t firstVertex, int count, double phase);

/// Appends the triangles between rings `from` and `to`. Faces are counter-clockwise seen from the
/// side where (angle direction) x (from -> to) points; pass flip to wind them the other way.
void stitchRings(const VertexRing& from, const VertexRing& to, bool flip, std::vector<glm::uvec3>& triangles);

}  // namespace sdm
