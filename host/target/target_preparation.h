#pragma once
// Target preparation: any target a user can give (a closed model, an open or holed scan, a dirty
// export with degenerate or repeated faces and non-manifold parts, several pieces, inward or mixed
// orientation, or a point cloud with or without normals) becomes
//  (a) a proxy: one closed, manifold, genus-0, outward surface, which carries what needs a closed
//      surface (the sphere maps, placement, the fold-free finish), and
//  (b) the data: the input's own finite points and triangles, against which distances, coverage
//      and the final positions are measured.
// The stages, in the order they are tried (docs/targets.md says why each is chosen):
//  mesh:  drop non-finite and degenerate parts -> repair and orient the soup -> keep the largest
//         piece and close its holes -> cut handles down to genus 0 -> (else) alpha-wrap everything
//  cloud: normals estimated and oriented where missing -> Poisson surface -> (else) alpha wrap
//  then:  a proxy too large for the fit is made anew from a subsample of its vertices (as a
//         cloud's is); the data is oriented like the proxy.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "target/triangle_soup.h"

namespace sdm {

/// Where the proxy came from.
enum class ProxySource {
  Input,          // the target is already a closed genus-0 manifold: it is its own proxy
  ClosedHoles,    // the data's largest piece with its holes closed
  CutHandles,     // ... and its handles cut open and closed again
  Reconstructed,  // a Poisson surface through a point cloud
  Wrapped,        // an alpha wrap around the data
  HeightField,    // a one-sided cloud's triangulation over its ground plane, closed as a slab
};

const char* proxySourceName(ProxySource source);

/// One thing the preparation did, for the report: its name, what it counted, and its time.
struct PreparationStep {
  std::string name;
  nlohmann::json counts = nlohmann::json::object();
  double seconds = 0.0;
};

struct PreparedTarget {
  TriangleSoup proxy;  // closed, manifold, connected, genus 0, outward
  ProxySource source = ProxySource::Input;
  bool simplified = false;  // the proxy is a coarser copy (of the input or of what was made)
  /// Every data triangle is a triangle of the proxy, so a fit on the proxy lies on the data
  /// wherever there is data (Input, ClosedHoles, CutHandles, unless simplified).
  bool proxyHoldsData = true;
  /// Per proxy triangle, 1 when it is a data triangle and 0 when the preparation made it (a
  /// closed hole's patch): which parts of a fit lie over data. Empty when the proxy was made anew
  /// (a wrap, a reconstruction, a simplified copy) or is the input itself.
  std::vector<std::uint8_t> proxyOnData;
  /// How far a fit on the proxy may lie from the data (an alpha wrap's alpha plus its offset, a
  /// simplified copy's reach); a fit's vertices within it move onto the data. 0: not moved (the
  /// proxy holds the data, or the data is a point cloud, whose proxy is already its surface).
  double snapReach = 0.0;
  double dataSpacing = 0.0;  // a point cloud's average spacing
  /// Where proxyOnData is empty: a point farther than this from the data has no data under it
  /// (a few spacings of a cloud, a wrap's alpha plus offset, a simplified copy's reach).
  double supportReach = 0.0;

  // The data: the input's finite points (outliers of a cloud removed) and its triangles (empty for
  // a point cloud), triangles and normals oriented like the proxy.
  std::vector<glm::vec3> dataPoints;
  std::vector<glm::vec3> dataNormals;  // one per point for a cloud (given or estimated); empty for a mesh
  std::vector<glm::uvec3> dataTriangles;

  std::vector<PreparationStep> steps;
  double seconds = 0.0;

  bool isPointCloud() const { return dataTriangles.empty(); }
  /// The report's inputs.target.preparation: every step with its counts and time, the proxy's
  /// source and size, and the total time.
  nlohmann::json toJson() const;
};

/// Prepares a target read from `label`. Throws InputError (exit 2) only when the target has
/// nothing to fit: no finite point, fewer than tuning::kMinTargetPoints, or all points on one line.
PreparedTarget prepareTarget(const Mesh& target, const std::string& label);

/// Why the points (distinct and finite) cannot be fitted as a target ("has no finite point"), or
/// empty when they can.
std::string targetPointsProblem(std::span<const glm::vec3> finitePoints);

}  // namespace sdm
