#include "vulkan/vulkan_backend.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "geometry/mesh_topology.h"

namespace sdm {
namespace {

using Clock = std::chrono::steady_clock;
using engine::Hazard;

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "positions are uploaded as packed floats");
static_assert(sizeof(WinnerQuery) == 6 * sizeof(float), "queries are uploaded as point xyz, normal xyz");

constexpr std::int32_t kUnfinished = -2;  // winner_search.comp's UNFINISHED
constexpr std::uint32_t kSearchStateWords = 8;

std::span<const float> floats(std::span<const glm::vec3> v) { return {reinterpret_cast<const float*>(v.data()), 3 * v.size()}; }

bool sameBits(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::uint32_t passesFor(std::uint32_t longest, std::uint32_t chunk) {
  return std::max<std::uint32_t>(1, longest / chunk + (longest % chunk != 0));
}

}  // namespace

VulkanBackend::VulkanBackend(const VulkanBackendOptions& options)
    : device_(options.device),
      kernels_(device_, options.tuning),
      grid_(device_, kernels_),
      sequence_(device_),
      positions_(device_, "positions"),
      triangles_(device_, "triangles"),
      vertexFaceStart_(device_, "vertex face starts"),
      vertexFaces_(device_, "vertex faces"),
      queries_(device_, "winner queries"),
      winners_(device_, "winners"),
      searchState_(device_, "winner search state"),
      targets_(device_, "batch targets"),
      selectionWinners_(device_, "batch winners"),
      touched_(device_, "batch touched vertices"),
      entryStart_(device_, "batch entry starts"),
      selection_(device_, "batch selections"),
      weight_(device_, "batch weights"),
      anchored_(device_, "batch anchored flags"),
      accumulators_(device_, "batch accumulators"),
      moved_(device_, "batch moved positions"),
      changedIndices_(device_, "changed vertices"),
      changedValues_(device_, "changed positions"),
      pointStart_(device_, "correspondence starts"),
      points_(device_, "correspondence points"),
      faceSums_(device_, "face error sums"),
      candidateVertex_(device_, "candidate vertices"),
      candidatePositions_(device_, "candidate positions"),
      energies_(device_, "candidate energies"),
      winnerSearch_(device_, kernels_.winnerSearch),
      update_(device_, kernels_.neighbourhoodUpdate),
      scatterMoved_(device_, kernels_.scatterPositions),
      scatterChanged_(device_, kernels_.scatterPositions),
      faceError_(device_, kernels_.faceError),
      candidateEnergy_(device_, kernels_.candidateEnergy) {}

std::string VulkanBackend::device() const {
  const engine::DeviceInfo& info = device_.info();
  return info.name + " (" + engine::deviceTypeName(info.type) + ", " + info.driverName + ")";
}

void VulkanBackend::bind(const MeshTopology& topology, std::span<const glm::uvec3> triangles,
                         std::span<const glm::vec3> positions) {
  const auto started = Clock::now();
  if (positions.empty()) throw std::invalid_argument("VulkanBackend::bind: the template has no vertices");
  topology_ = &topology;
  vertexCount_ = std::uint32_t(positions.size());
  faceCount_ = std::uint32_t(triangles.size());
  std::vector<std::uint32_t> faceStart(vertexCount_ + 1, 0), faces;
  for (std::uint32_t v = 0; v < vertexCount_; ++v) {
    const auto around = topology.faces(v);
    faces.insert(faces.end(), around.begin(), around.end());
    faceStart[v + 1] = std::uint32_t(faces.size());
  }
  positions_.reserve(3 * std::size_t(vertexCount_));
  triangles_.reserve(3 * std::size_t(faceCount_));
  vertexFaceStart_.reserve(faceStart.size());
  vertexFaces_.reserve(faces.size());
  grid_.reserve(vertexCount_);

  mirror_.assign(positions.begin(), positions.end());
  changedSlot_.assign(vertexCount_, -1);
  changedVertices_.clear();
  changedPositions_.clear();
  fullUploadPending_ = true;
  scatterCount_ = 0;
  gridStale_ = true;
  correspondencesValid_ = false;

  sequence_.begin();
  recordPositionUploads();
  sequence_.upload(triangles_, std::span<const std::uint32_t>(&triangles.data()->x, 3 * triangles.size()));
  sequence_.upload(vertexFaceStart_, std::span<const std::uint32_t>(faceStart));
  sequence_.upload(vertexFaces_, std::span<const std::uint32_t>(faces));
  submit("positions", started);
}

void VulkanBackend::noteMoved(std::uint32_t vertex, const glm::vec3& position) {
  if (gridStale_ || gridPositions_.empty()) return;  // rebuilt before the next search anyway
  gridSlack_ = std::max(gridSlack_, glm::length(position - gridPositions_[vertex]));
}

bool VulkanBackend::gridNeedsRebuild() const {
  // A slack of k cells makes each query visit about k more shells of cells; a rebuild costs a
  // pass over every vertex. On sphere:L6 -> bunny00 (lavapipe, 2 cores) grid + search took
  // 5.4 s at k = 0.5, 2.6 s at 4, 2.5 s at 8 and 5.4 s at 16. The winners are exact whatever k.
  constexpr float kSlackCells = 4.0f;
  return gridStale_ || !(gridSlack_ <= kSlackCells * lastLayout_.cellSize);
}

void VulkanBackend::markChanged(std::uint32_t vertex, const glm::vec3& position) {
  mirror_[vertex] = position;
  noteMoved(vertex, position);
  if (fullUploadPending_) return;  // the full upload sends the mirror
  std::int32_t& slot = changedSlot_[vertex];
  if (slot < 0) {
    slot = std::int32_t(changedVertices_.size());
    changedVertices_.push_back(vertex);
    changedPositions_.push_back(position);
  } else {
    changedPositions_[std::size_t(slot)] = position;  // the later value wins, as on the CPU
  }
}

void VulkanBackend::setPositions(std::span<const glm::vec3> positions) {
  if (positions.size() != vertexCount_) throw std::invalid_argument("VulkanBackend::setPositions: wrong vertex count");
  for (std::uint32_t v = 0; v < vertexCount_; ++v)
    if (!sameBits(mirror_[v], positions[v])) markChanged(v, positions[v]);
  // Past a quarter of the mesh, one contiguous upload is cheaper than scattered pairs.
  if (!fullUploadPending_ && changedVertices_.size() > vertexCount_ / 4) fullUploadPending_ = true;
}

void VulkanBackend::setPositions(std::span<const std::uint32_t> vertices, std::span<const glm::vec3> positions) {
  for (std::size_t i = 0; i < vertices.size(); ++i) markChanged(vertices[i], positions[i]);
}

void VulkanBackend::recordPositionUploads() {
  if (fullUploadPending_) {
    sequence_.upload(positions_, floats(mirror_));
    stats_.positionBytesUploaded += mirror_.size() * sizeof(glm::vec3);
    gridStale_ = true;
  } else if (!changedVertices_.empty()) {
    changedIndices_.reserve(changedVertices_.size());
    changedValues_.reserve(3 * changedVertices_.size());
    sequence_.upload(changedIndices_, std::span<const std::uint32_t>(changedVertices_));
    sequence_.upload(changedValues_, floats(changedPositions_));
    stats_.positionBytesUploaded += changedVertices_.size() * (sizeof(std::uint32_t) + sizeof(glm::vec3));
    scatterCount_ = std::uint32_t(changedVertices_.size());
  }
  for (std::uint32_t v : changedVertices_) changedSlot_[v] = -1;
  changedVertices_.clear();
  changedPositions_.clear();
  fullUploadPending_ = false;
}

void VulkanBackend::recordPositionScatter() {
  if (scatterCount_ == 0) return;
  sequence_.startTimer("positions");
  // The mask binding is unused with masked = 0; any buffer of the right kind will do.
  scatterChanged_.bind({&changedIndices_.buffer(), &changedValues_.buffer(), &changedIndices_.buffer(), &positions_.buffer()});
  sequence_.dispatch(scatterChanged_, ScatterPositionsPush{scatterCount_, 0}, scatterCount_);
  sequence_.barrier(Hazard::ComputeWriteComputeRead);  // the kernels after this read the new positions
  sequence_.stopTimer();
  scatterCount_ = 0;
}

void VulkanBackend::recordGridRebuildIfStale() {
  if (!gridNeedsRebuild()) return;
  sequence_.startTimer("grid");
  grid_.recordRebuild(sequence_, positions_.buffer());
  sequence_.barrier(Hazard::ComputeWriteComputeRead);  // the winner search reads the grid
  sequence_.stopTimer();
  grid_.recordLayoutDownload(sequence_);
  gridPositions_ = mirror_;  // what the positions buffer holds once this sequence's uploads are in
  gridSlack_ = 0.0f;
  gridStale_ = false;
  gridRebuilt_ = true;
  ++stats_.gridRebuilds;
}

void VulkanBackend::getPositions(std::span<glm::vec3> positions) {
  const auto started = Clock::now();
  sequence_.begin();
  recordPositionUploads();
  recordPositionScatter();
  sequence_.download(positions_.buffer(), positions_.bytes(3 * std::size_t(vertexCount_)));
  submit("positions", started);
  sequence_.read(positions_.buffer(), positions.data(), positions_.bytes(3 * std::size_t(vertexCount_)));
}

void VulkanBackend::findWinners(std::span<const WinnerQuery> queries, float zeta, std::span<std::int32_t> winners) {
  const auto started = Clock::now();
  if (queries.empty()) return;
  if (vertexCount_ == 0) throw std::logic_error("VulkanBackend::findWinners before bind");
  const std::uint32_t count = std::uint32_t(queries.size());
  queries_.reserve(6 * std::size_t(count));
  winners_.reserve(count);
  searchState_.reserve(kSearchStateWords * std::size_t(count));
  if (grid_.applyGrowth()) gridStale_ = true;

  sequence_.begin();
  recordPositionUploads();
  sequence_.upload(queries_.buffer(), queries.data(), queries.size_bytes());
  if (gridNeedsRebuild()) grid_.recordPreparation(sequence_);
  recordPositionScatter();
  gridRebuilt_ = false;
  recordGridRebuildIfStale();
  // A margin for the rounding of the host's displacement (a larger slack only prunes less).
  const float slack = gridSlack_ > 0.0f ? gridSlack_ * 1.001f + 1e-6f * lastLayout_.cellSize : 0.0f;
  winnerSearch_.bind({&positions_.buffer(), &queries_.buffer(), &grid_.layoutBuffer(), &grid_.cellStart(),
                      &grid_.cellPoints(), &winners_.buffer(), &searchState_.buffer()});
  sequence_.startTimer("winners");
  sequence_.dispatch(winnerSearch_, WinnerSearchPush{count, zeta, 0, slack}, count);
  sequence_.stopTimer();
  sequence_.download(winners_.buffer(), winners_.bytes(count));
  submit("winners", started);
  sequence_.read(winners_, winners.first(count));
  if (gridRebuilt_) lastLayout_ = grid_.readLayout(sequence_);

  // Queries that ran out of loop budget (far from every accepted vertex) continue where they
  // stopped, from the state they saved; the others are left alone.
  while (std::find(winners.begin(), winners.begin() + count, kUnfinished) != winners.begin() + count) {
    const auto resumed = Clock::now();
    sequence_.begin();
    sequence_.startTimer("winners");
    sequence_.dispatch(winnerSearch_, WinnerSearchPush{count, zeta, 1, slack}, count);
    sequence_.stopTimer();
    sequence_.download(winners_.buffer(), winners_.bytes(count));
    submit("winners", resumed);
    sequence_.read(winners_, winners.first(count));
    ++stats_.winnerResumePasses;
  }
}

void VulkanBackend::applyNeighbourhoodUpdates(const NeighbourhoodBatch& batch, std::span<glm::vec3> moved) {
  const auto started = Clock::now();
  const std::uint32_t touched = std::uint32_t(batch.vertices.size());
  if (touched == 0) return;
  std::uint32_t longest = 0;
  for (std::uint32_t i = 0; i < touched; ++i) longest = std::max(longest, batch.start[i + 1] - batch.start[i]);
  const std::uint32_t chunk = kernels_.tuning.chunk, passes = passesFor(longest, chunk);
  const std::vector<std::uint32_t> anchored(batch.anchored.begin(), batch.anchored.end());

  targets_.reserve(3 * batch.targets.size());
  selectionWinners_.reserve(batch.winners.size());
  touched_.reserve(touched);
  entryStart_.reserve(batch.start.size());
  selection_.reserve(batch.selection.size());
  weight_.reserve(batch.weight.size());
  anchored_.reserve(touched);
  accumulators_.reserve(passes > 1 ? 8 * std::size_t(touched) : 1);
  moved_.reserve(3 * std::size_t(touched));

  sequence_.begin();
  recordPositionUploads();
  sequence_.upload(targets_, floats(batch.targets));
  sequence_.upload(selectionWinners_, std::span<const std::uint32_t>(batch.winners));
  sequence_.upload(touched_, std::span<const std::uint32_t>(batch.vertices));
  sequence_.upload(entryStart_, std::span<const std::uint32_t>(batch.start));
  sequence_.upload(selection_, std::span<const std::uint32_t>(batch.selection));
  sequence_.upload(weight_, std::span<const float>(batch.weight));
  sequence_.upload(anchored_, std::span<const std::uint32_t>(anchored));
  recordPositionScatter();

  update_.bind({&positions_.buffer(), &targets_.buffer(), &selectionWinners_.buffer(), &touched_.buffer(),
                &entryStart_.buffer(), &selection_.buffer(), &weight_.buffer(), &anchored_.buffer(),
                &accumulators_.buffer(), &moved_.buffer()});
  scatterMoved_.bind({&touched_.buffer(), &moved_.buffer(), &anchored_.buffer(), &positions_.buffer()});
  sequence_.startTimer("updates");
  recordPasses(update_, passes, touched, [&](std::uint32_t pass) {
    return NeighbourhoodUpdatePush{touched, batch.alpha, pass * chunk, pass == 0, pass + 1 == passes};
  });
  // The scatter reads `moved` (written above) and overwrites positions the update read.
  sequence_.barrier(Hazard::ComputeWriteComputeRead);
  sequence_.dispatch(scatterMoved_, ScatterPositionsPush{touched, 1}, touched);
  sequence_.stopTimer();
  sequence_.download(moved_.buffer(), moved_.bytes(3 * std::size_t(touched)));
  submit("updates", started);
  sequence_.read(moved_.buffer(), moved.data(), moved_.bytes(3 * std::size_t(touched)));

  for (std::uint32_t i = 0; i < touched; ++i)
    if (!batch.anchored[i]) mirror_[batch.vertices[i]] = moved[i], noteMoved(batch.vertices[i], moved[i]);
}

void VulkanBackend::uploadCorrespondences(const FaceCorrespondences& c) {
  // energySweep passes the same correspondences to every colour class: send them once.
  const bool grown = pointStart_.reserve(c.start.size()) | points_.reserve(3 * std::max<std::size_t>(c.points.size(), 1));
  const bool same = correspondencesValid_ && !grown && c.start == uploadedPointStart_ &&
                    c.points.size() == uploadedPoints_.size() &&
                    std::memcmp(c.points.data(), uploadedPoints_.data(), c.points.size() * sizeof(glm::vec3)) == 0;
  if (same) return;
  sequence_.upload(pointStart_, std::span<const std::uint32_t>(c.start));
  sequence_.upload(points_, floats(c.points));
  uploadedPointStart_ = c.start;
  uploadedPoints_ = c.points;
  correspondencesValid_ = true;
  ++stats_.correspondenceUploads;
}

void VulkanBackend::faceErrors(const FaceCorrespondences& correspondences, std::span<float> sumSquared) {
  const auto started = Clock::now();
  if (faceCount_ == 0) return;
  if (correspondences.start.size() != std::size_t(faceCount_) + 1)
    throw std::invalid_argument("VulkanBackend::faceErrors: correspondences for another mesh");
  std::uint32_t longest = 0;
  for (std::uint32_t f = 0; f < faceCount_; ++f)
    longest = std::max(longest, correspondences.start[f + 1] - correspondences.start[f]);
  const std::uint32_t chunk = kernels_.tuning.chunk, passes = passesFor(longest, chunk);
  faceSums_.reserve(faceCount_);

  sequence_.begin();
  recordPositionUploads();
  uploadCorrespondences(correspondences);
  recordPositionScatter();
  faceError_.bind({&positions_.buffer(), &triangles_.buffer(), &pointStart_.buffer(), &points_.buffer(), &faceSums_.buffer()});
  sequence_.startTimer("face_errors");
  recordPasses(faceError_, passes, faceCount_,
               [&](std::uint32_t pass) { return FaceErrorPush{faceCount_, pass * chunk, pass == 0}; });
  sequence_.stopTimer();
  sequence_.download(faceSums_.buffer(), faceSums_.bytes(faceCount_));
  submit("face_errors", started);
  sequence_.read(faceSums_, sumSquared.first(faceCount_));
}

void VulkanBackend::candidateEnergies(const FaceCorrespondences& correspondences, const EnergyCandidates& candidates,
                                      std::span<float> energies) {
  const auto started = Clock::now();
  const std::uint32_t count = std::uint32_t(candidates.positions.size());
  if (count == 0) return;
  if (correspondences.start.size() != std::size_t(faceCount_) + 1)
    throw std::invalid_argument("VulkanBackend::candidateEnergies: correspondences for another mesh");
  std::vector<std::uint32_t> owner(count);
  std::uint32_t longest = 0;
  for (std::size_t i = 0; i < candidates.vertices.size(); ++i) {
    const std::uint32_t v = candidates.vertices[i];
    for (std::uint32_t c = candidates.start[i]; c < candidates.start[i + 1]; ++c) owner[c] = v;
    const auto faces = topology_->faces(v);
    // A pass walks all the vertex's faces besides its CHUNK points: keep that walk short too.
    if (faces.size() > 16384)
      throw std::invalid_argument("VulkanBackend::candidateEnergies: vertex " + std::to_string(v) + " has " +
                                  std::to_string(faces.size()) + " faces, more than the kernel walks in one pass (16384)");
    std::uint32_t work = 0;
    for (std::uint32_t f : faces) work += correspondences.start[f + 1] - correspondences.start[f];
    longest = std::max(longest, work);
  }
  const std::uint32_t chunk = kernels_.tuning.chunk, passes = passesFor(longest, chunk);
  candidateVertex_.reserve(count);
  candidatePositions_.reserve(3 * std::size_t(count));
  energies_.reserve(count);

  sequence_.begin();
  recordPositionUploads();
  uploadCorrespondences(correspondences);
  sequence_.upload(candidateVertex_, std::span<const std::uint32_t>(owner));
  sequence_.upload(candidatePositions_, floats(candidates.positions));
  recordPositionScatter();
  candidateEnergy_.bind({&positions_.buffer(), &triangles_.buffer(), &vertexFaceStart_.buffer(), &vertexFaces_.buffer(),
                         &pointStart_.buffer(), &points_.buffer(), &candidateVertex_.buffer(),
                         &candidatePositions_.buffer(), &energies_.buffer()});
  sequence_.startTimer("energies");
  recordPasses(candidateEnergy_, passes, count,
               [&](std::uint32_t pass) { return CandidateEnergyPush{count, pass * chunk, pass == 0}; });
  sequence_.stopTimer();
  sequence_.download(energies_.buffer(), energies_.bytes(count));
  submit("energies", started);
  sequence_.read(energies_, energies.first(count));
}

VulkanBackend::GridSnapshot VulkanBackend::readGrid() {
  const auto started = Clock::now();
  if (vertexCount_ == 0) throw std::logic_error("VulkanBackend::readGrid before bind");
  if (grid_.applyGrowth()) gridStale_ = true;
  if (gridSlack_ > 0.0f) gridStale_ = true;  // the snapshot is the grid of the current positions
  sequence_.begin();
  recordPositionUploads();
  if (gridNeedsRebuild()) grid_.recordPreparation(sequence_);
  recordPositionScatter();
  gridRebuilt_ = false;
  recordGridRebuildIfStale();
  if (!gridRebuilt_) grid_.recordLayoutDownload(sequence_);
  sequence_.download(const_cast<engine::DeviceBuffer&>(grid_.cellStart()), grid_.cellStart().bytes());
  sequence_.download(const_cast<engine::DeviceBuffer&>(grid_.cellPoints()), std::size_t(vertexCount_) * 4);
  submit("grid", started);
  GridSnapshot snapshot;
  snapshot.layout = grid_.readLayout(sequence_);
  if (gridRebuilt_) lastLayout_ = snapshot.layout;
  snapshot.cellStart.resize(std::size_t(snapshot.layout.cellCount) + 1);
  snapshot.cellPoints.resize(vertexCount_);
  sequence_.read(grid_.cellStart(), snapshot.cellStart.data(), snapshot.cellStart.size() * 4);
  sequence_.read(grid_.cellPoints(), snapshot.cellPoints.data(), snapshot.cellPoints.size() * 4);
  return snapshot;
}

void VulkanBackend::submit(const char* job, Clock::time_point started) {
  sequence_.submitAndWait();
  ++stats_.submits;
  if (sequence_.timersSupported()) {
    for (const auto& [label, ms] : sequence_.timerMilliseconds()) milliseconds_[label] += ms;
  } else {
    milliseconds_[job] += std::chrono::duration<double, std::milli>(Clock::now() - started).count();
  }
}

std::vector<std::pair<std::string, double>> VulkanBackend::timings() const {
  return {milliseconds_.begin(), milliseconds_.end()};
}

}  // namespace sdm
