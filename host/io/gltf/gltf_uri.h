#pragma once
// Where a glTF's external files may be: only inside the asset's own folder. A buffer's or an
// image's uri names a file there by a relative path; an absolute path, a '..' that leaves the
// folder (also percent-encoded), a URI scheme (file:, http:, ...) or a symbolic link that leads
// out is refused, and the refusal says nothing about the file it would have named (whether it
// exists, its size). Data URIs are not files and are decoded elsewhere.
#include <filesystem>
#include <string>
#include <string_view>

namespace sdm::gltf {

/// A URI with %XX escapes decoded ('+' is a space), the way tinygltf decodes the URIs it opens.
std::string decodeUri(std::string_view uri);

/// The file `uri` names inside `folder` (the asset's folder, absolute). Throws InputError
/// "label: WHAT's uri 'uri' is refused: ..." when it would lead anywhere else.
std::filesystem::path resolveAssetUri(const std::filesystem::path& folder, const std::string& uri,
                                      const std::string& what, const std::string& label);

/// Whether `path`, as tinygltf asks for it (the folder joined with a decoded uri), is a file
/// inside `folder` by the same rules. `canonicalFolder` is weakly_canonical(folder).
bool isInsideAssetFolder(const std::string& folder, const std::filesystem::path& canonicalFolder,
                         const std::string& path);

}  // namespace sdm::gltf
