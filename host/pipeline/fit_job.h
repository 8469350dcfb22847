#pragma once
// From what the user typed to a fit ready to run, and from the fit back to a mesh file:
// reading or generating the template and target, validating both, placing them, resolving
// feature constraints, and writing the template's own file content with the new positions.
#include <nlohmann/json.hpp>

#include <memory>
#include <string>

#include "fit/fit_options.h"
#include "fit/fitter.h"
#include "fit/placement.h"
#include "fit/target_surface.h"
#include "mesh/mesh.h"
#include "mesh/weld.h"

namespace sdm {

enum class PlacementMode { Auto, None };

struct FitRequest {
  std::string templateInput;  // a mesh file or a primitive spec ("sphere:L5")
  std::string targetInput;    // a mesh file, a point cloud with normals (.ply), or a primitive spec
  FitOptions options;
  PlacementMode placement = PlacementMode::Auto;
  float primitiveFraction = 0.6f;  // size of a primitive target relative to a mesh template
  std::string featuresFile;        // optional JSON (feature_file.h)
};

struct PreparedFit {
  Mesh templateMesh;  // as read or generated: the content the output keeps
  WeldedMesh welded;  // its welded form, which the fit works on
  std::unique_ptr<TargetSurface> target;
  Mesh targetMesh;    // the target as placed (empty triangles for a point cloud)
  FitProblem problem;
  bool templateIsPrimitive = false, targetIsPrimitive = false;
  nlohmann::json inputs;  // what was read and where it was placed, for the report
};

/// Reads, validates and places everything. Throws InputError (exit 2) before any work is done.
PreparedFit prepareFit(const FitRequest& request);

/// The template's content with the fitted positions, recomputed normals and an "_ERROR" scalar
/// (each vertex's distance to the target).
Mesh fittedMesh(const PreparedFit& prepared, std::span<const glm::vec3> weldedPositions);

/// Area-weighted vertex normals of the welded mesh, per file vertex.
std::vector<glm::vec3> recomputeNormals(const Welding& welding, std::span<const glm::vec3> welded,
                                        std::span<const glm::uvec3> weldedTriangles);

}  // namespace sdm
