#pragma once
// An RGB image in memory and its PNG encoding (stb_image_write).
#include <cstdint>
#include <filesystem>
#include <string>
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
  /// Copies `other` into this image with its top-left corner at (x, y); what falls outside is cut.
  void paste(const Image& other, int x, int y);
  /// Fills the rectangle [x, x + w) x [y, y + h), cut to the image.
  void fill(int x, int y, int w, int h, glm::vec3 colour);
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

/// Throws InputError unless `path` ends in .png (any case): a picture never lands on a mesh's name.
void requirePngPath(const std::filesystem::path& path, const std::string& option);

/// Writes a PNG atomically (temporary file, then rename). Throws InputError on failure.
void writePng(const Image& image, const std::filesystem::path& path);

}  // namespace sdm
