#pragma once
// `sdm fit --preview OUT.png`: before | after | error, side by side, in one PNG.
#include <filesystem>
#include <span>

#include <glm/vec3.hpp>

#include "pipeline/fit_job.h"

namespace sdm::cli {

/// Checks --preview before any work is done: it must name a .png (throws InputError).
void checkPreviewPath(const std::filesystem::path& png);

/// Draws the template as placed before the fit, the fit, and the fit coloured by each vertex's
/// distance to the target (viridis, with its colour bar), one three-quarter view each (z up when template
/// and target are both primitives, else y), the target as a faint ghost in the first two. `fittedWelded`: the fit's welded positions
/// (FitOutcome::positions). Writes the PNG atomically; throws InputError if it cannot.
void writeFitPreview(const PreparedFit& prepared, std::span<const glm::vec3> fittedWelded, const std::filesystem::path& png);

}  // namespace sdm::cli
