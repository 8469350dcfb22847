#include "primitives/surface_remesher.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <iterator>
#include <numbers>

namespace sdm {
namespace {

using Face = std::array<std::uint32_t, 3>;
using Edge = std::pair<std::uint32_t, std::uint32_t>;

double angleAt(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
  const glm::dvec3 u = q - p, v = r - p;
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

// The smallest angle of a triangle: the one opposite its shortest edge.
double minAngle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double ab = glm::distance(a, b), bc = glm::distance(b, c), ca = glm::distance(c, a);
  if (ab <= bc && ab <= ca) return angleAt(c, a, b);
  if (bc <= ca) return angleAt(a, b, c);
  return angleAt(b, c, a);
}

glm::dvec3 unitNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double length = glm::length(n);
  return length > 0.0 ? n / length : glm::dvec3(0.0);
}

// A vertex as an operation proposes it: where it would go and the surface normal there.
struct Corner {
  glm::dvec3 point;
  glm::dvec3 normal;
};

class Remesher {
 public:
  Remesher(PolygonMesh& mesh, const ImplicitFunction& f, const RemeshOptions& options)
      : mesh_(mesh), f_(f), options_(options), positions_(mesh.positions) {
    faces_.reserve(mesh.triangles.size());
    for (const glm::uvec3& t : mesh.triangles) faces_.push_back({t.x, t.y, t.z});
    faceAlive_.assign(faces_.size(), 1);
    vertexAlive_.assign(positions_.size(), 1);
    vertexFaces_.resize(positions_.size());
    for (std::uint32_t fi = 0; fi < faces_.size(); ++fi)
      for (std::uint32_t v : faces_[fi]) vertexFaces_[v].push_back(fi);
    normals_.reserve(positions_.size());
    glm::dvec3 gradient;
    for (const glm::dvec3& p : positions_) {
      f_.evaluate(p, gradient);
      normals_.push_back(glm::length(gradient) > 0.0 ? glm::normalize(gradient) : glm::dvec3(0.0));
    }
  }

  void run() {
    const double target = options_.targetEdgeLength;
    const double longEdge = 4.0 / 3.0 * target, shortEdge = 4.0 / 5.0 * target;
    // First clear the tiny edges marching tetrahedra leaves, while the vertices still lie on
    // the piecewise-linear surface and every face is a faithful (if thin) piece of it.
    collapseShortEdges(shortEdge, longEdge);
    for (std::uint32_t v = 0; v < positions_.size(); ++v) {
      if (!vertexAlive_[v]) continue;
      const SurfaceSample projected = project(positions_[v]);
      if (incidentFacesAcceptable(v, {projected.point, projected.normal})) move(v, projected);
    }
    for (int round = 0; round < options_.rounds; ++round) {
      splitLongEdges(longEdge);
      collapseShortEdges(shortEdge, longEdge);
      flipTowardsValenceSix();
      relax();
    }
    const double sliver = options_.sliverAngleDegrees * std::numbers::pi / 180.0;
    for (int pass = 0; pass < 4; ++pass) {
      removeSlivers(sliver, longEdge);
      flipToImproveAngles();
      relax();
    }
    writeBack();
  }

 private:
  // ---- queries -------------------------------------------------------------------------------

  static bool contains(const Face& face, std::uint32_t v) {
    return face[0] == v || face[1] == v || face[2] == v;
  }

  // The vertex after v in the face's cyclic order.
  static std::uint32_t next(const Face& face, std::uint32_t v) {
    return face[0] == v ? face[1] : (face[1] == v ? face[2] : face[0]);
  }
  static std::uint32_t third(const Face& face, std::uint32_t a, std::uint32_t b) {
    for (std::uint32_t v : face)
      if (v != a && v != b) return v;
    return a;
  }

  // The faces on edge a-b: `forward` runs a -> b, `backward` runs b -> a.
  bool edgeFaces(std::uint32_t a, std::uint32_t b, std::uint32_t& forward, std::uint32_t& backward) const {
    int forwardCount = 0, backwardCount = 0;
    forward = backward = 0;
    for (std::uint32_t fi : vertexFaces_[a]) {
      const Face& face = faces_[fi];
      if (!contains(face, b)) continue;
      if (next(face, a) == b)
        forward = fi, ++forwardCount;
      else
        backward = fi, ++backwardCount;
    }
    return forwardCount == 1 && backwardCount == 1;
  }

