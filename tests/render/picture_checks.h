#pragma once
// Reading pictures back and asking simple questions of them: which pixels are drawn, which red.
#include <algorithm>
#include <filesystem>
#include <string>

#include "render/image.h"

namespace sdm::test {

/// Decodes a PNG (stb_image) into an RGB image; fails the test if it cannot.
Image readPng(const std::filesystem::path& path);

struct PngHeader {
  bool signature = false;  // the 8-byte PNG signature, then an IHDR chunk
  int width = 0, height = 0;
};
/// Checks the signature and reads IHDR's width and height straight from the bytes.
PngHeader pngHeader(const std::string& bytes);

bool isBackground(glm::vec3 c);
/// The red of back-facing and flipped faces, whatever the shading did to it.
bool isRed(glm::vec3 c);

struct PixelBox {
  int count = 0;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // inclusive bounds of the pixels counted
};
/// Pixels of `image` for which `select(colour)` holds, and their bounding box.
template <typename Select>
PixelBox pixelsWhere(const Image& image, Select select) {
  PixelBox box;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (select(image.get(x, y))) {
        ++box.count;
        box.x0 = std::min(box.x0, x), box.y0 = std::min(box.y0, y);
        box.x1 = std::max(box.x1, x), box.y1 = std::max(box.y1, y);
      }
  return box;
}

}  // namespace sdm::test
