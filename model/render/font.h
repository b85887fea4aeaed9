// Captions in the sheet's PNG: a tiny built-in 5x7 bitmap font of the
// upper-case letters, the digits and a few signs (lower case is drawn as
// upper case; a character the font lacks is left blank).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "image.h"

namespace brdf::render {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = kGlyphWidth + 1;  // one column between characters

bool font_has(char c);

// text at (x, y), its top left corner, each font pixel a scale x scale
// square; what falls outside the image is clipped.
void draw_text(Image8& img, int x, int y, const std::string& text,
               const std::array<uint8_t, 3>& color, int scale = 1);

}  // namespace brdf::render
