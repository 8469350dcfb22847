#pragma once
// What every fuzz target shares: the readers take a path, so each input is written to one file
// of this process in a RAM-backed folder, under the name (and extension) the reader expects.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace sdm::fuzz {

/// Writes the input as <folder>/input<extension> and returns that path. The folder is made once
/// per process (/dev/shm when there is one, so that a run does not wear a disk).
inline std::filesystem::path inputFile(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  static const std::filesystem::path folder = [] {
    const std::filesystem::path base =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    const auto dir = base / ("sdm-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
  }();
  const auto path = folder / ("input" + extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                               static_cast<std::streamsize>(size));
  return path;
}

}  // namespace sdm::fuzz
