#include "fit/star_mover.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/tuning.h"
#include "geometry/triangle_intersection.h"
#include "param/progressive_embedding.h"
#include "surface/face_on_target.h"

namespace sdm {
namespace {

using glm::dvec3;

using tuning::kBadnessMarginCosine;
using tuning::kSliverThinness;

double thinness(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::dvec3 da(a), db(b), dc(c);
  const double twiceArea = glm::length(glm::cross(db - da, dc - da));
  const double longest = std::max({glm::length(db - da), glm::length(dc - db), glm::length(da - dc)});
  return longest > 0.0 ? twiceArea / (longest * longest) : 0.0;
}

// How badly a face disagrees with the target; `counted`: whether faceOnTarget, the rule of
// `sdm eval`, calls it flipped or degenerate.
double faceBadness(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const TargetSurface& target,
                   std::span<const std::uint32_t> cornerFaces, bool& counted) {
  const FaceOnTarget face = faceOnTarget(a, b, c, target, cornerFaces);
  counted = face.side != FaceSide::Outward;
  if (face.side == FaceSide::Degenerate) return 1.0 + kBadnessMarginCosine;
  const double q = thinness(a, b, c);
  const double cosine = glm::dot(glm::normalize(face.areaVector), glm::dvec3(face.closest.normal));
  const double sliver = q < kSliverThinness ? 0.5 * (kSliverThinness - q) / kSliverThinness : 0.0;
  return sliver + (cosine > 0.0 ? std::max(0.0, kBadnessMarginCosine - cosine) : 1.0 + kBadnessMarginCosine - cosine);
}

// Slack of a grid query: the grid holds the faces where they were gridded, up to float rounding.
float gridPad(const glm::vec3& low, const glm::vec3& high) {
  return 1e-5f * (1.0f + std::max({std::fabs(low.x), std::fabs(low.y), std::fabs(low.z), std::fabs(high.x),
                                   std::fabs(high.y), std::fabs(high.z)}));
}

}  // namespace

bool isFlippedOrDegenerate(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const TargetSurface& target,
                           std::span<const std::uint32_t> cornerFaces) {
  bool counted = false;
  faceBadness(a, b, c, target, cornerFaces, counted);
  return counted;
}

std::vector<std::uint32_t> flippedOrDegenerateFaces(std::span<const glm::uvec3> triangles, const LiftedMesh& mesh,
                                                    const TargetSurface& target) {
  std::vector<std::uint8_t> flipped(triangles.size(), 0);
  tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t f) {
    const glm::uvec3 t = triangles[f];
    const std::uint32_t cornerFaces[3] = {mesh.at[t.x].face, mesh.at[t.y].face, mesh.at[t.z].face};
    flipped[f] = isFlippedOrDegenerate(glm::vec3(mesh.surface[t.x]), glm::vec3(mesh.surface[t.y]),
                                       glm::vec3(mesh.surface[t.z]), target, cornerFaces);
  });
  std::vector<std::uint32_t> list;
  for (std::uint32_t f = 0; f < triangles.size(); ++f)
    if (flipped[f]) list.push_back(f);
  return list;
}

double StarMover::badnessAround(std::uint32_t v, const glm::vec3& moved, std::uint32_t movedOn, double bound,
                                Defects* defects, const Neighbourhood* near) const {
  if (defects) *defects = {}, bound = std::numeric_limits<double>::infinity();
  double sum = 0.0;
  const auto faces = topology_.faces(v);
  for (std::uint32_t f : faces) {
    if (sum >= bound) return sum;
    const glm::uvec3 t = triangles_[f];
    bool counted = false;
    std::uint32_t cornerFaces[3];
    for (int k = 0; k < 3; ++k) cornerFaces[k] = t[k] == v ? movedOn : mesh_.at[t[k]].face;
    sum += faceBadness(at(t.x, v, moved), at(t.y, v, moved), at(t.z, v, moved), target_, cornerFaces, counted);
    if (defects) defects->flipped += counted;
  }
  if (!crossings_) return sum;
  if (near && !near->holds(moved)) near = nullptr;
  // Of the gathered faces, those that may meet the star's faces with v at `moved` (the star's box
  // holds every face's): one pass over the list for the star instead of one per face.
  thread_local Neighbourhood meeting;
  if (near) {
    meeting.box = OutwardBox{};
    meeting.box.add(dvec3(moved));
    for (std::uint32_t u : topology_.ring(v)) meeting.box.add(mesh_.surface[u]);
    meeting.faces.clear();
    meeting.boxes.clear();
    for (std::size_t i = 0; i < near->faces.size(); ++i)
      if (meeting.box.meets(near->boxes[i])) meeting.faces.push_back(near->faces[i]), meeting.boxes.push_back(near->boxes[i]);
    near = &meeting;
  }
  for (std::uint32_t f : faces) {
    if (sum >= bound) return sum;
    const glm::uvec3 t = triangles_[f];
    const std::size_t crossings = intersections(t, at(t.x, v, moved), at(t.y, v, moved), at(t.z, v, moved), near);
    sum += double(crossings);
    if (defects) defects->crossings += crossings;
  }
  return sum;
}

