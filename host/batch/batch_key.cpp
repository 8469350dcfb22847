#include "batch/batch_key.h"

#include <xxhash.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "batch/batch_items.h"
#include "core/errors.h"
#include "core/version.h"

namespace sdm {
namespace {

class Hasher {
 public:
  Hasher() : state_(XXH3_createState(), XXH3_freeState) { XXH3_64bits_reset(state_.get()); }
  // Each piece is preceded by its length, so that ("ab", "c") and ("a", "bc") differ.
  void add(const std::string& bytes) {
    const std::uint64_t length = bytes.size();
    XXH3_64bits_update(state_.get(), &length, sizeof length);
    XXH3_64bits_update(state_.get(), bytes.data(), bytes.size());
  }
  // A file's bytes, or the text itself when it names no file (a primitive spec).
  void addFileOrText(const std::string& input, const std::string& role) {
    if (input.empty() || !std::filesystem::is_regular_file(input)) {
      add(role + ":" + input);
      return;
    }
    std::ifstream in(input, std::ios::binary);
    if (!in) throw InputError(input + ": cannot read the " + role);
    add(role + ":file");
    std::string chunk(1 << 16, '\0');
    while (in) {
      in.read(chunk.data(), std::streamsize(chunk.size()));
      XXH3_64bits_update(state_.get(), chunk.data(), std::size_t(in.gcount()));
    }
  }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(XXH3_64bits_digest(state_.get())));
    return text;
  }

 private:
  std::unique_ptr<XXH3_state_t, XXH_errorcode (*)(XXH3_state_t*)> state_;
};

}  // namespace

std::string batchItemKey(const std::string& templateInput, const BatchItem& item, std::uint64_t seed,
                         const nlohmann::json& fitSettings) {
  Hasher hash;
  hash.add(std::string("sdm ") + kSdmVersion);
  hash.addFileOrText(templateInput, "template");
  hash.addFileOrText(item.target, "target");
  hash.addFileOrText(item.features, "features");
  hash.add("seed:" + std::to_string(seed));
  hash.add(fitSettings.dump());
  return hash.hex();
}

}  // namespace sdm
