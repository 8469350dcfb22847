// The batch rule (fit_backend.h): how a batch of selections moves the vertices they reach.
#include <catch2/catch.hpp>

#include "fit/cpu_backend.h"
#include "fit/fit_kernels.h"
#include "geometry/mesh_topology.h"
#include "support/test_meshes.h"

using namespace sdm;

namespace {

NeighbourhoodBatch oneVertexBatch(std::uint32_t vertex, std::vector<glm::vec3> targets, std::vector<std::uint32_t> winners,
                                  std::vector<float> weights, bool anchored, float alpha) {
  NeighbourhoodBatch batch;
  batch.targets = std::move(targets);
  batch.winners = std::move(winners);
  batch.vertices = {vertex};
  batch.start = {0, std::uint32_t(weights.size())};
  for (std::uint32_t k = 0; k < weights.size(); ++k) batch.selection.push_back(k);
  batch.weight = std::move(weights);
  batch.anchored = {std::uint8_t(anchored)};
  batch.alpha = alpha;
  return batch;
}

}  // namespace

TEST_CASE("one selection is the paper's update (eq. 17)", "[fit][batch]") {
  const std::vector<glm::vec3> snapshot = {{0, 0, 0}, {1, 2, 3}};
  const glm::vec3 p(4, 0, 0);
  const float g = 0.4f, alpha = 0.3f;
  const NeighbourhoodBatch free = oneVertexBatch(1, {p}, {0}, {g}, false, alpha);
  const glm::vec3 expected = snapshot[1] + g * (p - snapshot[1] + alpha * (snapshot[1] - snapshot[0]));
  const glm::vec3 moved = kernels::neighbourhoodMove(free, 0, snapshot);
  CHECK(glm::length(moved - expected) < 1e-6f);
  // An anchored vertex gets the proposal without the alpha term; Psi projects it afterwards.
  const NeighbourhoodBatch anchored = oneVertexBatch(1, {p}, {0}, {g}, true, alpha);
  CHECK(glm::length(kernels::neighbourhoodMove(anchored, 0, snapshot) - (snapshot[1] + g * (p - snapshot[1]))) < 1e-6f);
}

TEST_CASE("overlapping selections move a vertex to their weighted mean, never past it", "[fit][batch]") {
  const std::vector<glm::vec3> snapshot = {{0, 0, 0}};
  // Two strong pulls on the same vertex (it is its own winner, so the alpha term vanishes).
  const NeighbourhoodBatch batch = oneVertexBatch(0, {{1, 0, 0}, {0, 1, 0}}, {0, 0}, {0.8f, 0.8f}, false, 0.3f);
  const glm::vec3 moved = kernels::neighbourhoodMove(batch, 0, snapshot);
  CHECK(moved.x == Approx(0.5f));
  CHECK(moved.y == Approx(0.5f));
  // Weak pulls add up as in sequence to first order.
  const NeighbourhoodBatch weak = oneVertexBatch(0, {{1, 0, 0}, {0, 1, 0}}, {0, 0}, {0.1f, 0.2f}, false, 0.3f);
  const glm::vec3 small = kernels::neighbourhoodMove(weak, 0, snapshot);
  CHECK(small.x == Approx(0.1f));
  CHECK(small.y == Approx(0.2f));
}

TEST_CASE("a batch reads one snapshot: moves do not see each other", "[fit][batch]") {
  const Mesh mesh = test::octahedron();
  const MeshTopology topology(mesh.positions.size(), mesh.triangles);
  CpuBackend backend(2);
  backend.bind(topology, mesh.triangles, mesh.positions);
  // Selection 0 moves the winner (vertex 0) and its neighbour 2; vertex 2's alpha term must use
  // vertex 0's position from before the batch.
  NeighbourhoodBatch batch;
  batch.targets = {{2, 0, 0}};
  batch.winners = {0};
  batch.vertices = {0, 2};
  batch.start = {0, 1, 2};
  batch.selection = {0, 0};
  batch.weight = {0.5f, 0.25f};
  batch.anchored = {0, 0};
  batch.alpha = 0.3f;
  std::vector<glm::vec3> moved(2);
  backend.applyNeighbourhoodUpdates(batch, moved);
  const glm::vec3 v0 = mesh.positions[0], v2 = mesh.positions[2], p(2, 0, 0);
  CHECK(glm::length(moved[0] - (v0 + 0.5f * (p - v0))) < 1e-6f);
  CHECK(glm::length(moved[1] - (v2 + 0.25f * (p - v2 + 0.3f * (v2 - v0)))) < 1e-6f);
  std::vector<glm::vec3> positions(mesh.positions.size());
  backend.getPositions(positions);
  CHECK(positions[0] == moved[0]);
  CHECK(positions[2] == moved[1]);
  CHECK(positions[1] == mesh.positions[1]);  // untouched
}

TEST_CASE("winners: closest vertex on the outer side, ties to the smaller index", "[fit][batch]") {
  // Four vertices on a line; the query point's normal points up (+y).
  const std::vector<glm::vec3> points = {{-1, 0, 0}, {1, 0, 0}, {0, -0.5f, 0}, {3, 0, 0}};
  const std::vector<glm::uvec3> noFaces;
  const Mesh mesh = test::tetrahedron();
  const MeshTopology topology(mesh.positions.size(), mesh.triangles);
  CpuBackend backend(2);
  backend.bind(topology, mesh.triangles, points);
  const std::vector<WinnerQuery> queries = {{{0, 0.1f, 0}, {0, 1, 0}}, {{0, 0.1f, 0}, {0, -1, 0}}};
  std::vector<std::int32_t> winners(2);
  backend.findWinners(queries, 0.2f, winners);
  // Vertex 2 is closest but below the plane by 0.6 > zeta; vertices 0 and 1 tie: 0 wins.
  CHECK(winners[0] == 0);
  // Seen from below, vertex 2 is on the outer side and closest.
  CHECK(winners[1] == 2);
}
