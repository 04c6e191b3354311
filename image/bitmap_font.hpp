#pragma once
// A small fixed-width bitmap font for labels on contact sheets and test images: printable
// ASCII 32–126, each glyph 5 x 7 pixels (cap height 7; lower-case descenders raised into
// the 7 rows, in the manner of character-LCD fonts) on a 6 x 8 cell, so one blank column
// separates characters and one blank row separates lines. Designed from scratch for
// specshade, bit by bit (not copied from any font file).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "image/image.hpp"

namespace specshade {

inline constexpr int kGlyphWidth = 5;   // pixels of ink per glyph, at scale 1
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // cell width: glyph plus one blank column
inline constexpr int kLineHeight = 8;    // cell height: glyph plus one blank row

// The 7 rows of a glyph, top first; bit 4 (0x10) is the leftmost column. Characters outside
// 32–126 give the glyph of '?'.
const std::array<std::uint8_t, kGlyphHeight>& glyph_rows(char c);

// Draws text with its top-left corner at (x, y), each font pixel a scale x scale square of
// `colour`; pixels falling outside the image are clipped. One character per byte, except
// that a UTF-8 multi-byte sequence counts as one character (drawn as '?'), as does any other
// byte outside 32–126. Throws InvalidArgument unless 1 <= scale <= 64.
void draw_text(ImageRGB& image, int x, int y, std::string_view text, Eigen::Array3f colour, int scale = 1);

// Number of characters draw_text draws for text (see above).
int text_length(std::string_view text);

// Width in pixels from the left of the first glyph to the right of the last one:
// scale * (kGlyphAdvance * n - 1) for n characters (saturating at INT_MAX), 0 for none.
int text_width(std::string_view text, int scale = 1);

// Height in pixels of one line of glyphs: scale * kGlyphHeight.
int text_height(int scale = 1);

// text itself if text_width(text, scale) <= max_width_px; otherwise its longest prefix (whole
// characters) followed by ".." that fits, or just as many characters as fit when not even
// three do (possibly none).
std::string fit_text(std::string_view text, int max_width_px, int scale = 1);

}  // namespace specshade