  bool adjacent(std::uint32_t a, std::uint32_t b) const {
    for (std::uint32_t fi : vertexFaces_[a])
      if (contains(faces_[fi], b)) return true;
    return false;
  }

  void neighbours(std::uint32_t v, std::vector<std::uint32_t>& out) const {
    out.clear();
    for (std::uint32_t fi : vertexFaces_[v])
      for (std::uint32_t w : faces_[fi])
        if (w != v) out.push_back(w);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  // On a closed manifold a vertex has as many faces as neighbours.
  int valence(std::uint32_t v) const { return static_cast<int>(vertexFaces_[v].size()); }

  Corner corner(std::uint32_t v) const { return {positions_[v], normals_[v]}; }

  glm::dvec3 faceNormal(std::uint32_t fi) const {
    const Face& f = faces_[fi];
    return unitNormal(positions_[f[0]], positions_[f[1]], positions_[f[2]]);
  }

  SurfaceSample project(const glm::dvec3& p) const {
    return projectOntoSurface(f_, p, options_.targetEdgeLength);
  }

  void move(std::uint32_t v, const SurfaceSample& sample) {
    positions_[v] = sample.point;
    normals_[v] = sample.normal;
  }

  // Whether a face may replace one whose unit normal was `previous`: it must have area, turn by
  // less than 60 degrees, and not face further from the surface normal than before unless it
  // faces along it anyway. This keeps every operation from folding the surface; the relative
  // part still lets narrow creases (where one face spans a quickly turning normal) be cleaned up.
  static bool acceptable(const Corner& a, const Corner& b, const Corner& c, const glm::dvec3& previous) {
    const glm::dvec3 n = glm::cross(b.point - a.point, c.point - a.point);
    const double twiceArea = glm::length(n);
    const double longest = std::max(
        {glm::distance(a.point, b.point), glm::distance(b.point, c.point), glm::distance(c.point, a.point)});
    if (!(twiceArea > 1e-4 * longest * longest)) return false;
    const glm::dvec3 unit = n / twiceArea;
    if (glm::dot(unit, previous) < 0.5) return false;
    const glm::dvec3 surfaceSum = a.normal + b.normal + c.normal;
    const double surfaceLength = glm::length(surfaceSum);
    if (!(surfaceLength > 0.0)) return true;
    const glm::dvec3 surface = surfaceSum / surfaceLength;
    const double alignment = glm::dot(unit, surface);
    return alignment > 0.5 || alignment >= glm::dot(previous, surface) - 1e-9;
  }

  std::vector<Edge> edges() const {
    std::vector<Edge> list;
    for (std::uint32_t fi = 0; fi < faces_.size(); ++fi) {
      if (!faceAlive_[fi]) continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = faces_[fi][k], b = faces_[fi][(k + 1) % 3];
        if (a < b) list.emplace_back(a, b);  // each edge once, from the face that runs low -> high
      }
    }
    std::sort(list.begin(), list.end());
    return list;
  }

  double length(std::uint32_t a, std::uint32_t b) const {
    return glm::distance(positions_[a], positions_[b]);
  }

  // ---- operations ----------------------------------------------------------------------------

  void replaceInFace(std::uint32_t fi, std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t& v : faces_[fi])
      if (v == from) v = to;
  }
  void detach(std::uint32_t v, std::uint32_t fi) {
    auto& list = vertexFaces_[v];
    list.erase(std::remove(list.begin(), list.end(), fi), list.end());
  }
  void addFace(const Face& face) {
    faces_.push_back(face);
    faceAlive_.push_back(1);
    const auto fi = static_cast<std::uint32_t>(faces_.size() - 1);
    for (std::uint32_t v : face) vertexFaces_[v].push_back(fi);
  }

  void split(std::uint32_t a, std::uint32_t b) {
    std::uint32_t f1 = 0, f2 = 0;
    if (!edgeFaces(a, b, f1, f2)) return;
    const std::uint32_t c = third(faces_[f1], a, b), d = third(faces_[f2], a, b);
    const glm::dvec3 middle = 0.5 * (positions_[a] + positions_[b]);
    SurfaceSample m = project(middle);
    const Corner ca = corner(a), cb = corner(b), cc = corner(c), cd = corner(d), cm{m.point, m.normal};
    const glm::dvec3 n1 = faceNormal(f1), n2 = faceNormal(f2);
    if (!(acceptable(ca, cm, cc, n1) && acceptable(cm, cb, cc, n1) && acceptable(cb, cm, cd, n2) &&
          acceptable(cm, ca, cd, n2)))
      m.point = middle;  // the flat split is always valid; a later relaxation moves it onto the surface
    const auto mi = static_cast<std::uint32_t>(positions_.size());
    positions_.push_back(m.point);
    normals_.push_back(m.normal);
    vertexAlive_.push_back(1);
    vertexFaces_.emplace_back();
    // f1 = a->b->c becomes a->m->c plus m->b->c; f2 = b->a->d becomes b->m->d plus m->a->d.
    replaceInFace(f1, b, mi);
    replaceInFace(f2, a, mi);
    detach(b, f1);
    detach(a, f2);
    vertexFaces_[mi].push_back(f1);
    vertexFaces_[mi].push_back(f2);
    addFace({mi, b, c});
    addFace({mi, a, d});
  }

