#pragma once
// Helpers shared by the format tests: files written from strings, expected errors, mesh equality.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/errors.h"
#include "mesh/mesh.h"
#include "support/test_support.h"

namespace sdm::test {

/// Writes `bytes` as `folder/name` under the scratch area (the folder is created once per call
/// with a new folder name, so give each TEST_CASE its own).
inline std::filesystem::path writeScratchFile(const std::filesystem::path& folder, const std::string& name,
                                              const std::string& bytes) {
  const auto path = folder / name;
  writeFile(path, bytes);
  return path;
}

/// The message of the InputError that `read` throws, checked to be one line; fails the test when
/// it throws nothing.
template <typename Read>
std::string inputErrorOf(Read&& read) {
  try {
    read();
  } catch (const InputError& error) {
    const std::string message = error.what();
    CHECK(message.find('\n') == std::string::npos);
    return message;
  }
  FAIL("expected an InputError, but nothing was thrown");
  return {};
}

/// Bit-exact equality of float vectors (NaN-safe, distinguishes -0 from +0).
template <typename Vec>
bool sameBits(const std::vector<Vec>& a, const std::vector<Vec>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec)) == 0);
}

/// A copy without its source document, so writers take their generic path.
inline Mesh withoutSource(Mesh mesh) {
  mesh.source.reset();
  return mesh;
}

}  // namespace sdm::test
