#pragma once
// An RGB image in memory and its PNG encoding (stb_image_write).
#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/vec3.hpp>

namespace sdm {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, top row first

  Image() = default;
  Image(int w, int h, glm::vec3 background);
  void set(int x, int y, glm::vec3 colour);
  glm::vec3 get(int x, int y) const;
  /// Copies `other` into this image with its top-left corner at (x, y).
  void paste(const Image& other, int x, int y);
};

/// Writes a PNG atomically (temporary file, then rename). Throws InputError on failure.
void writePng(const Image& image, const std::filesystem::path& path);

}  // namespace sdm
