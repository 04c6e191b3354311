#pragma once
// Labels in a TrueType font through FreeType 2 (behind this header): UTF-8 text on one line,
// glyphs placed by their hinted advances and the font's kerning, each rendered anti-aliased
// (8-bit coverage a) and composited over the image as pixel + a · (colour − pixel). So labels
// can carry θ, λ, Δ, subscripts (tₕ, tₚ) and superscripts (²⁰) as the font has them.
//
// A line of text occupies a box: measure() gives its width and height, draw() puts its
// top-left corner at (x, y), and every pixel of ink lies inside that box. The height is the
// font's line (ascender − descender at the pixel size), the same for every text of that size;
// the width runs from the leftmost ink or pen position to the rightmost.
//
// Invalid UTF-8 is drawn as U+FFFD (replacement character); characters the font lacks as
// its missing-glyph box.

#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.hpp"

namespace specshade {

struct TextBox {
  int width = 0;   // pixels; 0 for empty text
  int height = 0;  // the line height at this pixel size
};

class TextRenderer {
 public:
  // Loads the font file. Throws Error naming the file when it is missing or not a font
  // FreeType can read.
  explicit TextRenderer(const std::string& font_path);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  const std::string& font_path() const { return font_path_; }

  // pixel_size is the em size in pixels, 4..256; outside that throws InvalidArgument.
  TextBox measure(std::string_view utf8, int pixel_size) const;
  int line_height(int pixel_size) const;

  // Draws text with its box's top-left corner at (x, y); ink outside the image is clipped.
  void draw(ImageRGB& image, int x, int y, std::string_view utf8, int pixel_size, const Eigen::Array3f& colour) const;

  // text if it fits in max_width_px; otherwise its longest prefix (whole characters) followed
  // by "…" that fits, or "" when not even "…" fits.
  std::string fit(std::string_view utf8, int max_width_px, int pixel_size) const;

  // text broken at spaces into lines no wider than max_width_px; a word wider than that on
  // its own stays whole on its own line (measure it to size the image). Empty text: no lines.
  std::vector<std::string> wrap(std::string_view utf8, int max_width_px, int pixel_size) const;

 private:
  struct Font;
  std::string font_path_;
  std::unique_ptr<Font> font_;
  mutable std::mutex mutex_;  // a FreeType face is not safe to use from two threads at once
};

// The font file labels use: SPECSHADE_FONT, chosen at configure time (by default DejaVu Sans
// from Debian's fonts-dejavu-core).
std::string label_font_path();

// The renderer of every label, loading label_font_path() on first use. Throws Error naming
// the file (and how to choose another) when the font cannot be loaded.
const TextRenderer& label_text();

}  // namespace specshade
