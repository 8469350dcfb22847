// sdm-bench-backends: the CPU and the Vulkan backend on the same inputs, as markdown tables.
//
//   sdm-bench-backends [--levels 4,5,6,7] [--fit-levels 4,5] [--target MESH] [--device N|NAME]
//
// For each sphere template level (2,562 / 10,242 / 40,962 / 163,842 vertices), placed around the
// target the way `sdm fit` places it: the throughput of each backend job on inputs like a fit's
// (winner queries drawn from the target's control points, a batch of overlapping ring
// neighbourhoods, the target's correspondences), then whole fits with the same seed on both
// backends, with their quality figures. Times are wall clock on the host, medians of repeats.
#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/progress.h"
#include "core/random.h"
#include "eval/quality.h"
#include "fit/cpu_backend.h"
#include "fit/energy_minimization.h"
#include "fit/fitter.h"
#include "geometry/mesh_topology.h"
#include "geometry/ring_neighbourhood.h"
#include "pipeline/fit_job.h"
#include "vulkan/vulkan_backend.h"

using namespace sdm;

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsOf(const std::function<void()>& work, int repeats) {
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto started = Clock::now();
    work();
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - started).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

struct KernelRow {
  std::size_t vertices = 0;
  std::string backend;
  double winnersMs = 0, winnersAfterMoveMs = 0, updatesMs = 0, faceErrorsMs = 0, energiesMs = 0;
  std::size_t queries = 0, touched = 0, faces = 0, candidates = 0;
};

struct FitRow {
  std::size_t vertices = 0;
  std::string backend;
  double seconds = 0, learning = 0, finish = 0;
  QualityReport quality;
};

std::unique_ptr<FitBackend> makeNamed(const std::string& name, const std::string& device, int threads) {
  if (name == "cpu") return std::make_unique<CpuBackend>(threads);
  VulkanBackendOptions options;
  options.device.device = device;
  return std::make_unique<VulkanBackend>(options);
}

// A learning-like batch: `count` selections at random vertices, their rings up to `rings`.
NeighbourhoodBatch ringBatch(const MeshTopology& topology, std::span<const glm::vec3> positions,
                             std::span<const glm::vec3> targets, std::size_t count, std::uint32_t rings, Random& random) {
  RingNeighbourhood search(topology);
  std::vector<std::vector<std::pair<std::uint32_t, float>>> reached(positions.size());
  NeighbourhoodBatch batch;
  std::vector<RingMember> members;
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::uint32_t winner = std::uint32_t(random.below(positions.size()));
    batch.winners.push_back(winner);
    batch.targets.push_back(targets[random.below(targets.size())]);
    search.collect(winner, rings, members);
    for (const RingMember& m : members) reached[m.vertex].push_back({k, float(0.3 * std::exp(-0.5 * m.ring * m.ring / 4.0))});
  }
  for (std::uint32_t v = 0; v < positions.size(); ++v) {
    if (reached[v].empty()) continue;
    batch.vertices.push_back(v);
    batch.start.push_back(std::uint32_t(batch.selection.size()));
    batch.anchored.push_back(0);
    for (const auto& [k, g] : reached[v]) batch.selection.push_back(k), batch.weight.push_back(g);
  }
  batch.start.push_back(std::uint32_t(batch.selection.size()));
  return batch;
}

