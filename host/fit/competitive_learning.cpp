#include "fit/competitive_learning.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/stopwatch.h"
#include "core/tuning.h"
#include "fit/fit_kernels.h"
#include "geometry/ring_neighbourhood.h"

namespace sdm {
namespace {

// Vertices within R rings on a regular triangulation: 1 + 3R(R+1).
std::size_t expectedNeighbourhood(std::uint32_t rings) { return 1 + 3 * std::size_t(rings) * (rings + 1); }

bool labelVertex(const LearningContext& context, const glm::vec3& position, float zeta, float tau, std::uint32_t& hint) {
  const ControlPoints& control = context.target.controlPoints();
  const std::int32_t nearest = context.controlGrid.nearest(
      position,
      [&](std::uint32_t i) { return kernels::signedDistance(position, control.positions[i], control.normals[i]) >= -zeta; },
      tau);
  if (nearest < 0) return false;
  hint = control.faces[std::size_t(nearest)];
  return true;
}

struct GatherEntry {
  std::uint32_t vertex;
  std::uint32_t selection;
  float weight;
};

}  // namespace

void labelAll(const LearningContext& context, LearningState& state, float zeta, float tau) {
  tbb::parallel_for(std::size_t(0), state.positions.size(), [&](std::size_t v) {
    state.anchored[v] = labelVertex(context, state.positions[v], zeta, tau, state.hint[v]);
  });
}

PassStatistics runLearningPass(const LearningContext& context, LearningState& state, const LearningSchedule& schedule,
                               const LearningConfig& config, Random& random, ProgressSink& progress) {
  const auto started = std::chrono::steady_clock::now();
  const ControlPoints& control = context.target.controlPoints();
  const std::size_t vertexCount = state.positions.size();
  const std::size_t total = config.selections;
  const float zeta = config.winnerRule == WinnerRule::Euclidean ? std::numeric_limits<float>::infinity() : config.zeta;

  tbb::enumerable_thread_specific<RingNeighbourhood> searches([&] { return RingNeighbourhood(context.topology); });
  std::vector<WinnerQuery> queries;
  std::vector<std::int32_t> winners;
  std::vector<std::uint32_t> drawn;
  std::vector<std::vector<RingMember>> members;
  std::vector<GatherEntry> entries;
  NeighbourhoodBatch batch;
  batch.alpha = config.alpha;
  std::vector<glm::vec3> moved;
  std::vector<std::uint32_t> anchoredVertices;
  std::vector<glm::vec3> anchoredPositions;
  PassStatistics stats;

  for (std::size_t t = 0; t < total;) {
    const double u = double(t) / double(total);
    const double eps = schedule.eps(u), sigma = schedule.sigma(u);
    const std::uint32_t rings = ringCutoff(sigma);
    std::size_t size = config.batch;
    if (size == 0)
      size = std::clamp(std::size_t(tuning::kAutoBatchMeshShare * double(vertexCount) / double(expectedNeighbourhood(rings))),
                        tuning::kAutoBatchMin, tuning::kAutoBatchMax);
    size = std::min(size, total - t);

    // Steps 3-4: draw control points (feature points included) and find their winners.
    queries.resize(size);
    drawn.resize(size);
    for (std::size_t k = 0; k < size; ++k) {
      drawn[k] = context.sampler.draw(random);
      if (drawn[k] < control.size()) queries[k] = {control.positions[drawn[k]], control.normals[drawn[k]]};
      else queries[k] = {context.featurePoints[drawn[k] - control.size()], context.featureNormals[drawn[k] - control.size()]};
    }
    winners.resize(size);
    context.backend.findWinners(queries, zeta, winners);
    for (std::size_t k = 0; k < size; ++k)  // eq. 20: a feature point's winner is its vertex
      if (drawn[k] >= control.size()) winners[k] = std::int32_t(context.features[drawn[k] - control.size()].vertex);

    // Step 5: neighbourhoods (in parallel), gathered by vertex in selection order.
    if (members.size() < size) members.resize(size);
    tbb::parallel_for(std::size_t(0), size, [&](std::size_t k) {
      members[k].clear();
      if (winners[k] >= 0) searches.local().collect(std::uint32_t(winners[k]), rings, members[k]);
    });
    entries.clear();
    batch.targets.resize(size);
    batch.winners.resize(size);
    const double inverseSigma2 = 1.0 / (sigma * sigma);
    for (std::size_t k = 0; k < size; ++k) {
      batch.targets[k] = queries[k].point;
      batch.winners[k] = winners[k] >= 0 ? std::uint32_t(winners[k]) : 0u;
      if (winners[k] < 0) {
        ++stats.withoutWinner;
        continue;
      }
      for (const RingMember& m : members[k]) {
        const float g = float(eps * std::exp(-0.5 * double(m.ring) * double(m.ring) * inverseSigma2));
        if (g > 0.0f) entries.push_back({m.vertex, std::uint32_t(k), g});
      }
    }
    tbb::parallel_sort(entries.begin(), entries.end(), [](const GatherEntry& a, const GatherEntry& b) {
      return a.vertex < b.vertex || (a.vertex == b.vertex && a.selection < b.selection);
    });
    batch.vertices.clear();
    batch.start.clear();
    batch.selection.resize(entries.size());
    batch.weight.resize(entries.size());
    batch.anchored.clear();
    for (std::size_t e = 0; e < entries.size(); ++e) {
      if (e == 0 || entries[e].vertex != entries[e - 1].vertex) {
        batch.vertices.push_back(entries[e].vertex);
        batch.start.push_back(std::uint32_t(e));
        batch.anchored.push_back(config.labels ? state.anchored[entries[e].vertex] : 0);
      }
      batch.selection[e] = entries[e].selection;
      batch.weight[e] = entries[e].weight;
    }
    batch.start.push_back(std::uint32_t(entries.size()));
    moved.resize(batch.vertices.size());
    context.backend.applyNeighbourhoodUpdates(batch, moved);

    // Anchored vertices move along the target (Psi, part B.4); then step 6: relabel.
    tbb::parallel_for(std::size_t(0), batch.vertices.size(), [&](std::size_t i) {
      const std::uint32_t v = batch.vertices[i];
      if (batch.anchored[i]) {
        const TargetPoint onTarget = context.target.project(moved[i], state.hint[v]);
        state.positions[v] = onTarget.point;
        state.hint[v] = onTarget.face;
      } else {
        state.positions[v] = moved[i];
      }
    });
    anchoredVertices.clear();
    anchoredPositions.clear();
    for (std::size_t i = 0; i < batch.vertices.size(); ++i)
      if (batch.anchored[i]) anchoredVertices.push_back(batch.vertices[i]), anchoredPositions.push_back(state.positions[batch.vertices[i]]);
    context.backend.setPositions(anchoredVertices, anchoredPositions);
    if (config.labels) {
      // An anchored vertex stays on the target, within tau of a control point: it stays anchored.
      tbb::parallel_for(std::size_t(0), batch.vertices.size(), [&](std::size_t i) {
        const std::uint32_t v = batch.vertices[i];
        if (!batch.anchored[i]) state.anchored[v] = labelVertex(context, state.positions[v], config.zeta, config.tau, state.hint[v]);
      });
    }

    stats.vertexMoves += batch.vertices.size();
    stats.selections += size;
    ++stats.batches;
    t += size;
    if (stats.batches % 64 == 0) {
      const double seconds = secondsSince(started);
      progress.step("learning", double(t) / double(total), double(t) / std::max(seconds, 1e-9), "selections");
    }
  }
  stats.anchored = std::size_t(std::count(state.anchored.begin(), state.anchored.end(), std::uint8_t(1)));
  stats.seconds = secondsSince(started);
  return stats;
}

}  // namespace sdm
