#pragma once
// Whole-file reads: every reader parses from one buffer in memory, which is both the fastest way
// and the only way to compare a header's declared counts with the bytes actually present.
#include <filesystem>
#include <string>

namespace sdm {

/// The file's bytes. Throws InputError("path: cannot read (reason)").
std::string readFileBytes(const std::filesystem::path& path);

/// How many of `declared` items can be reserved when each takes at least `minBytesPerItem` of
/// `bytesLeft`: a header may lie, the bytes cannot.
std::size_t plausibleCount(std::uint64_t declared, std::size_t bytesLeft, std::size_t minBytesPerItem);

}  // namespace sdm
