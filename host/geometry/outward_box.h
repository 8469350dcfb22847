#pragma once
// An axis-aligned box in float, rounded outward from the double positions it is made of: two such
// boxes apart mean the double geometry inside them is apart too, so a float box test can pass
// over a pair before anything exact is computed.
#include <glm/vec3.hpp>

#include <cmath>
#include <limits>

namespace sdm {

struct OutwardBox {
  glm::vec3 low{std::numeric_limits<float>::infinity()}, high{-std::numeric_limits<float>::infinity()};

  static float roundedDown(double x) {
    const float f = float(x);
    return double(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
  }
  static float roundedUp(double x) {
    const float f = float(x);
    return double(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
  }
  /// The box [low, high] rounded outward.
  static OutwardBox around(const glm::dvec3& low, const glm::dvec3& high) {
    return {{roundedDown(low.x), roundedDown(low.y), roundedDown(low.z)}, {roundedUp(high.x), roundedUp(high.y), roundedUp(high.z)}};
  }
  /// Grows the box to hold p.
  void add(const glm::dvec3& p) {
    for (int k = 0; k < 3; ++k) {
      low[k] = std::fmin(low[k], roundedDown(p[k]));
      high[k] = std::fmax(high[k], roundedUp(p[k]));
    }
  }
  /// Grows the box to hold another.
  void add(const OutwardBox& other) {
    for (int k = 0; k < 3; ++k) low[k] = std::fmin(low[k], other.low[k]), high[k] = std::fmax(high[k], other.high[k]);
  }
  bool meets(const OutwardBox& other) const {
    return !(high.x < other.low.x || high.y < other.low.y || high.z < other.low.z || other.high.x < low.x ||
             other.high.y < low.y || other.high.z < low.z);
  }
  bool holds(const glm::vec3& p) const {
    return low.x <= p.x && low.y <= p.y && low.z <= p.z && p.x <= high.x && p.y <= high.y && p.z <= high.z;
  }
};

}  // namespace sdm
