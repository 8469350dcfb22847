#include "target/target_preparation.h"

#include <Eigen/Eigenvalues>
#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/errors.h"
#include "core/random.h"
#include "core/stopwatch.h"
#include "core/tuning.h"
#include "geometry/triangle_geometry.h"
#include "geometry/triangle_scene.h"
#include "mesh/mesh_report.h"
#include "mesh/weld.h"
#include "target/alpha_wrapping.h"
#include "target/cloud_reconstruction.h"
#include "target/convex_hull.h"
#include "target/handle_cutting.h"
#include "target/height_field.h"
#include "target/piece_bridging.h"
#include "target/soup_repair.h"
#include "target/surface_closing.h"

namespace sdm {
namespace {



bool isFinite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Records one step: its counts are filled in by the caller, its time when it is closed.
class StepTimer {
 public:
  StepTimer(std::vector<PreparationStep>& steps, std::string name) : steps_(steps), started_(Clock::now()) {
    steps_.push_back({std::move(name), nlohmann::json::object(), 0.0});
  }
  nlohmann::json& counts() { return steps_.back().counts; }
  void close() { steps_.back().seconds = secondsSince(started_); }

 private:
  std::vector<PreparationStep>& steps_;
  Clock::time_point started_;
};

// The input's finite part, welded by position: the points, and the triangles with three distinct
// finite corners and an area.
struct FinitePart {
  TriangleSoup soup;
  std::vector<glm::vec3> normals;  // per point, when the input gave a usable one for every point
  std::size_t nonFinitePoints = 0;
  std::size_t nonFiniteTriangles = 0;
  std::size_t degenerateTriangles = 0;
};

FinitePart finitePart(const Mesh& mesh) {
  FinitePart part;
  const Welding welding = weldByPosition(mesh.positions);
  std::vector<std::uint32_t> index(welding.weldedCount(), ~0u);
  for (std::uint32_t w = 0; w < welding.weldedCount(); ++w) {
    const glm::vec3& p = mesh.positions[welding.firstFileVertex[w]];
    if (!isFinite(p)) {
      ++part.nonFinitePoints;
      continue;
    }
    index[w] = std::uint32_t(part.soup.positions.size());
    part.soup.positions.push_back(p);
  }
  bool normalsUsable = mesh.normals.size() == mesh.positions.size();
  if (normalsUsable) {
    part.normals.assign(part.soup.positions.size(), glm::vec3(0.0f));
    for (std::uint32_t w = 0; w < welding.weldedCount() && normalsUsable; ++w) {
      if (index[w] == ~0u) continue;
      const glm::vec3 n = mesh.normals[welding.firstFileVertex[w]];
      const float length = glm::length(n);
      normalsUsable = isFinite(n) && length > 0.0f;
      if (normalsUsable) part.normals[index[w]] = n / length;
    }
    if (!normalsUsable) part.normals.clear();
  }
  for (const glm::uvec3& file : mesh.triangles) {
    const glm::uvec3 t(index[welding.toWelded[file.x]], index[welding.toWelded[file.y]], index[welding.toWelded[file.z]]);
    if (t.x == ~0u || t.y == ~0u || t.z == ~0u) {
      ++part.nonFiniteTriangles;
      continue;
    }
    const auto& p = part.soup.positions;
    if (isDegenerateTriangle(p[t.x], p[t.y], p[t.z])) {
      ++part.degenerateTriangles;
      continue;
    }
    part.soup.triangles.push_back(t);
  }
  return part;
}

// Area-weighted vertex normals of a closed outward surface.
std::vector<glm::vec3> vertexNormals(const TriangleSoup& surface) {
  std::vector<glm::vec3> normals(surface.positions.size(), glm::vec3(0.0f));
  for (const glm::uvec3& t : surface.triangles) {
    const glm::vec3 n = triangleAreaVector(surface.positions[t.x], surface.positions[t.y], surface.positions[t.z]);
    normals[t.x] += n, normals[t.y] += n, normals[t.z] += n;
  }
  for (glm::vec3& n : normals) n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f);
  return normals;
}

Mesh asMesh(const TriangleSoup& soup) {
  Mesh mesh;
  mesh.positions = soup.positions;
  mesh.triangles = soup.triangles;
  return mesh;
}

double diagonalOf(std::span<const glm::vec3> points) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  return points.empty() ? 0.0 : double(glm::length(hi - lo));
}

