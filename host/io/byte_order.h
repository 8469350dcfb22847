#pragma once
// Fixed-width values in little- or big-endian files, whatever the machine's own order.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

namespace sdm {

/// Reads a T stored at `bytes` in the given byte order (no alignment needed).
template <typename T>
T loadValue(const char* bytes, bool bigEndian) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, bytes, sizeof(T));
  if (bigEndian != (std::endian::native == std::endian::big))
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

/// Appends `value` to `out` in the given byte order.
template <typename T>
void storeValue(std::string& out, T value, bool bigEndian) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (bigEndian != (std::endian::native == std::endian::big))
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

}  // namespace sdm
