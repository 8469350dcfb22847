#pragma once
// From what the user typed to a fit ready to run, and from the fit back to a mesh file:
// reading or generating the template and target, validating both, placing them, resolving
// feature constraints, and writing the template's own file content with the new positions.
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>

#include "fit/fit_options.h"
#include "fit/fitter.h"
#include "fit/placement.h"
#include "mesh/mesh.h"
#include "mesh/weld.h"
#include "primitives/primitives.h"
#include "surface/data_support.h"
#include "surface/target_surface.h"
#include "target/target_preparation.h"

namespace sdm {

enum class PlacementMode { Auto, None };

struct FitRequest {
  std::string templateInput;  // a mesh file or a primitive spec ("sphere:L5")
  std::string targetInput;    // a mesh file, a point cloud with normals (.ply), or a primitive spec
  /// The target already read or made in memory (a point cloud has no triangles); when set,
  /// targetInput only names it in messages and the report.
  std::optional<Mesh> targetMesh;
  FitOptions options;
  PlacementMode placement = PlacementMode::Auto;
  float primitiveFraction = tuning::kPrimitiveScale;  // size of a primitive target relative to a mesh template
  std::string featuresFile;        // optional JSON (feature_file.h)
};

/// A target file, prepared (target_preparation.h): the proxy the fit runs on, and the data, when it
/// is not the proxy itself. `sdm fit` and `sdm eval` read targets through this.
struct LoadedTarget {
  Mesh file;                               // as read
  PreparedTarget preparation;
  std::unique_ptr<TargetSurface> proxy;
  std::unique_ptr<TargetSurface> data;     // null when the target is its own proxy

  std::optional<DataReference> dataReference() const;
};

/// Reads and prepares a target file. `controlPoints` and `seed` resample the proxy (0: its
/// vertices). Throws InputError when the file has nothing to fit.
LoadedTarget loadTarget(const std::string& path, std::size_t controlPoints = 0, std::uint64_t seed = 1);
/// Prepares a target already read (`label` names it in messages).
LoadedTarget loadTarget(Mesh file, const std::string& label, std::size_t controlPoints, std::uint64_t seed);

/// Coordinates whose extent or offset lies outside [kMinWorkingExtent, kMaxWorkingExtent] are
/// taken into a working frame (centred, diagonal 1) for the fit and back for the output: float
/// arithmetic on squared lengths overflows near 1e19 and loses all precision near 1e-19. Returns
/// the similarity into that frame, or nothing when the points need none.
inline constexpr float kMinWorkingExtent = 1e-4f;
inline constexpr float kMaxWorkingExtent = 1e4f;
std::optional<Similarity> workingFrame(std::span<const glm::vec3> points);

struct PreparedFit {
  Mesh templateMesh;  // as read or generated: the content the output keeps
  WeldedMesh welded;  // its welded form, which the fit works on
  std::unique_ptr<TargetSurface> target;  // the surface the fit runs on: the target, or a prepared target's proxy
  std::unique_ptr<TargetSurface> data;    // a prepared target's data, when it is not `target`; else null
  float snapReach = 0.0f;  // > 0: the fit is moved onto the data within this reach (the proxy does not hold it)
  std::vector<std::uint8_t> proxyOnData;  // PreparedTarget::proxyOnData
  float supportReach = 0.0f;              // PreparedTarget::supportReach
  Mesh targetMesh;    // the target as placed, or a prepared target's proxy (in the file's units)
  /// The working frame the fit ran in (workingFrame), when the inputs' scale needed one; the
  /// output is taken back to the files' units.
  std::optional<Similarity> frame;
  FitProblem problem;
  bool templateIsPrimitive = false, targetIsPrimitive = false;
  nlohmann::json inputs;  // what was read and where it was placed, for the report

  /// What the fit is measured against where there is data; empty when the target is its own data.
  std::optional<DataReference> dataReference() const;
};

/// What a fit needs of the template alone: read or generated, validated and welded. A batch of
/// fits of one template prepares it once.
struct PreparedTemplate {
  std::string input;  // the file or primitive spec it came from
  Mesh mesh;          // as read or generated
  WeldedMesh welded;
  bool isPrimitive = false;
  PrimitiveSpec spec;        // when isPrimitive
  nlohmann::json inputs;     // the report's "template" entry, before placement
  /// Its sphere map for the finish's area weight (shareTemplateSphereMap), or null.
  std::shared_ptr<const TemplateSphereMap> sphereMap;
};

/// Reads (or generates) and validates a template. Throws InputError when it cannot be fitted.
PreparedTemplate prepareTemplate(const std::string& input);
/// The same for a template already in memory (`label` names it in messages and the report).
PreparedTemplate prepareTemplate(Mesh mesh, const std::string& label);

/// Computes the template's sphere map once, for every fit of it with this finish area weight
/// (a fit whose inputs need a working frame computes its own: its rest shape is rescaled).
void shareTemplateSphereMap(PreparedTemplate& prepared, double lambda);

/// Reads, validates and places everything. Throws InputError (exit 2) before any work is done.
PreparedFit prepareFit(const FitRequest& request);
/// The same with the template prepared already (request.templateInput is not read).
PreparedFit prepareFit(const PreparedTemplate& prepared, const FitRequest& request);

/// For a prepared target whose proxy does not hold the data: moves the fit onto the data
/// (data_snap.h). Returns what it did, for the report, or null when there is nothing to do.
nlohmann::json moveOntoData(const PreparedFit& prepared, std::vector<glm::vec3>& positions);

/// The template's content with the fitted positions, recomputed normals and an "_ERROR" scalar
/// (each vertex's distance to the surface fitted: the target, or a prepared target's proxy); for a
/// prepared target also "_SUPPORT", each vertex's distance to the nearest real data.
Mesh fittedMesh(const PreparedFit& prepared, std::span<const glm::vec3> weldedPositions);

/// Area-weighted vertex normals of the welded mesh, per file vertex.
std::vector<glm::vec3> recomputeNormals(const Welding& welding, std::span<const glm::vec3> welded,
                                        std::span<const glm::uvec3> weldedTriangles);

}  // namespace sdm