// A candidate proxy passes when it meets the template's rules: closed, manifold, one piece,
// genus 0, outward, no degenerate face. Records why not in `counts`.
bool acceptable(const TriangleSoup& surface, nlohmann::json& counts) {
  const MeshReport report = inspectMesh(asMesh(surface), MeshIdentity::ByIndex);
  nlohmann::json& result = counts["result"];
  result["vertices"] = report.vertices;
  result["triangles"] = report.faces;
  result["components"] = report.components;
  result["genus"] = report.genus ? nlohmann::json(*report.genus) : nlohmann::json(nullptr);
  if (!report.fittable()) result["refused_because"] = report.problems.front().what;
  return report.fittable();
}

std::optional<long long> genusOfClosedSurface(const TriangleSoup& surface) {
  const MeshReport report = inspectMesh(asMesh(surface), MeshIdentity::ByIndex);
  if (!report.genus || report.components != 1 || report.boundaryEdges || report.nonManifoldEdges ||
      report.nonManifoldVertices)
    return std::nullopt;
  return report.genus;
}

// Cuts the handles of a closed surface of genus > 0, when it is small enough for the search.
std::optional<HandleCuts> withHandlesCut(const TriangleSoup& closed, std::span<const std::uint8_t> onData,
                                         std::vector<PreparationStep>& steps) {
  const std::optional<long long> genus = genusOfClosedSurface(closed);
  if (!genus || *genus == 0 || closed.positions.size() > tuning::kMaxHandleCutVertices) return std::nullopt;
  StepTimer step(steps, "cut_handles");
  HandleCuts cuts = cutHandles(closed, *genus, onData);
  step.counts()["genus_before"] = cuts.genusBefore;
  step.counts()["cuts"] = cuts.cuts;
  step.counts()["longest_cut"] = cuts.longestCut;
  step.counts()["vertices_added"] = cuts.verticesAdded;
  step.counts()["area_added"] = cuts.areaAdded;
  bool accepted = false;
  if (cuts.genusZero) {
    orientOutward(cuts.surface);
    accepted = acceptable(cuts.surface, step.counts());
  }
  step.counts()["accepted"] = accepted;
  step.close();
  if (!accepted) return std::nullopt;
  return cuts;
}

// Share of the points farther than `reach` outside the closed surface: data the surface leaves
// out (a fragment beside it), not data inside it (a scan's inner parts, which no outer surface
// reaches).
double outsideShare(std::span<const glm::vec3> points, const TriangleSoup& surface, float reach) {
  const TriangleScene scene(surface.positions, surface.triangles);
  std::vector<std::uint8_t> outside(points.size(), 0);
  tbb::parallel_for(std::size_t(0), points.size(), [&](std::size_t i) {
    const SurfaceHit hit = scene.closestPoint(points[i]);
    if (!hit.valid || hit.distance <= reach) return;
    const glm::uvec3 t = surface.triangles[hit.face];
    const glm::vec3 n = triangleAreaVector(surface.positions[t.x], surface.positions[t.y], surface.positions[t.z]);
    outside[i] = glm::dot(points[i] - hit.point, n) > 0.0f;
  });
  return points.empty() ? 0.0 : double(std::count(outside.begin(), outside.end(), std::uint8_t(1))) / double(points.size());
}

// Alpha wraps from fine to coarse until one gives a genus-0 piece near all the data: of a wrap in
// several pieces (a scan in fragments) the largest is kept when nearly all data lies near it, and
// the handles of a wrap that has some are cut. The convex hull when no wrap serves.
TriangleSoup wrapped(const TriangleSoup& data, double diagonal, std::vector<PreparationStep>& steps, ProxySource& source,
                     double& reach) {
  source = ProxySource::Wrapped;
  for (const double divisor : tuning::kWrapAlphaDivisors) {
    StepTimer step(steps, "wrap");
    const double alpha = diagonal / divisor, offset = alpha * tuning::kWrapOffsetShare;
    TriangleSoup wrap = alphaWrap(data, alpha, offset);
    step.counts()["alpha"] = alpha;
    step.counts()["offset"] = offset;
    double areaShare = 1.0;
    TriangleSoup piece = largestPiece(wrap, areaShare);
    orientOutward(piece);
    const double uncovered = piece.triangles.empty() ? 1.0 : outsideShare(data.positions, piece, float(alpha));
    step.counts()["largest_piece_area_share"] = areaShare;
    step.counts()["data_outside_it"] = uncovered;
    bool accepted = !piece.triangles.empty() && uncovered <= tuning::kMaxUncoveredShare && acceptable(piece, step.counts());
    step.counts()["accepted"] = accepted;
    step.close();
    reach = alpha + offset;
    if (accepted) return piece;
    if (!piece.triangles.empty() && uncovered <= tuning::kMaxUncoveredShare)
      if (std::optional<HandleCuts> cut = withHandlesCut(piece, {}, steps)) return std::move(cut->surface);
  }
  reach = diagonal;
  StepTimer step(steps, "convex_hull");
  TriangleSoup hull = convexHull(data.positions);
  orientOutward(hull);
  step.counts()["accepted"] = acceptable(hull, step.counts());
  step.close();
  return hull;
}

