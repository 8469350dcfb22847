#include "picture_checks.h"

#include <catch2/catch.hpp>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace sdm::test {

Image readPng(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &w, &h, &channels, 3);
  INFO("decoding " << path);
  REQUIRE(data != nullptr);
  Image image;
  image.width = w, image.height = h;
  image.rgb.assign(data, data + std::size_t(w) * h * 3);
  stbi_image_free(data);
  return image;
}

PngHeader pngHeader(const std::string& bytes) {
  PngHeader header;
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (bytes.size() < 24) return header;
  header.signature = std::equal(kSignature, kSignature + 8, reinterpret_cast<const unsigned char*>(bytes.data())) &&
                     bytes.compare(12, 4, "IHDR") == 0;
  const auto bigEndian = [&](std::size_t at) {
    int value = 0;
    for (std::size_t i = 0; i < 4; ++i) value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
    return value;
  };
  header.width = bigEndian(16), header.height = bigEndian(20);
  return header;
}

bool isBackground(glm::vec3 c) { return c.x > 0.99f && c.y > 0.99f && c.z > 0.99f; }

bool isRed(glm::vec3 c) { return c.x > 0.25f && c.x > 2.5f * c.y && c.x > 2.5f * c.z; }

}  // namespace sdm::test
