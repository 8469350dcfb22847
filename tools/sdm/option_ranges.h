#pragma once
// What every numeric option of the sdm commands accepts, in one place: `sdm CMD --help` prints
// these, README's table of option ranges lists them (tests/cli/option_docs_test.cpp compares the
// two), and each says why it ends where it does. The primitive parameters' own limits are in
// primitives/primitive_shapes.h.
#include <cstdint>
#include <limits>

#include "number_range.h"
#include "primitives/primitive_shapes.h"

namespace sdm::cli::ranges {

// ---- shared ----

/// Any 64-bit seed.
inline constexpr NumberRange kSeed{0, std::numeric_limits<std::uint64_t>::max(), true};

// ---- sdm fit ----

/// 0 is the automatic rule, which takes at most 4,096; a batch's neighbourhoods are held at once
/// (`sdm fit sphere:L6 assets/cow.off --method som --eta0 2 --batch 65536` peaked at 7.2 GB,
/// 98 MB with the automatic batch, on this project's 2-core Debian 12 machine).
inline constexpr NumberRange kBatch{0, 4096, true};
/// 0 is every core; more threads than cores only wait, and each costs a stack.
inline constexpr NumberRange kThreads{0, 1024, true};
/// eq. 19's floor is added to a density of mean 1: beyond 1000 the selection is uniform to 0.1 %.
inline constexpr NumberRange kBeta{0, 1000, false};
/// 0 keeps the target's vertices; each control point costs memory (its position, normal, face
/// and area) and a share of every learning pass.
inline constexpr NumberRange kTargetPoints{0, 20000000, true};
/// The primitive target sits inside the template (the paper's assumption 2): at most its size.
inline constexpr NumberRange kPrimitiveScale{0.01, 1, false};
/// Selections per pass in units of max(control points, vertices): the paper uses 1 to 10;
/// the product is also capped (core/tuning.h, kMaxSelectionsPerPass).
inline constexpr NumberRange kEta0{0.001, 1000, false};
/// Restarts after foldovers (the paper: 5 to 7); each is a whole learning pass.
inline constexpr NumberRange kEta1{0, 100, true};
/// Relaxation sweeps of the finish (0: automatic, 20); each is one pass over the mesh.
inline constexpr NumberRange kFinishSweeps{0, 100000, true};
/// Sweeps over which the pull fades, -1 automatic; within the sweeps' own range.
inline constexpr NumberRange kFinishPullSweeps{0, 100000, true, -1};
/// Area weight of the distortion energy (default 1); 0 keeps angles only.
inline constexpr NumberRange kFinishLambda{0, 1000, false};
/// Selections per vertex of the learning on the sphere, -1 automatic (4 with curvature density,
/// else none); the product is capped like eta0's.
inline constexpr NumberRange kFinishSphereEta{0, 1000, false, -1};
/// Passes of the coverage repair (default tuning::kCoverageRepairRounds); each is one pass over the target's samples.
inline constexpr NumberRange kFinishCoverageRounds{0, 1000, true};
/// Local refinements around faces left bad (default tuning::kRefinePasses).
inline constexpr NumberRange kFinishRefinePasses{0, 1000, true};
/// Attempts of the whole finish again (default tuning::kFinishRetries): each is a finish's time.
inline constexpr NumberRange kFinishRetries{0, 100, true};

// ---- sdm batch ----

/// Fits at once (0: one per core); each holds one fit's memory, so more than the cores only costs.
inline constexpr NumberRange kJobs{0, 1024, true};
/// Seconds a fit may run before its item fails (0: no limit); a day at most.
inline constexpr NumberRange kItemTimeout{0, 86400, false};
/// Shards of one batch: a Slurm array or an Indexed Job of at most this many tasks.
inline constexpr NumberRange kShardCount{1, 1000000, true};

// ---- sdm eval ----

/// Random samples per surface besides the vertices: 12 bytes each and a closest-point query.
inline constexpr NumberRange kSamples{0, 100000000, true};
/// Covered means within this fraction of the target's diagonal.
inline constexpr NumberRange kCoverage{0, 1, false};

// ---- sdm average ----

/// Principal modes written; the inputs cap it further at inputs - 1 (n centred shapes span at most
/// n - 1 directions), checked once they are listed. Each mode is a morph target of 12 bytes a vertex.
inline constexpr NumberRange kModes{0, 10000, true};

// ---- sdm render ----

/// Views: front, side, top, three-quarter, back, bottom.
inline constexpr NumberRange kViews{1, 6, true};
/// Pixels per view: below 16 nothing can be seen; the figure's pixel budget also caps views x size.
inline constexpr NumberRange kSize{16, 8192, true};
/// The error colour bar's top distance (0: the largest measured); any finite float distance.
inline constexpr NumberRange kErrorMax{0, std::numeric_limits<float>::max(), false};

// ---- sdm primitive (the same ranges as the spec's keys) ----

inline constexpr NumberRange kLevel{0, kMaxIcosphereLevel, true};
inline constexpr NumberRange kSegments{kMinSegments, kMaxSegments, true};
/// Box 1 to kMaxBoxResolution, humanoid and quadruped kMinImplicitResolution to kMaxImplicitResolution:
/// the spec checks the kind's own range.
inline constexpr NumberRange kResolution{1, kMaxBoxResolution > kMaxImplicitResolution ? kMaxBoxResolution : kMaxImplicitResolution,
                                         true};
inline constexpr NumberRange kLength{kMinPrimitiveLength, kMaxPrimitiveLength, false};

}  // namespace sdm::cli::ranges
