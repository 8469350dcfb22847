#pragma once
// A tiny built-in 5x7 bitmap font for captions and colour-bar numbers: pictures label themselves
// without a font file or a text library. Upper-case letters (lower case is drawn as upper case),
// digits and . , - + % : / ( ) = < > ' _ #; anything else is drawn as '?'.
#include <string_view>

#include "render/image.h"

namespace sdm {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;  // in font pixels

/// Width in pixels of `text` drawn at `scale` image pixels per font pixel.
int textWidth(std::string_view text, int scale);

/// Draws `text` with its top-left corner at (x, y); what falls outside the image is cut.
void drawText(Image& image, int x, int y, std::string_view text, int scale, glm::vec3 colour);

}  // namespace sdm