// A cloud seen from one side (most normals along its thinnest axis) closed as a slab; nothing
// when it is not one or the slab is not a closed genus-0 surface.
std::optional<TriangleSoup> heightFieldProxy(std::span<const glm::vec3> points, std::span<const glm::vec3> normals,
                                             double diagonal, double spacing, PreparedTarget& out) {
  std::vector<PreparationStep>& steps = out.steps;
  StepTimer step(steps, "height_field");
  const HeightField field = heightFieldOf(points, normals);
  step.counts()["along_up_share"] = field.alongUpShare;
  step.counts()["up"] = {field.up.x, field.up.y, field.up.z};
  std::optional<TriangleSoup> result;
  if (field.alongUpShare >= tuning::kMinHeightFieldShare) {
    TriangleSoup slab = heightFieldSlab(points, field, tuning::kSlabDepthShare * diagonal);
    orientOutward(slab);
    if (!slab.triangles.empty() && acceptable(slab, step.counts())) {
      out.proxyOnData = heightFieldDataLabels(slab, field, tuning::kSlabDepthShare * diagonal, tuning::kHeightFieldGapSpacings * spacing);
      const std::size_t onData = std::size_t(std::count(out.proxyOnData.begin(), out.proxyOnData.end(), std::uint8_t(1)));
      step.counts()["triangles_on_data"] = onData;
      step.counts()["longest_data_edge"] = tuning::kHeightFieldGapSpacings * spacing;
      result = std::move(slab);
    }
  }
  step.counts()["accepted"] = result.has_value();
  step.close();
  return result;
}

// The proxy of a mesh target, from its finite part.
TriangleSoup meshProxy(const TriangleSoup& finite, double diagonal, PreparedTarget& out) {
  StepTimer repairStep(out.steps, "repair");
  SoupRepair repair = repairAndOrientSoup(finite);
  repairStep.counts()["points_removed"] = repair.pointsRemoved;
  repairStep.counts()["triangles_removed"] = repair.trianglesRemoved;
  repairStep.counts()["points_split"] = repair.pointsSplit;
  repairStep.counts()["orientable"] = repair.orientable;
  repairStep.close();
  out.dataPoints = repair.soup.positions;
  out.dataTriangles = repair.soup.triangles;

  StepTimer closeStep(out.steps, "close_holes");
  ClosedPieces closed = closePieces(repair.soup, tuning::kMaxDroppedAreaShare);
  const double area = soupArea(repair.soup);
  nlohmann::json& counts = closeStep.counts();
  counts["borders_stitched"] = closed.bordersStitched;
  counts["components"] = closed.components;
  counts["components_dropped"] = closed.componentsDropped;
  counts["area_dropped_share"] = area > 0.0 ? closed.areaDropped / area : 0.0;
  counts["holes"] = closed.holes;
  counts["holes_closed"] = closed.holesClosed;
  counts["vertices_added"] = closed.holeVerticesAdded;
  counts["area_added"] = closed.areaAdded;
  counts["turned_outward"] = closed.turnedOutward;
  // Pieces that lie apart are joined by thin tubes; pieces that touch or nest are wrapped.
  std::optional<TriangleSoup> surface;
  std::vector<std::uint8_t> onData;
  if (closed.closed() && closed.pieces.size() == 1) {
    surface = std::move(closed.pieces.front().surface);
    onData = std::move(closed.pieces.front().onData);
  } else if (closed.closed()) {
    std::optional<BridgedPieces> bridged = bridgePieces(closed.pieces, tuning::kMinBridgeGapShare * diagonal);
    counts["bridges"] = bridged ? bridged->bridges : 0;
    if (bridged) {
      counts["longest_bridge"] = bridged->longestBridge;
      surface = std::move(bridged->surface);
      onData = std::move(bridged->onData);
    }
  }
  const bool accepted = surface && acceptable(*surface, counts);
  counts["accepted"] = accepted;
  closeStep.close();
  out.proxyHoldsData = closed.componentsDropped == 0;
  if (accepted) {
    out.source = ProxySource::ClosedHoles;
    out.proxyOnData = std::move(onData);
    return std::move(*surface);
  }
  if (surface)
    if (std::optional<HandleCuts> cut = withHandlesCut(*surface, onData, out.steps)) {
      out.source = ProxySource::CutHandles;
      out.proxyOnData = std::move(cut->onData);
      return std::move(cut->surface);
    }
  out.proxyHoldsData = false;
  return wrapped(repair.soup, diagonal, out.steps, out.source, out.snapReach);
}

