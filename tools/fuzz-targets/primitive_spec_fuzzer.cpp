// libFuzzer target for primitive specs ("sphere:L=3,r=2"): parsePrimitiveSpec must give a spec
// or refuse the text with an InputError. The shapes are not built: a valid spec may ask for a
// large mesh on purpose.
#include <string>

#include "core/errors.h"
#include "primitives/primitives.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)sdm::looksLikePrimitiveSpec(text);
    (void)sdm::parsePrimitiveSpec(text);
  } catch (const sdm::InputError&) {
  }
  return 0;
}