std::vector<dvec3> StarMover::starCandidates(std::uint32_t v, std::span<const double> depths) const {
  const dvec3 from = mesh_.sphere[v];
  dvec3 mean(0.0);
  std::vector<dvec3> candidates;
  const auto ring = topology_.ring(v);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const dvec3 u = mesh_.sphere[ring[i]], w = mesh_.sphere[ring[(i + 1) % ring.size()]];
    mean += u;
    for (double t : depths) {
      candidates.push_back(glm::normalize((1.0 - t) * from + t * u));
      candidates.push_back(glm::normalize((1.0 - t) * from + t * 0.5 * (u + w)));
    }
  }
  const dvec3 centre = glm::normalize(mean);
  for (double t : tuning::kStarCentreDepths) candidates.push_back(glm::normalize((1.0 - t) * from + t * centre));
  return candidates;
}

std::vector<AtlasPoint> StarMover::surfaceCandidates(std::uint32_t v, std::span<const double> depths) const {
  const glm::vec3 from(mesh_.surface[v]);
  glm::vec3 mean(0.0f);
  std::vector<glm::vec3> points;
  const auto ring = topology_.ring(v);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const glm::vec3 u(mesh_.surface[ring[i]]), w(mesh_.surface[ring[(i + 1) % ring.size()]]);
    mean += u;
    for (double t : depths) {
      points.push_back(glm::mix(from, u, float(t)));
      points.push_back(glm::mix(from, 0.5f * (u + w), float(t)));
    }
  }
  const glm::vec3 centre = mean / float(std::max<std::size_t>(ring.size(), 1));
  for (double t : tuning::kStarCentreDepths) points.push_back(glm::mix(from, centre, float(t)));
  std::vector<AtlasPoint> candidates;
  candidates.reserve(points.size());
  for (const glm::vec3& p : points) {
    const TargetPoint q = target_.project(p, mesh_.at[v].face);
    candidates.push_back({q.face, glm::dvec3(q.bary)});
  }
  return candidates;
}

bool StarMover::positiveAround(std::uint32_t v, const dvec3& y) const {
  for (std::uint32_t f : topology_.faces(v)) {
    const glm::uvec3 t = triangles_[f];
    auto s = [&](std::uint32_t u) { return u == v ? y : mesh_.sphere[u]; };
    if (!clearlyPositiveOnSphere(s(t.x), s(t.y), s(t.z))) return false;
  }
  return true;
}

void StarMover::moveTo(std::uint32_t v, const dvec3& y, const AtlasPoint& at) {
  mesh_.sphere[v] = y;
  mesh_.at[v] = at;
  mesh_.surface[v] = atlas_.lift(at);
  mesh_.normal[v] = atlas_.liftNormal(at);
  if (!crossings_) return;
  const auto faces = topology_.faces(v);
  for (std::uint32_t f : faces) rebox(f);
  movedFaces_.insert(movedFaces_.end(), faces.begin(), faces.end());
  const std::size_t regridAfter = std::max(tuning::kCrossingGridMinMovedFaces,
                                           std::size_t(tuning::kCrossingGridMovedFacesPerRoot * std::sqrt(double(triangles_.size()))));
  if (movedFaces_.size() > regridAfter) regrid();
}

