#include "geometry/triangle_scene.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "geometry/embree_device.h"
#include "geometry/triangle_geometry.h"

namespace sdm {
namespace {

// Whether a face's plane lies farther than `radius` from the query: then so does the face. The
// slack covers the rounding of this measure and of closestPointOnTriangle, so a face is passed
// over only where the full measure would find it outside the ball too.
struct PlaneTest {
  const glm::vec4* planes = nullptr;
  float slack = 0.0f;
  PlaneTest(const glm::vec4* facePlanes, float extent, const glm::vec3& query)
      : planes(facePlanes),
        slack(tuning::kPlaneTestSlack * (extent + std::max({std::fabs(query.x), std::fabs(query.y), std::fabs(query.z)}))) {}
  bool beyond(std::uint32_t face, const glm::vec3& query, float radius) const {
    const glm::vec4& plane = planes[face];
    return std::fabs(plane.x * query.x + plane.y * query.y + plane.z * query.z - plane.w) > radius + slack;
  }
};

// Query state handed to Embree's point-query callback through userPtr (never globals).
struct PointQueryState {
  const TriangleScene* scene;
  glm::vec3 query;
  PlaneTest planes;
  float maxDistance;  // only faces closer than this count
  SurfaceHit best;
};

// Whether `hit` on `face` wins over the best so far: the smaller distance, and on a tie (a point
// shared by faces) the lower face index, so that the answer does not depend on the order in
// which Embree's hierarchy (different for each instruction set) hands the faces over.
bool beats(const SurfaceHit& hit, std::uint32_t face, const SurfaceHit& best) {
  if (!best.valid) return true;
  return hit.distance < best.distance || (hit.distance == best.distance && face < best.face);
}

template <typename Score>
bool visitFace(RTCPointQueryFunctionArguments* args, PointQueryState* state, Score score) {
  const std::uint32_t face = args->primID;
  if (state->planes.beyond(face, state->query, args->query->radius)) return false;
  const glm::uvec3 t = state->scene->triangles()[face];
  const auto p = state->scene->positions();
  SurfaceHit hit;
  if (!score(state->query, p[t.x], p[t.y], p[t.z], hit)) return false;
  if (!(hit.distance < state->maxDistance) || !beats(hit, face, state->best)) return false;
  hit.face = face;
  hit.valid = true;
  state->best = hit;
  // Shrink the search ball to the faces as close, give or take Embree's rounding of its box
  // test, so that a face tied with this one is still visited.
  args->query->radius = std::min(state->maxDistance, TriangleScene::radiusReaching(hit.distance) + state->planes.slack);
  return true;
}

bool visitClosest(RTCPointQueryFunctionArguments* args, PointQueryState* state) {
  return visitFace(args, state, [](const glm::vec3& q, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, SurfaceHit& hit) {
    const ClosestOnTriangle closest = closestPointOnTriangle(q, a, b, c);
    hit.point = closest.point;
    hit.bary = closest.bary;
    hit.distance = std::sqrt(closest.distanceSquared);
    return true;
  });
}

bool closestPointCallback(RTCPointQueryFunctionArguments* args) {
  return visitClosest(args, static_cast<PointQueryState*>(args->userPtr));
}

bool footInsideCallback(RTCPointQueryFunctionArguments* args) {
  return visitFace(args, static_cast<PointQueryState*>(args->userPtr), [](const glm::vec3& q, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, SurfaceHit& hit) {
    const glm::vec3 n = triangleAreaVector(a, b, c);
    const float n2 = glm::dot(n, n);
    if (!(n2 > 0.0f)) return false;
    const float signedHeight = glm::dot(q - a, n) / std::sqrt(n2);
    const glm::vec3 foot = q - signedHeight * (n / std::sqrt(n2));
    // Barycentric coordinates of the foot from sub-triangle areas.
    const float u = glm::dot(triangleAreaVector(foot, b, c), n) / n2;
    const float v = glm::dot(triangleAreaVector(a, foot, c), n) / n2;
    const float w = 1.0f - u - v;
    constexpr float kSlack = -1e-6f;  // a foot on a shared edge belongs to both faces
    if (u < kSlack || v < kSlack || w < kSlack) return false;
    hit.point = foot;
    hit.bary = {u, v, w};
    hit.distance = std::fabs(signedHeight);
    return true;
  });
}

struct AnyState {
  const TriangleScene* scene;
  glm::vec3 query;
  PlaneTest planes;
  bool found = false;
};

bool anyCloserCallback(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<AnyState*>(args->userPtr);
  if (state->planes.beyond(args->primID, state->query, args->query->radius)) return false;
  const glm::uvec3 t = state->scene->triangles()[args->primID];
  const auto p = state->scene->positions();
  const float distance = std::sqrt(closestPointOnTriangle(state->query, p[t.x], p[t.y], p[t.z]).distanceSquared);
  if (!(distance < args->query->radius)) return false;
  state->found = true;
  args->query->radius = 0.0f;  // found: nothing else needs a visit
  return true;
}

struct UnlessState {
  PointQueryState closest;
  float near;
};

bool closestUnlessCallback(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<UnlessState*>(args->userPtr);
  const bool closer = visitClosest(args, &state->closest);
  if (closer && state->closest.best.distance < state->near) args->query->radius = 0.0f;  // near enough: done
  return closer;
}

struct NearState {
  const std::function<void(std::uint32_t)>* visit;
};

bool forEachCallback(RTCPointQueryFunctionArguments* args) {
  (*static_cast<NearState*>(args->userPtr)->visit)(args->primID);
  return false;
}

}  // namespace

TriangleScene::TriangleScene(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles)
    : vertexCount_(positions.size()), triangles_(triangles.begin(), triangles.end()) {
  EmbreeDevice& device = EmbreeDevice::shared();
  vertices_.assign(positions.size() * 3 + 4, 0.0f);
  std::memcpy(vertices_.data(), positions.data(), positions.size() * sizeof(glm::vec3));
  scene_ = rtcNewScene(device.handle());
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  geometry_ = rtcNewGeometry(device.handle(), RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(geometry_, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices_.data(), 0,
                             sizeof(float) * 3, positions.size());
  rtcSetSharedGeometryBuffer(geometry_, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, triangles_.data(), 0,
                             sizeof(glm::uvec3), triangles_.size());
  rtcSetGeometryBuildQuality(geometry_, RTC_BUILD_QUALITY_REFIT);
  rtcCommitGeometry(geometry_);
  rtcAttachGeometry(scene_, geometry_);
  rtcCommitScene(scene_);
  device.check("building a triangle scene");
  computePlanes();
}

void TriangleScene::computePlanes() {
  const auto p = positions();
  planes_.resize(triangles_.size());
  extent_ = 0.0f;
  for (const glm::vec3& v : p) extent_ = std::max({extent_, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  // In double, so that a sliver's normal is as close to its plane as its corners allow.
  tbb::parallel_for(std::size_t(0), triangles_.size(), [&](std::size_t f) {
    const glm::uvec3 t = triangles_[f];
    const glm::dvec3 a(p[t.x]), b(p[t.y]), c(p[t.z]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double length = glm::length(n);
    // No area: no plane, never passed over.
    planes_[f] = length > 0.0 ? glm::vec4(glm::vec3(n / length), float(glm::dot(n / length, a))) : glm::vec4(0.0f);
  });
}

TriangleScene::~TriangleScene() {
  if (geometry_) rtcReleaseGeometry(geometry_);
  if (scene_) rtcReleaseScene(scene_);
}

void TriangleScene::updatePositions(std::span<const glm::vec3> positions) {
  std::memcpy(vertices_.data(), positions.data(), std::min(positions.size(), vertexCount_) * sizeof(glm::vec3));
  rtcUpdateGeometryBuffer(geometry_, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(geometry_);
  rtcCommitScene(scene_);
  EmbreeDevice::shared().check("updating a triangle scene");
  computePlanes();
}

SurfaceHit TriangleScene::closestPoint(const glm::vec3& query, float maxDistance) const {
  RTCPointQuery pointQuery{query.x, query.y, query.z, 0.0f, maxDistance};
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  PointQueryState state{this, query, PlaneTest(planes_.data(), extent_, query), maxDistance, {}};
  rtcPointQuery(scene_, &pointQuery, &context, closestPointCallback, &state);
  return state.best;
}

bool TriangleScene::anyCloserThan(const glm::vec3& query, float radius) const {
  RTCPointQuery pointQuery{query.x, query.y, query.z, 0.0f, radius};
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  AnyState state{this, query, PlaneTest(planes_.data(), extent_, query)};
  rtcPointQuery(scene_, &pointQuery, &context, anyCloserCallback, &state);
  return state.found;
}

SurfaceHit TriangleScene::closestUnlessCloserThan(const glm::vec3& query, float near, float maxDistance) const {
  RTCPointQuery pointQuery{query.x, query.y, query.z, 0.0f, maxDistance};
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  UnlessState state{{this, query, PlaneTest(planes_.data(), extent_, query), maxDistance, {}}, near};
  rtcPointQuery(scene_, &pointQuery, &context, closestUnlessCallback, &state);
  return state.closest.best;
}

SurfaceHit TriangleScene::nearestFootInside(const glm::vec3& query, float maxDistance) const {
  RTCPointQuery pointQuery{query.x, query.y, query.z, 0.0f, maxDistance};
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  PointQueryState state{this, query, PlaneTest(planes_.data(), extent_, query), maxDistance, {}};
  rtcPointQuery(scene_, &pointQuery, &context, footInsideCallback, &state);
  return state.best;
}

RayHit TriangleScene::intersect(const glm::vec3& origin, const glm::vec3& direction, float tNear, float tFar) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rayHit{};
  rayHit.ray.org_x = origin.x;
  rayHit.ray.org_y = origin.y;
  rayHit.ray.org_z = origin.z;
  rayHit.ray.dir_x = direction.x;
  rayHit.ray.dir_y = direction.y;
  rayHit.ray.dir_z = direction.z;
  rayHit.ray.tnear = tNear;
  rayHit.ray.tfar = tFar;
  rayHit.ray.mask = 0xFFFFFFFFu;
  rayHit.ray.flags = 0;
  rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rayHit);
  if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  // Embree's hit, its distance and its barycentrics round differently on each instruction set
  // (fused multiply-adds or not), and at a shared edge it may report either face. The answer is
  // the first of the faces about its hit point by the exact-order test below, ties to the lower
  // index, so that every machine gets the same bits.
  const glm::dvec3 o(origin), d(direction);
  const glm::vec3 at = origin + rayHit.ray.tfar * direction;
  const float reach = tuning::kRayHitRetestShare * (extent_ + std::max({std::fabs(at.x), std::fabs(at.y), std::fabs(at.z)}));
  RayHit best;
  auto consider = [&](std::uint32_t face) {
    const glm::uvec3 t = triangles_[face];
    const auto p = positions();
    const std::optional<RayTriangleHit> hit = rayTriangleHit(o, d, glm::dvec3(p[t.x]), glm::dvec3(p[t.y]), glm::dvec3(p[t.z]));
    if (!hit || !(hit->t > double(tNear)) || !(hit->t < double(tFar))) return;
    const float tf = float(hit->t);
    if (best.valid && (tf > best.t || (tf == best.t && face > best.face))) return;
    best.valid = true;
    best.face = face;
    best.t = tf;
    best.bary = glm::vec3(1.0 - hit->u - hit->v, hit->u, hit->v);
  };
  consider(rayHit.hit.primID);
  forEachFaceNear(at, reach, consider);
  if (!best.valid) {  // Embree's hit lies outside the face by the exact test (a graze): keep it
    best.valid = true;
    best.face = rayHit.hit.primID;
    best.t = rayHit.ray.tfar;
    best.bary = {1.0f - rayHit.hit.u - rayHit.hit.v, rayHit.hit.u, rayHit.hit.v};
  }
  return best;
}

void TriangleScene::forEachFaceNear(const glm::vec3& centre, float radius, const std::function<void(std::uint32_t)>& visit) const {
  RTCPointQuery pointQuery{centre.x, centre.y, centre.z, 0.0f, radius};
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  NearState state{&visit};
  rtcPointQuery(scene_, &pointQuery, &context, forEachCallback, &state);
}

}  // namespace sdm
