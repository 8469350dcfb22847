#pragma once
// The one way readers report bad input: InputError("file: what is wrong (where)"), on one line.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace sdm {

/// A file name as it may appear in a one-line message: control characters (a newline, a tab,
/// an escape) are written as \n, \t or \xNN; every other byte, UTF-8 included, is kept.
std::string displayPath(const std::filesystem::path& file);

/// Throws InputError("file: what (where)"), or "file: what" when `where` is empty; the file name
/// as displayPath shows it.
[[noreturn]] void throwReadError(const std::filesystem::path& file, std::string_view what,
                                 std::string_view where = {});

/// "line 7": the usual `where` of the text formats.
std::string lineRef(std::size_t line);

/// A token as it may appear in a one-line message: quoted, shortened to 32 characters, with
/// control and non-ASCII bytes shown as '?', so that binary garbage cannot break the line.
std::string quoted(std::string_view token);

}  // namespace sdm
