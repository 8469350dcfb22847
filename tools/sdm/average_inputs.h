#pragma once
// The inputs of `sdm average`: the fit files (named, or listed by a batch summary), read and
// checked to be fits of one template (same vertex count, the identical face list, finite).
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace sdm::cli {

/// The files a batch summary lists with status "ok" (paths relative to the summary's folder),
/// and how many items it lists with another status.
struct ManifestFits {
  std::vector<std::string> files;
  std::size_t leftOut = 0;
};

/// Throws InputError "SUMMARY.json: what is wrong" for an unreadable or malformed summary, or
/// one without a usable item.
ManifestFits readManifest(const std::string& path);

struct AverageInputs {
  Mesh first;                                     // the first fit, whole: the template's attributes
  std::vector<std::vector<glm::vec3>> positions;  // every fit's positions, the first's included
};

/// A fit as a file to read, or a mesh in memory (sdm.average's) named `label` in messages.
struct FitInput {
  std::string label;
  std::optional<Mesh> mesh;
};

/// Reads every fit; throws InputError "FILE: what is wrong" for an unreadable, empty or
/// non-finite one, or one that is not a fit of the first's template.
AverageInputs readFits(std::vector<FitInput> fits);
AverageInputs readFits(const std::vector<std::string>& files);

}  // namespace sdm::cli
