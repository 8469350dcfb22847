#include "io/gltf/gltf_message.h"

namespace sdm::gltf {

std::string printable(std::string_view text, std::size_t limit) {
  std::string out;
  for (const char c : text.substr(0, limit)) out += c >= 0x20 && c < 0x7F ? c : '?';
  if (text.size() > limit) out += "...";
  return out;
}

}  // namespace sdm::gltf