void StarMover::rebox(std::uint32_t face) {
  const glm::uvec3 t = triangles_[face];
  const dvec3 &a = mesh_.surface[t.x], &b = mesh_.surface[t.y], &c = mesh_.surface[t.z];
  boxes_[face] = OutwardBox::around(glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c)));
}

void StarMover::countCrossings(bool on) {
  crossings_ = on;
  if (!on) return;
  boxes_.resize(triangles_.size());
  for (std::uint32_t f = 0; f < triangles_.size(); ++f) rebox(f);
  regrid();
}

void StarMover::regrid() {
  gridded_.resize(mesh_.surface.size());
  for (std::size_t u = 0; u < gridded_.size(); ++u) gridded_[u] = glm::vec3(mesh_.surface[u]);
  grid_.build(gridded_, triangles_, float(tuning::kCrossingGridCellExtents), tuning::kCrossingGridWideCells);
  movedFaces_.clear();
}

void StarMover::gatherAround(std::uint32_t v, std::span<const glm::vec3> places, Neighbourhood& out) const {
  dvec3 low(std::numeric_limits<double>::infinity()), high(-std::numeric_limits<double>::infinity());
  for (const glm::vec3& p : places) low = glm::min(low, dvec3(p)), high = glm::max(high, dvec3(p));
  for (std::uint32_t u : topology_.ring(v)) low = glm::min(low, mesh_.surface[u]), high = glm::max(high, mesh_.surface[u]);
  out.box = OutwardBox::around(low, high);
  out.boxes.clear();
  out.faces.clear();
  SeenMarks& seen = seen_.local();
  seen.nextQuery(triangles_.size());
  auto keep = [&](std::uint32_t g) {
    if (!out.box.meets(boxes_[g]) || std::exchange(seen.by[g], seen.query) == seen.query) return;
    out.boxes.push_back(boxes_[g]);
    out.faces.push_back(g);
  };
  const glm::vec3 fLow(low), fHigh(high);
  const float pad = gridPad(fLow, fHigh);
  grid_.forEachFaceMeeting(fLow - pad, fHigh + pad, keep);
  for (std::uint32_t g : movedFaces_) keep(g);
}

std::size_t StarMover::intersections(const glm::uvec3& t, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                                     const Neighbourhood* near) const {
  const dvec3 da(a), db(b), dc(c);
  const dvec3 normal = triangleNormalOf(da, db, dc);
  const dvec3 low = glm::min(da, glm::min(db, dc)), high = glm::max(da, glm::max(db, dc));
  std::size_t count = 0;
  const OutwardBox box = OutwardBox::around(low, high);
  auto crosses = [&](std::uint32_t g) {
    const glm::uvec3 s = triangles_[g];
    bool shares = false;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) shares = shares || t[i] == s[j];
    if (shares) return false;
    const dvec3 &d = mesh_.surface[s.x], &e = mesh_.surface[s.y], &f = mesh_.surface[s.z];
    // Boxes apart (strictly: closed triangles that touch intersect): no test needed.
    const dvec3 otherLow = glm::min(d, glm::min(e, f)), otherHigh = glm::max(d, glm::max(e, f));
    if (glm::any(glm::lessThan(high, otherLow)) || glm::any(glm::lessThan(otherHigh, low))) return false;
    return trianglesIntersect(da, db, dc, normal, d, e, f);
  };
  if (near) {
    // Gathered once for the star: each face there once, its box beside it.
    for (std::size_t i = 0; i < near->faces.size(); ++i)
      if (box.meets(near->boxes[i])) count += crosses(near->faces[i]);
    return count;
  }
  SeenMarks& seen = seen_.local();
  seen.nextQuery(triangles_.size());
  auto test = [&](std::uint32_t g) {
    if (!box.meets(boxes_[g]) || std::exchange(seen.by[g], seen.query) == seen.query) return;
    count += crosses(g);
  };
  // A face that meets this one has its box overlapping this box: it is gridded where it is now,
  // up to float rounding (the pad), or it is among the faces moved since.
  const glm::vec3 fLow(low), fHigh(high);
  const float pad = gridPad(fLow, fHigh);
  grid_.forEachFaceMeeting(fLow - pad, fHigh + pad, test);
  for (std::uint32_t g : movedFaces_) test(g);
  return count;
}

}  // namespace sdm