// The proxy of a point cloud; fills the data's normals where the cloud has none.
TriangleSoup cloudProxy(const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& givenNormals, double diagonal,
                        PreparedTarget& out, double& spacing) {
  out.proxyHoldsData = false;
  double wrapReach = 0.0;  // a cloud's wrap is already its surface: the fit is not moved off it
  // A large cloud is reconstructed from a random subsample (deterministic): a file's point order
  // follows its scanner or its mesh, and every k-th point would not be spread evenly.
  std::vector<glm::vec3> sample;
  std::vector<glm::vec3> sampleNormals;
  const bool subsample = points.size() > tuning::kMaxReconstructionPoints;
  const double keep = subsample ? double(tuning::kReconstructionSample) / double(points.size()) : 1.0;
  Random random(tuning::kReconstructionSampleSeed);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (subsample && random.uniform() >= keep) continue;
    sample.push_back(points[i]);
    if (!givenNormals.empty()) sampleNormals.push_back(givenNormals[i]);
  }
  const double stride = 1.0 / keep;

  StepTimer outlierStep(out.steps, "sample_outliers");
  const std::vector<std::uint32_t> inliers = inlierIndices(sample, tuning::kOutlierSpacings);
  outlierStep.counts()["sample"] = sample.size();
  outlierStep.counts()["outliers"] = sample.size() - inliers.size();
  outlierStep.close();
  std::vector<glm::vec3> clean, cleanNormals;
  for (std::uint32_t i : inliers) {
    clean.push_back(sample[i]);
    if (!sampleNormals.empty()) cleanNormals.push_back(sampleNormals[i]);
  }

  spacing = averageSpacing(clean);
  // The subsample's spacing grows with the square root of the stride (points spread over a surface).
  out.dataSpacing = spacing / std::sqrt(stride);
  if (cleanNormals.empty()) {
    StepTimer normalStep(out.steps, "estimate_normals");
    EstimatedNormals estimated = estimateNormals(clean);
    normalStep.counts()["points"] = clean.size();
    normalStep.counts()["pieces"] = estimated.pieces.size();
    normalStep.counts()["unoriented"] = estimated.unoriented;
    normalStep.counts()["outside_largest_piece"] = estimated.outsideLargestPiece();
    normalStep.close();
    if (double(estimated.outsideLargestPiece()) > tuning::kMaxUnorientedShare * double(clean.size())) {
      if (std::optional<TriangleSoup> slab = heightFieldProxy(clean, estimated.normals, diagonal, spacing, out)) {
        out.source = ProxySource::HeightField;
        return std::move(*slab);
      }
      return wrapped(TriangleSoup{clean, {}}, diagonal, out.steps, out.source, wrapReach);
    }
    cleanNormals = std::move(estimated.normals);
  }

  for (int attempt = 0; attempt < 2; ++attempt) {
    StepTimer step(out.steps, attempt == 0 ? "reconstruct" : "smooth_and_reconstruct");
    if (attempt == 1) {
      // Noise makes the estimated normals disagree across the surface, and the level set then has
      // handles and bubbles: the points are smoothed onto local jets first.
      clean = smoothPoints(clean);
      if (givenNormals.empty()) cleanNormals = estimateNormals(clean).normals;
    }
    TriangleSoup surface = poissonSurface(clean, cleanNormals, spacing);
    orientOutward(surface);
    step.counts()["spacing"] = spacing;
    const bool accepted = !surface.triangles.empty() && acceptable(surface, step.counts());
    step.counts()["accepted"] = accepted;
    step.close();
    if (accepted) {
      out.source = ProxySource::Reconstructed;
      return surface;
    }
    if (attempt == 1 && !surface.triangles.empty())
      if (std::optional<HandleCuts> cut = withHandlesCut(surface, {}, out.steps)) {
        out.source = ProxySource::Reconstructed;
        return std::move(cut->surface);
      }
  }
  return wrapped(TriangleSoup{clean, {}}, diagonal, out.steps, out.source, wrapReach);
}

