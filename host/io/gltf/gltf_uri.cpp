#include "io/gltf/gltf_uri.h"

#include <system_error>

#include "core/errors.h"
#include "io/gltf/gltf_message.h"

namespace sdm::gltf {
namespace {

bool isAsciiLetter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

/// RFC 3986: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":". A relative reference
/// whose first segment holds a ':' must be written "./a:b", so "a:b" counts as a scheme too
/// (and so does a Windows drive, "C:").
bool startsWithScheme(std::string_view uri) {
  if (uri.empty() || !isAsciiLetter(uri[0])) return false;
  for (const char c : uri.substr(1)) {
    if (c == ':') return true;
    if (!(isAsciiLetter(c) || (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.')) return false;
  }
  return false;
}

/// Whether a decoded relative path stays inside its folder by its text alone: not empty, not
/// absolute, no NUL, no scheme, and no '..' that climbs above where it starts.
bool staysInsideLexically(std::string_view decoded) {
  if (decoded.empty() || decoded.front() == '/' || decoded.find('\0') != std::string_view::npos ||
      startsWithScheme(decoded))
    return false;
  long depth = 0;
  std::size_t begin = 0;
  while (begin <= decoded.size()) {
    std::size_t end = decoded.find('/', begin);
    if (end == std::string_view::npos) end = decoded.size();
    const std::string_view segment = decoded.substr(begin, end - begin);
    if (segment == "..") {
      if (--depth < 0) return false;
    } else if (!segment.empty() && segment != ".") {
      ++depth;
    }
    begin = end + 1;
  }
  return true;
}

/// Whether `path` lies under `folder`, both canonical, component by component. Nothing lies under
/// an empty folder (one that could not be resolved).
bool isUnder(const std::filesystem::path& path, const std::filesystem::path& folder) {
  if (folder.empty()) return false;
  auto p = path.begin();
  for (auto f = folder.begin(); f != folder.end(); ++f, ++p) {
    if (f->empty()) continue;  // the empty last component of a folder written with a trailing '/'
    if (p == path.end() || *p != *f) return false;
  }
  return true;
}

/// Whether the file's real location (symbolic links followed, as far as they exist) is inside
/// the folder's.
bool resolvesInside(const std::filesystem::path& file, const std::filesystem::path& canonicalFolder) {
  std::error_code error;
  const std::filesystem::path real = std::filesystem::weakly_canonical(file, error);
  return !error && isUnder(real, canonicalFolder);
}

}  // namespace

std::string decodeUri(std::string_view uri) {
  // Mirrors tinygltf's dlib::urldecode ('+' is a space, %XX a byte) so we look where it will look.
  const auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return 0;
  };
  std::string decoded;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      decoded += ' ';
    } else if (uri[i] == '%' && i + 2 < uri.size()) {
      decoded += static_cast<char>(hex(uri[i + 1]) << 4 | hex(uri[i + 2]));
      i += 2;
    } else {
      decoded += uri[i];
    }
  }
  return decoded;
}

std::filesystem::path resolveAssetUri(const std::filesystem::path& folder, const std::string& uri,
                                      const std::string& what, const std::string& label) {
  const std::string decoded = decodeUri(uri);
  const std::filesystem::path file = folder / decoded;
  std::error_code error;
  if (startsWithScheme(uri) || !staysInsideLexically(decoded) ||
      !resolvesInside(file, std::filesystem::weakly_canonical(folder, error)) || error)
    throw InputError(label + ": " + what + "'s uri '" + printable(uri) +
                     "' is refused: sdm reads only files inside the asset's folder (a relative path, "
                     "no '..' out of it, no absolute path, URI scheme or link that leads out)");
  return file;
}

bool isInsideAssetFolder(const std::string& folder, const std::filesystem::path& canonicalFolder,
                         const std::string& path) {
  // tinygltf joins with a '/' unless the folder already ends with one (the root).
  const std::size_t start = folder.ends_with('/') ? folder.size() : folder.size() + 1;
  if (path.size() <= start || path.compare(0, folder.size(), folder) != 0 || path[start - 1] != '/')
    return false;
  const std::string_view relative = std::string_view(path).substr(start);
  return staysInsideLexically(relative) && resolvesInside(path, canonicalFolder);
}

}  // namespace sdm::gltf