KernelRow benchKernels(FitBackend& backend, const PreparedFit& prepared, int repeats) {
  const FitProblem& problem = prepared.problem;
  const ControlPoints& control = prepared.target->controlPoints();
  const MeshTopology topology(problem.start.size(), problem.triangles);
  KernelRow row;
  row.vertices = problem.start.size();
  row.backend = backend.name();
  backend.bind(topology, problem.triangles, problem.start);

  Random random(1);
  std::vector<WinnerQuery> queries(4096);
  for (WinnerQuery& q : queries) {
    const std::size_t i = std::size_t(random.below(control.size()));
    q = {control.positions[i], control.normals[i]};
  }
  std::vector<std::int32_t> winners(queries.size());
  const float zeta = prepared.target->meanEdgeLength();
  backend.findWinners(queries, zeta, winners);  // warm up: pipelines, first grid
  row.queries = queries.size();
  row.winnersMs = millisecondsOf([&] { backend.findWinners(queries, zeta, winners); }, repeats);
  // After a move, as in the learning: every batch re-grids the moved vertices.
  std::vector<glm::vec3> nudged = problem.start;
  bool flip = false;
  row.winnersAfterMoveMs = millisecondsOf([&] {
    flip = !flip;
    backend.setPositions(std::vector<std::uint32_t>{0}, std::vector<glm::vec3>{flip ? 1.0001f * nudged[0] : nudged[0]});
    backend.findWinners(queries, zeta, winners);
  }, repeats);

  const std::uint32_t rings = std::max<std::uint32_t>(1, ringCutoff(3.0 * std::sqrt(double(row.vertices) / 2562.0)) / 3);
  const std::size_t selections = std::clamp<std::size_t>(row.vertices / (2 * (1 + 3 * rings * (rings + 1))), 8, 4096);
  const NeighbourhoodBatch batch = ringBatch(topology, problem.start, control.positions, selections, rings, random);
  std::vector<glm::vec3> moved(batch.vertices.size());
  row.touched = batch.vertices.size();
  backend.applyNeighbourhoodUpdates(batch, moved);
  row.updatesMs = millisecondsOf([&] { backend.applyNeighbourhoodUpdates(batch, moved); }, repeats);
  backend.setPositions(problem.start);

  const float reach = 4.0f * prepared.target->meanControlSpacing() + 0.02f * prepared.target->diagonal();
  const FaceCorrespondences correspondences = correspondFaces(problem.start, problem.triangles, control.positions, reach);
  std::vector<float> sums(problem.triangles.size());
  row.faces = sums.size();
  backend.faceErrors(correspondences, sums);
  row.faceErrorsMs = millisecondsOf([&] { backend.faceErrors(correspondences, sums); }, repeats);

  EnergyCandidates candidates;
  candidates.start.push_back(0);
  for (std::uint32_t v = 0; v < problem.start.size(); v += 4) {
    candidates.vertices.push_back(v);
    candidates.positions.push_back(problem.start[v]);
    for (std::uint32_t f : topology.faces(v))
      for (std::uint32_t p = correspondences.start[f]; p < correspondences.start[f + 1]; ++p)
        candidates.positions.push_back(problem.start[v] + 0.01f * (correspondences.points[p] - problem.start[v]));
    candidates.start.push_back(std::uint32_t(candidates.positions.size()));
  }
  std::vector<float> energies(candidates.positions.size());
  row.candidates = energies.size();
  backend.candidateEnergies(correspondences, candidates, energies);
  row.energiesMs = millisecondsOf([&] { backend.candidateEnergies(correspondences, candidates, energies); }, repeats);
  return row;
}

FitRow benchFit(FitBackend& backend, const PreparedFit& prepared, const FitOptions& options) {
  SilentProgress progress;
  const auto started = Clock::now();
  const FitOutcome outcome = runFit(prepared.problem, options, backend, progress);
  FitRow row;
  row.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  row.vertices = prepared.problem.start.size();
  row.backend = backend.name();
  row.learning = outcome.report["phases"].value("learning", 0.0);
  row.finish = outcome.report["phases"].value("finish", 0.0);
  QualityOptions quality;
  quality.seed = options.seed;
  row.quality = evaluateQuality(outcome.positions, prepared.problem.triangles, *prepared.target, quality, prepared.problem.rest);
  return row;
}

std::string rate(double count, double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", count / (ms * 1e-3));
  return text;
}

