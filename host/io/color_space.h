#pragma once
// Mesh colours are linear RGBA (as glTF's COLOR_n); the colours in OFF, PLY and OBJ files are
// display (sRGB-encoded) values. Readers decode, generic writers encode; alpha is always linear.
// Write-back from a source document keeps the file's own colour text, so it loses nothing.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sdm {

// In double, so that 0 and 1 map exactly onto 0 and 1 and 8-bit values survive a round trip.
inline float srgbToLinear(float encoded) {
  const double e = encoded;
  return static_cast<float>(e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4));
}

inline float linearToSrgb(float linear) {
  const double l = linear;
  return static_cast<float>(l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055);
}

/// 0..1 -> 0..255 for 8-bit channels (clamped, rounded to the nearest step).
inline std::uint8_t unitToByte(float unit) {
  if (!(unit > 0.0f)) return 0;  // also NaN
  return static_cast<std::uint8_t>(std::lround(std::min(unit, 1.0f) * 255.0f));
}

}  // namespace sdm
