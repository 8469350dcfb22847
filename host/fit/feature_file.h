#pragma once
// Feature constraints from JSON (paper section 3.4, eq. 20): pairs of a template vertex and a
// target point, given as a target vertex index or as a position.
//
//   {"features": [{"vertex": 12, "target_vertex": 345},
//                 {"vertex": 99, "point": [0.1, 0.2, 0.3]}]}
//
// A bare array of such objects is accepted too. Indices are the files' vertex indices.
#include <filesystem>
#include <vector>

#include "fit/fit_options.h"

namespace sdm {

/// Throws InputError naming the file and the entry for a file that is not a regular file,
/// malformed JSON (numbers out of a double's range included), a missing field, an index that is
/// negative or past 2^32 - 1, or a coordinate that is not a finite float. Range checks against
/// the meshes happen when they are known (resolveFeatures).
std::vector<FeaturePair> readFeatureFile(const std::filesystem::path& path);

}  // namespace sdm
