#include "render/image.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include "core/errors.h"
#include "io/input/read_error.h"
#include "io/atomic_file.h"

namespace sdm {
namespace {

std::uint8_t toByte(float value) { return std::uint8_t(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f)); }

void appendToStream(void* context, void* data, int size) {
  static_cast<std::ofstream*>(context)->write(static_cast<const char*>(data), size);
}

}  // namespace

Image::Image(int w, int h, glm::vec3 background) : width(w), height(h), rgb(std::size_t(w) * h * 3) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) set(x, y, background);
}

void Image::set(int x, int y, glm::vec3 colour) {
  const std::size_t i = (std::size_t(y) * width + x) * 3;
  rgb[i] = toByte(colour.x), rgb[i + 1] = toByte(colour.y), rgb[i + 2] = toByte(colour.z);
}

glm::vec3 Image::get(int x, int y) const {
  const std::size_t i = (std::size_t(y) * width + x) * 3;
  return glm::vec3(rgb[i], rgb[i + 1], rgb[i + 2]) / 255.0f;
}

void Image::paste(const Image& other, int x0, int y0) {
  for (int y = 0; y < other.height; ++y)
    for (int x = 0; x < other.width; ++x)
      if (contains(x0 + x, y0 + y)) set(x0 + x, y0 + y, other.get(x, y));
}

void Image::fill(int x0, int y0, int w, int h, glm::vec3 colour) {
  for (int y = std::max(y0, 0); y < std::min(y0 + h, height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x0 + w, width); ++x) set(x, y, colour);
}

void requirePngPath(const std::filesystem::path& path, const std::string& option) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".png") throw InputError(option + " " + displayPath(path) + ": pictures are written as PNG; name the file .png");
}

void writePng(const Image& image, const std::filesystem::path& path) {
  AtomicOutputFile file(path);
  const int ok = stbi_write_png_to_func(appendToStream, &file.stream(), image.width, image.height, 3, image.rgb.data(),
                                        image.width * 3);
  if (!ok) throw InputError(displayPath(path) + ": PNG encoding failed");
  file.commit();
}

}  // namespace sdm
