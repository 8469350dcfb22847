#pragma once
// The ghost (a target drawn faintly) blended over a drawn view, from two depth buffers: most
// where the ghost is in front of the mesh or over the background, faintly where the mesh hides
// it, not at all where the two coincide, so that a fit lying on its target is not speckled.
// Shared by every renderer: each draws the mesh and the ghost's depth its own way, then this.
#include <span>

#include "render/image.h"

namespace sdm {

/// `meshDepth` and `ghostDepth`: one depth per pixel (rows top first) along the view direction,
/// +infinity where nothing was drawn. `coincident`: the depth difference within which the two
/// count as the same surface.
void tintGhost(Image& image, std::span<const float> meshDepth, std::span<const float> ghostDepth, float coincident);

}  // namespace sdm
