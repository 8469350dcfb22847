#pragma once
// The checks every command makes on its output files before it does any work, so that nothing
// is lost at the end of a long fit: each output can be written (a regular file or a new one, in
// a folder that exists and is writable), no two outputs name the same file (the later write
// would replace the earlier), and no output names an input.
#include <string>
#include <vector>

namespace sdm::cli {

/// A file a command reads or writes, with the option or argument that named it ("-o",
/// "--report", "TARGET"). An empty path is an option not given.
struct NamedFile {
  std::string name;
  std::string path;
};

/// Throws InputError unless `path`'s extension names a mesh format sdm writes (STL is read only).
void requireWritableMeshFormat(const std::string& path);

/// Throws InputError naming the file and the options involved. Inputs that do not exist as
/// files (primitive specs such as sphere:L5) cannot be overwritten and are not compared.
void checkOutputs(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs);

}  // namespace sdm::cli
