#pragma once
// Whole-file reads: every reader parses from one buffer in memory, which is both the fastest way
// and the only way to compare a header's declared counts with the bytes actually present.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace sdm {

/// The bytes of a regular file (a symbolic link is followed). A folder, device, FIFO or socket is
/// refused before anything is read, and opening one never waits. Throws
/// InputError("path: cannot open (reason)"), ("path: is not a regular file ..."), ...
std::string readFileBytes(const std::filesystem::path& path);

/// The text without the UTF-8 byte-order mark (EF BB BF) that some editors put at the start of a
/// text file: it is not part of the first line's first token.
std::string_view withoutUtf8Bom(std::string_view text);

/// How many of `declared` items can be reserved when each takes at least `minBytesPerItem` of
/// `bytesLeft`: a header may lie, the bytes cannot.
std::size_t plausibleCount(std::uint64_t declared, std::size_t bytesLeft, std::size_t minBytesPerItem);

}  // namespace sdm