// Turns every data triangle (or a cloud's normals) to agree with the proxy's outward side, and
// drops cloud points that lie far from the proxy (outliers the sample did not show).
void orientDataLikeProxy(PreparedTarget& out, double spacing, std::vector<glm::vec3>& givenNormals) {
  const TriangleScene proxy(out.proxy.positions, out.proxy.triangles);
  auto proxyNormal = [&](const glm::vec3& p, float& distance) {
    const SurfaceHit hit = proxy.closestPoint(p);
    distance = hit.distance;
    const glm::uvec3 t = out.proxy.triangles[hit.face];
    return triangleNormal(out.proxy.positions[t.x], out.proxy.positions[t.y], out.proxy.positions[t.z]);
  };
  if (!out.isPointCloud()) {
    StepTimer step(out.steps, "orient_data");
    std::vector<std::uint8_t> turn(out.dataTriangles.size(), 0);
    tbb::parallel_for(std::size_t(0), out.dataTriangles.size(), [&](std::size_t f) {
      const glm::uvec3 t = out.dataTriangles[f];
      const glm::vec3 a = out.dataPoints[t.x], b = out.dataPoints[t.y], c = out.dataPoints[t.z];
      float distance = 0.0f;
      turn[f] = glm::dot(triangleAreaVector(a, b, c), proxyNormal((a + b + c) / 3.0f, distance)) < 0.0f;
    });
    std::size_t turned = 0;
    for (std::size_t f = 0; f < turn.size(); ++f)
      if (turn[f]) std::swap(out.dataTriangles[f].y, out.dataTriangles[f].z), ++turned;
    step.counts()["triangles_turned"] = turned;
    step.close();
    return;
  }
  StepTimer step(out.steps, "data_outliers");
  const float reach = float(tuning::kOutlierSurfaceSpacings * spacing);
  std::vector<glm::vec3> normals(out.dataPoints.size());
  std::vector<std::uint8_t> keep(out.dataPoints.size(), 0);
  tbb::parallel_for(std::size_t(0), out.dataPoints.size(), [&](std::size_t i) {
    float distance = 0.0f;
    const glm::vec3 n = proxyNormal(out.dataPoints[i], distance);
    keep[i] = distance <= reach;
    // A given normal keeps its direction, turned to the proxy's outward side.
    normals[i] = givenNormals.empty() ? n : (glm::dot(givenNormals[i], n) < 0.0f ? -givenNormals[i] : givenNormals[i]);
  });
  std::vector<glm::vec3> points;
  out.dataNormals.clear();
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) points.push_back(out.dataPoints[i]), out.dataNormals.push_back(normals[i]);
  step.counts()["points"] = out.dataPoints.size();
  step.counts()["outliers"] = out.dataPoints.size() - points.size();
  step.counts()["reach"] = reach;
  out.dataPoints = std::move(points);
  step.close();
}

}  // namespace

const char* proxySourceName(ProxySource source) {
  switch (source) {
    case ProxySource::Input: return "input";
    case ProxySource::ClosedHoles: return "closed_holes";
    case ProxySource::CutHandles: return "cut_handles";
    case ProxySource::Reconstructed: return "reconstructed";
    case ProxySource::Wrapped: return "wrapped";
    case ProxySource::HeightField: return "height_field";
  }
  return "?";
}

nlohmann::json PreparedTarget::toJson() const {
  nlohmann::json j;
  j["proxy"] = {{"source", proxySourceName(source)},
                {"simplified", simplified},
                {"holds_data", proxyHoldsData},
                {"vertices", proxy.positions.size()},
                {"triangles", proxy.triangles.size()}};
  j["data"] = {{"points", dataPoints.size()}, {"triangles", dataTriangles.size()}, {"point_cloud", isPointCloud()}};
  if (isPointCloud()) j["data"]["spacing"] = dataSpacing;
  j["snap_reach"] = snapReach;
  j["support"] = proxyOnData.empty() ? nlohmann::json{{"reach", supportReach}} : nlohmann::json("proxy triangles on data");
  j["steps"] = nlohmann::json::array();
  for (const PreparationStep& step : steps)
    j["steps"].push_back({{"name", step.name}, {"counts", step.counts}, {"seconds", step.seconds}});
  j["seconds"] = seconds;
  return j;
}