  void splitLongEdges(double longEdge) {
    for (const auto& [a, b] : edges())
      if (length(a, b) > longEdge) split(a, b);
  }

  // Whether merging u and v at p keeps the mesh a manifold of the same genus with good faces.
  bool canCollapse(std::uint32_t u, std::uint32_t v, const Corner& p, double longEdge,
                   double minAngleAllowed) {
    std::uint32_t f1 = 0, f2 = 0;
    if (!edgeFaces(u, v, f1, f2)) return false;
    const std::uint32_t c = third(faces_[f1], u, v), d = third(faces_[f2], u, v);
    // Link condition: u and v may share no neighbours but the two opposite vertices.
    neighbours(u, scratchU_);
    neighbours(v, scratchV_);
    common_.clear();
    std::set_intersection(scratchU_.begin(), scratchU_.end(), scratchV_.begin(), scratchV_.end(),
                          std::back_inserter(common_));
    if (common_.size() != 2 || std::find(common_.begin(), common_.end(), c) == common_.end() ||
        std::find(common_.begin(), common_.end(), d) == common_.end())
      return false;
    if (valence(c) <= 3 || valence(d) <= 3) return false;
    for (const std::uint32_t end : {u, v}) {
      for (std::uint32_t fi : vertexFaces_[end]) {
        if (fi == f1 || fi == f2) continue;
        std::array<Corner, 3> corners;
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t w = faces_[fi][k];
          corners[k] = (w == u || w == v) ? p : corner(w);
          if (w != u && w != v && glm::distance(p.point, positions_[w]) > longEdge) return false;
        }
        if (!acceptable(corners[0], corners[1], corners[2], faceNormal(fi))) return false;
        if (minAngle(corners[0].point, corners[1].point, corners[2].point) < minAngleAllowed) return false;
      }
    }
    return true;
  }

  void collapse(std::uint32_t u, std::uint32_t v, const Corner& p) {
    positions_[v] = p.point;
    normals_[v] = p.normal;
    const std::vector<std::uint32_t> facesOfU = vertexFaces_[u];
    for (std::uint32_t fi : facesOfU) {
      if (contains(faces_[fi], v)) {
        faceAlive_[fi] = 0;
        for (std::uint32_t w : faces_[fi]) detach(w, fi);
      } else {
        replaceInFace(fi, u, v);
        vertexFaces_[v].push_back(fi);
      }
    }
    vertexFaces_[u].clear();
    vertexAlive_[u] = 0;
  }

  void collapseShortEdges(double shortEdge, double longEdge) {
    std::vector<std::pair<double, Edge>> byLength;
    for (const Edge& e : edges()) {
      const double l = length(e.first, e.second);
      if (l < shortEdge) byLength.push_back({l, e});
    }
    std::sort(byLength.begin(), byLength.end());  // shortest first; ties by vertex numbers
    for (const auto& [l, e] : byLength) {
      const auto [a, b] = e;
      if (!vertexAlive_[a] || !vertexAlive_[b] || !adjacent(a, b) || length(a, b) >= shortEdge) continue;
      const SurfaceSample m = project(0.5 * (positions_[a] + positions_[b]));
      const Corner p{m.point, m.normal};
      if (canCollapse(a, b, p, longEdge, 0.0)) collapse(a, b, p);
    }
  }

  // Whether edge a-b can be flipped to c-d without breaking the manifold: c-d must not be an
  // edge already, and a and b keep at least three neighbours.
  bool flipIsManifold(std::uint32_t a, std::uint32_t b, std::uint32_t& f1, std::uint32_t& f2,
                      std::uint32_t& c, std::uint32_t& d) const {
    if (!edgeFaces(a, b, f1, f2)) return false;
    c = third(faces_[f1], a, b);
    d = third(faces_[f2], a, b);
    return c != d && valence(a) > 3 && valence(b) > 3 && !adjacent(c, d);
  }

  bool flipIsAcceptable(std::uint32_t a, std::uint32_t b, std::uint32_t f1, std::uint32_t f2, std::uint32_t c,
                        std::uint32_t d) const {
    const glm::dvec3 previous = glm::normalize(faceNormal(f1) + faceNormal(f2));
    return acceptable(corner(a), corner(d), corner(c), previous) &&
           acceptable(corner(d), corner(b), corner(c), previous);
  }

  void flip(std::uint32_t a, std::uint32_t b, std::uint32_t f1, std::uint32_t f2, std::uint32_t c,
            std::uint32_t d) {
    // a->b->c and b->a->d around the quad a, d, b, c become a->d->c and d->b->c.
    faces_[f1] = {a, d, c};
    faces_[f2] = {d, b, c};
    detach(a, f2);
    detach(b, f1);
    vertexFaces_[c].push_back(f2);
    vertexFaces_[d].push_back(f1);
  }

  // The smallest angle of the two faces on edge a-b, as they are and with the edge flipped to c-d.
  std::pair<double, double> flipAngles(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                                       std::uint32_t d) const {
    const auto &pa = positions_[a], &pb = positions_[b], &pc = positions_[c], &pd = positions_[d];
    return {std::min(minAngle(pa, pb, pc), minAngle(pb, pa, pd)),
            std::min(minAngle(pa, pd, pc), minAngle(pd, pb, pc))};
  }

  void flipTowardsValenceSix() {
    for (const auto& [a, b] : edges()) {
      std::uint32_t f1 = 0, f2 = 0, c = 0, d = 0;
      if (!flipIsManifold(a, b, f1, f2, c, d)) continue;
      auto deviation = [](int va, int vb, int vc, int vd) {
        return std::abs(va - 6) + std::abs(vb - 6) + std::abs(vc - 6) + std::abs(vd - 6);
      };
      const int before = deviation(valence(a), valence(b), valence(c), valence(d));
      const int after = deviation(valence(a) - 1, valence(b) - 1, valence(c) + 1, valence(d) + 1);
      if (after < before && flipIsAcceptable(a, b, f1, f2, c, d)) flip(a, b, f1, f2, c, d);
    }
  }

  // Flips edges whose two faces have a larger smallest angle the other way (the max-min angle
  // criterion behind Delaunay triangulations).
  void flipToImproveAngles() {
    for (int pass = 0; pass < 3; ++pass) {
      bool changed = false;
      for (const auto& [a, b] : edges()) {
        std::uint32_t f1 = 0, f2 = 0, c = 0, d = 0;
        if (!flipIsManifold(a, b, f1, f2, c, d)) continue;
        // Only edges that fail the Delaunay test (opposite angles summing to more than pi) can
        // gain by a flip; the cheap test spares most edges the full comparison.
        const auto &pa = positions_[a], &pb = positions_[b];
        if (angleAt(positions_[c], pa, pb) + angleAt(positions_[d], pa, pb) <= std::numbers::pi) continue;
        const auto [before, after] = flipAngles(a, b, c, d);
        if (after > before + 1e-3 && flipIsAcceptable(a, b, f1, f2, c, d))
          flip(a, b, f1, f2, c, d), changed = true;
      }
      if (!changed) break;
    }
  }

  // Moves each vertex halfway to the centroid of its neighbours within the tangent plane, then
  // back onto the surface; a move that would spoil an incident face is skipped.
  void relax() {
    std::vector<std::uint32_t> ring;
    for (std::uint32_t v = 0; v < positions_.size(); ++v) {
      if (!vertexAlive_[v]) continue;
      neighbours(v, ring);
      glm::dvec3 centroid(0.0);
      for (std::uint32_t w : ring) centroid += positions_[w];
      centroid /= static_cast<double>(ring.size());
      const glm::dvec3 p = positions_[v], n = normals_[v];
      const glm::dvec3 offset = centroid - p;
      const SurfaceSample moved = project(p + 0.5 * (offset - glm::dot(offset, n) * n));
      if (incidentFacesAcceptable(v, {moved.point, moved.normal})) move(v, moved);
    }
  }

  bool incidentFacesAcceptable(std::uint32_t v, const Corner& p) const {
    for (std::uint32_t fi : vertexFaces_[v]) {
      std::array<Corner, 3> corners;
      for (int k = 0; k < 3; ++k) corners[k] = faces_[fi][k] == v ? p : corner(faces_[fi][k]);
      if (!acceptable(corners[0], corners[1], corners[2], faceNormal(fi))) return false;
    }
    return true;
  }

  // Triangles below the sliver angle: an obtuse one ("cap") loses its longest edge by a flip, a
  // needle loses its shortest edge by a collapse to whichever point leaves the best angles.
  void removeSlivers(double sliver, double longEdge) {
    for (std::uint32_t fi = 0; fi < faces_.size(); ++fi) {
      if (!faceAlive_[fi]) continue;
      const Face face = faces_[fi];
      std::array<double, 3> angle;
      for (int k = 0; k < 3; ++k)
        angle[k] = angleAt(positions_[face[k]], positions_[face[(k + 1) % 3]], positions_[face[(k + 2) % 3]]);
      const double smallest = *std::min_element(angle.begin(), angle.end());
      if (smallest >= sliver) continue;
      const int widest = static_cast<int>(std::max_element(angle.begin(), angle.end()) - angle.begin());
      if (angle[widest] > 0.5 * std::numbers::pi) {
        const std::uint32_t a = face[(widest + 1) % 3], b = face[(widest + 2) % 3];
        std::uint32_t f1 = 0, f2 = 0, c = 0, d = 0;
        if (flipIsManifold(a, b, f1, f2, c, d)) {
          const auto [before, after] = flipAngles(a, b, c, d);
          if (after > before && flipIsAcceptable(a, b, f1, f2, c, d)) {
            flip(a, b, f1, f2, c, d);
            continue;
          }
        }
      }
      // The shortest edge is opposite the smallest angle.
      const int sharpest = static_cast<int>(std::min_element(angle.begin(), angle.end()) - angle.begin());
      const std::uint32_t u = face[(sharpest + 1) % 3], v = face[(sharpest + 2) % 3];
      const SurfaceSample middle = project(0.5 * (positions_[u] + positions_[v]));
      for (const Corner& p : {Corner{middle.point, middle.normal}, corner(u), corner(v)}) {
        if (canCollapse(u, v, p, 1.5 * longEdge, smallest)) {
          collapse(u, v, p);
          break;
        }
      }
    }
  }

  void writeBack() {
    std::vector<std::uint32_t> renumber(positions_.size(), 0);
    mesh_.positions.clear();
    for (std::uint32_t v = 0; v < positions_.size(); ++v) {
      if (!vertexAlive_[v]) continue;
      renumber[v] = static_cast<std::uint32_t>(mesh_.positions.size());
      mesh_.positions.push_back(positions_[v]);
    }
    mesh_.triangles.clear();
    for (std::uint32_t fi = 0; fi < faces_.size(); ++fi)
      if (faceAlive_[fi])
        mesh_.triangles.push_back(
            {renumber[faces_[fi][0]], renumber[faces_[fi][1]], renumber[faces_[fi][2]]});
  }

  PolygonMesh& mesh_;
  const ImplicitFunction& f_;
  RemeshOptions options_;
  std::vector<glm::dvec3> positions_;
  std::vector<glm::dvec3> normals_;  // unit surface normal at each vertex, kept with its position
  std::vector<Face> faces_;
  std::vector<char> faceAlive_, vertexAlive_;
  std::vector<std::vector<std::uint32_t>> vertexFaces_;
  std::vector<std::uint32_t> scratchU_, scratchV_, common_;
};

}  // namespace

SurfaceSample projectOntoSurface(const ImplicitFunction& f, glm::dvec3 p, double maxStep) {
  glm::dvec3 gradient(0.0);
  for (int i = 0; i < 10; ++i) {
    const double value = f.evaluate(p, gradient);
    const double g2 = glm::dot(gradient, gradient);
    if (!(g2 > 0.0)) break;
    glm::dvec3 step = value / g2 * gradient;
    const double stepLength = glm::length(step);
    if (stepLength > maxStep) step *= maxStep / stepLength;
    p -= step;
    if (stepLength < 1e-9 * maxStep) break;  // the gradient just evaluated is the one at p
  }
  const double length = glm::length(gradient);
  return {p, length > 0.0 ? gradient / length : glm::dvec3(0.0)};
}

void remeshOntoImplicit(PolygonMesh& mesh, const ImplicitFunction& f, const RemeshOptions& options) {
  Remesher(mesh, f, options).run();
}

}  // namespace sdm
