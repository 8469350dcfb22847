#include "output_checks.h"

#include <filesystem>

#include "core/errors.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"

namespace sdm::cli {

void requireWritableMeshFormat(const std::string& path) {
  // writeMesh refuses a read-only format before it opens anything, with mesh_io's own message.
  if (!canWrite(formatFromPath(path))) writeMesh(Mesh{}, path);
}

void checkOutputs(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedFile& out = outputs[i];
    if (out.path.empty()) continue;
    for (const NamedFile& in : inputs) {
      std::error_code error;
      if (!in.path.empty() && std::filesystem::exists(in.path, error) && sameFile(out.path, in.path))
        throw InputError(out.path + ": " + out.name + " would overwrite the input " + in.name + "; choose another file");
    }
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && sameFile(out.path, outputs[j].path))
        throw InputError(out.path + ": " + outputs[j].name + " and " + out.name +
                         " name the same file; give each output its own");
    checkOutputDestination(out.path, out.name);
  }
}

}  // namespace sdm::cli
