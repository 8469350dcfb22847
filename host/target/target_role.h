#pragma once
// What `sdm info` says of a file in its two roles. A template's connectivity is the output, so it
// must be a closed genus-0 manifold (mesh_report.h). A target needs only geometry: anything with
// enough finite points that do not all lie on one line can be fitted, and this says what the
// preparation (target_preparation.h) will have to do with it, without doing it.
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_report.h"

namespace sdm {

struct TargetRole {
  bool usable = false;
  std::string problem;             // why not, when not usable ("has all its points on one line")
  std::vector<std::string> work;   // what preparation does, e.g. "1 hole to close"; empty: ready as it is
  std::size_t holes = 0;           // boundary cycles
  bool pointCloud = false;

  /// "yes (ready)", "yes (1 hole to close, 4 degenerate faces to drop)" or "no (...)".
  std::string summary() const;
};

/// `report` is inspectMesh(mesh).
TargetRole assessTarget(const Mesh& mesh, const MeshReport& report);

}  // namespace sdm
