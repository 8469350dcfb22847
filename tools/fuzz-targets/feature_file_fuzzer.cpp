// libFuzzer target for feature files (JSON): readFeatureFile must read the input or refuse it
// with an InputError.
#include "core/errors.h"
#include "fit/feature_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = sdm::fuzz::inputFile(data, size, ".json");
  try {
    (void)sdm::readFeatureFile(path);
  } catch (const sdm::InputError&) {
  }
  return 0;
}
