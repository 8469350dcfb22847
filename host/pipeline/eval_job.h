#pragma once
// What `sdm eval` measures, from what the user gave: the mesh (any readable mesh with faces), the
// target prepared as `sdm fit` prepares it, and the same mesh before the fit for the distortion
// figures. The CLI and the Python module read their inputs through these.
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "eval/quality.h"
#include "mesh/mesh.h"
#include "mesh/weld.h"
#include "pipeline/fit_job.h"
#include "surface/target_surface.h"

namespace sdm {

struct MeasuredTarget {
  std::unique_ptr<TargetSurface> surface;  // the target (a primitive)
  std::optional<LoadedTarget> file;        // or a file, prepared
  std::string description;  // for the text table
  const TargetSurface& measured() const { return file ? *file->proxy : *surface; }
  std::optional<DataReference> dataReference() const { return file ? file->dataReference() : std::nullopt; }
};

/// The mesh being measured, welded. Its topology is reported, not required (an open or
/// self-intersecting result is what eval is there to show); it needs faces and finite coordinates.
/// Throws InputError naming `label`.
WeldedMesh measuredMesh(const Mesh& mesh, const std::string& label);

/// A primitive spec (unless a file of that name exists), or a file of any kind, prepared as
/// `sdm fit` prepares it (target_preparation.h).
MeasuredTarget measuredTarget(const std::string& input);
/// A target already in memory (a point cloud has no triangles), prepared the same way.
MeasuredTarget measuredTarget(Mesh mesh, const std::string& label);

/// The positions of `source`, which must be the same mesh as `measured` in another pose: same
/// welded vertices, same faces. Throws InputError naming both.
std::vector<glm::vec3> sourcePositions(const Mesh& source, const std::string& label, const WeldedMesh& measured,
                                       const std::string& measuredLabel);

/// The report `sdm eval --json` prints; `listDefects` adds the flipped faces and crossing pairs.
nlohmann::json evalJson(const QualityReport& report, bool listDefects);

}  // namespace sdm