// "4,5,6" -> {4, 5, 6}; "" -> none. (CLI11 reads an empty list as one level 0.)
std::vector<int> parseLevels(const std::string& text) {
  std::vector<int> levels;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    if (end > begin) levels.push_back(std::stoi(text.substr(begin, end - begin)));
    begin = end + 1;
  }
  return levels;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sdm-bench-backends: CPU and Vulkan backends side by side (markdown tables)"};
  std::string levelsText = "4,5,6,7", fitLevelsText = "4,5";
  std::string target = std::string(SDM_REPOSITORY_DIR) + "/.cache/cgal/meshes/bunny00.off";
  std::string device;
  int repeats = 5, threads = 0;
  std::uint64_t seed = 1;
  app.add_option("--levels", levelsText, "Sphere template levels for the kernel table (4: 2,562 vertices ... 7: 163,842; none: '')");
  app.add_option("--fit-levels", fitLevelsText, "Levels for whole fits (none: --fit-levels '')");
  app.add_option("--target", target, "Target mesh");
  app.add_option("--device", device, "Vulkan device: index or part of its name");
  app.add_option("--repeats", repeats, "Repeats per kernel measurement (the median is shown)");
  app.add_option("--threads", threads, "CPU backend threads (default: all cores)");
  app.add_option("--seed", seed, "Seed of the fits");
  CLI11_PARSE(app, argc, argv);
  const std::vector<int> levels = parseLevels(levelsText), fitLevels = parseLevels(fitLevelsText);
  if (threads <= 0) threads = int(std::thread::hardware_concurrency());
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, std::size_t(threads));

  std::string deviceName;
  {
    VulkanBackendOptions options;
    options.device.device = device;
    deviceName = VulkanBackend(options).device();
  }
  // The default target named as the repository has it, not by this machine's checkout path.
  const std::string repository = std::string(SDM_REPOSITORY_DIR) + "/";
  const std::string shownTarget = target.rfind(repository, 0) == 0 ? target.substr(repository.size()) : target;
  std::printf("target %s; cpu backend: %d threads; vulkan backend: %s\n\n", shownTarget.c_str(), threads, deviceName.c_str());

  if (!levels.empty()) {
    std::printf("| template vertices | backend | winners, 4096 queries (ms) | queries/s | same after a move, with grid rebuild (ms) "
                "| update batch (ms) | touched vertices | face errors (ms) | faces | energies (ms) | candidates |\n");
    std::printf("| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  }
  for (int level : levels) {
    FitRequest request;
    request.templateInput = "sphere:L" + std::to_string(level);
    request.targetInput = target;
    const PreparedFit prepared = prepareFit(request);
    for (const char* name : {"cpu", "vulkan"}) {
      const auto backend = makeNamed(name, device, threads);
      const KernelRow r = benchKernels(*backend, prepared, repeats);
      std::printf("| %zu | %s | %.2f | %s | %.2f | %.2f | %zu | %.2f | %zu | %.2f | %zu |\n", r.vertices, name, r.winnersMs,
                  rate(double(r.queries), r.winnersMs).c_str(), r.winnersAfterMoveMs, r.updatesMs, r.touched,
                  r.faceErrorsMs, r.faces, r.energiesMs, r.candidates);
      std::fflush(stdout);
    }
  }
  if (fitLevels.empty()) return 0;

  std::printf("\n| template vertices | backend | whole fit (s) | learning (s) | finish (s) | vulkan / cpu | flipped faces "
              "| self-intersecting pairs | coverage (%%) | distance p95 (%% of diagonal) | distance max (%%) |\n");
  std::printf("| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (int level : fitLevels) {
    FitRequest request;
    request.templateInput = "sphere:L" + std::to_string(level);
    request.targetInput = target;
    request.options.seed = seed;
    const PreparedFit prepared = prepareFit(request);
    double cpuSeconds = 0.0;
    for (const char* name : {"cpu", "vulkan"}) {
      const auto backend = makeNamed(name, device, threads);
      const FitRow r = benchFit(*backend, prepared, request.options);
      if (std::string(name) == "cpu") cpuSeconds = r.seconds;
      const double diagonal = std::max(r.quality.targetDiagonal, 1e-30);
      std::printf("| %zu | %s | %.2f | %.2f | %.2f | %.2f | %zu | %zu | %.2f | %.3f | %.3f |\n", r.vertices, name, r.seconds,
                  r.learning, r.finish, r.seconds / cpuSeconds, r.quality.flippedFaces, r.quality.selfIntersectingPairs,
                  100.0 * r.quality.coverage, 100.0 * r.quality.outputToTarget.p95 / diagonal,
                  100.0 * r.quality.outputToTarget.max / diagonal);
      std::fflush(stdout);
    }
  }
  return 0;
}