std::string targetPointsProblem(std::span<const glm::vec3> finitePoints) {
  if (finitePoints.empty()) return "has no finite point";
  if (finitePoints.size() < tuning::kMinTargetPoints)
    return "has only " + std::to_string(finitePoints.size()) + " distinct finite point" + (finitePoints.size() == 1 ? "" : "s") +
           "; a target needs at least " + std::to_string(tuning::kMinTargetPoints);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const glm::vec3& p : finitePoints) mean += Eigen::Vector3d(p.x, p.y, p.z);
  mean /= double(finitePoints.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const glm::vec3& p : finitePoints) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d extent = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  if (extent[1] <= tuning::kCollinearShare * extent[2]) return "has all its points on one line";
  return {};
}

PreparedTarget prepareTarget(const Mesh& target, const std::string& label) {
  const auto started = Clock::now();
  PreparedTarget out;
  StepTimer finiteStep(out.steps, "finite");
  FinitePart part = finitePart(target);
  finiteStep.counts()["points"] = part.soup.positions.size();
  finiteStep.counts()["non_finite_points"] = part.nonFinitePoints;
  finiteStep.counts()["non_finite_triangles"] = part.nonFiniteTriangles;
  finiteStep.counts()["degenerate_triangles"] = part.degenerateTriangles;
  finiteStep.close();
  if (const std::string problem = targetPointsProblem(part.soup.positions); !problem.empty())
    throw InputError(label + ": " + problem + " (nothing to fit)");
  const double diagonal = diagonalOf(part.soup.positions);
  double cloudSpacing = 0.0;  // of the points the cloud's surface was made from

  const MeshReport inputReport = inspectMesh(target);
  if (inputReport.fittable()) {
    // Already closed, manifold, genus 0 and outward: its own proxy, exactly as the fit welds it.
    const WeldedMesh welded = weld(target);
    out.proxy = {welded.positions, welded.triangles};
    out.source = ProxySource::Input;
    out.dataPoints = welded.positions;
    out.dataTriangles = welded.triangles;
  } else if (!part.soup.triangles.empty()) {
    out.proxy = meshProxy(part.soup, diagonal, out);
  } else {
    out.dataPoints = part.soup.positions;
    out.proxy = cloudProxy(part.soup.positions, part.normals, diagonal, out, cloudSpacing);
  }

  if (out.proxy.triangles.size() > tuning::kMaxProxyTriangles) {
    // A proxy this large is made anew, coarser, as a point cloud's is: from a random subsample of
    // its vertices with their normals (a Poisson surface; a wrap if that fails), in a scratch
    // preparation whose steps are listed after this one. The data keeps every triangle.
    StepTimer step(out.steps, "simplify");
    step.counts()["triangles_before"] = out.proxy.triangles.size();
    const std::vector<glm::vec3> normals = vertexNormals(out.proxy);
    step.close();
    PreparedTarget scratch;
    double spacing = 0.0;
    out.proxy = cloudProxy(out.proxy.positions, normals, diagonal, scratch, spacing);
    for (PreparationStep& s : scratch.steps) {
      s.name = "simplified_" + s.name;
      out.steps.push_back(std::move(s));
    }
    out.simplified = true;
    out.proxyHoldsData = false;
    out.proxyOnData.clear();
    if (!out.isPointCloud()) out.snapReach = std::max(out.snapReach, tuning::kSimplifiedSnapReachShare * diagonal);
  }
  if (out.source != ProxySource::Input) orientDataLikeProxy(out, cloudSpacing, part.normals);
  if (out.isPointCloud()) out.supportReach = tuning::kCloudSupportSpacings * out.dataSpacing;
  else if (out.source == ProxySource::Wrapped || out.simplified) out.supportReach = out.snapReach;
  else out.supportReach = tuning::kSimplifiedSnapReachShare * diagonal;
  out.seconds = secondsSince(started);
  return out;
}

}  // namespace sdm
