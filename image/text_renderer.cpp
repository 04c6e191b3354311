#include "image/text_renderer.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdint>
#include <filesystem>

#include "spectral/errors.hpp"

#ifndef SPECSHADE_FONT
#error "SPECSHADE_FONT (the label font file) must be defined by the build"
#endif

namespace specshade {

namespace {

constexpr int kMinPixelSize = 4;
constexpr int kMaxPixelSize = 256;
constexpr char32_t kReplacementCharacter = 0xFFFD;
constexpr std::string_view kEllipsis = "\xE2\x80\xA6";  // U+2026

// One character of a UTF-8 string: its code point and the byte offset just after it.
struct Character {
  char32_t code_point;
  std::size_t end;
};

// Decodes UTF-8 (RFC 3629): overlong forms, surrogates, values above U+10FFFF and truncated
// or stray bytes each give one U+FFFD.
std::vector<Character> decode_utf8(std::string_view utf8) {
  std::vector<Character> out;
  std::size_t i = 0;
  while (i < utf8.size()) {
    const auto lead = static_cast<unsigned char>(utf8[i]);
    int length = 0;
    char32_t cp = 0;
    if (lead < 0x80) {
      length = 1;
      cp = lead;
    } else if (lead >= 0xC2 && lead < 0xE0) {
      length = 2;
      cp = lead & 0x1F;
    } else if (lead >= 0xE0 && lead < 0xF0) {
      length = 3;
      cp = lead & 0x0F;
    } else if (lead >= 0xF0 && lead < 0xF5) {
      length = 4;
      cp = lead & 0x07;
    }
    bool valid = length > 0 && i + static_cast<std::size_t>(length) <= utf8.size();
    for (int k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(utf8[i + static_cast<std::size_t>(k)]);
      if ((next & 0xC0) != 0x80) valid = false;
      cp = (cp << 6) | (next & 0x3F);
    }
    if (valid && ((length == 3 && cp < 0x800) || (length == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
                  (cp >= 0xD800 && cp <= 0xDFFF)))
      valid = false;
    i += valid ? static_cast<std::size_t>(length) : 1;
    out.push_back({valid ? cp : kReplacementCharacter, i});
  }
  return out;
}

void check_pixel_size(int pixel_size) {
  if (pixel_size < kMinPixelSize || pixel_size > kMaxPixelSize)
    throw InvalidArgument("text: pixel size " + std::to_string(pixel_size) + " is not in " +
                          std::to_string(kMinPixelSize) + ".." + std::to_string(kMaxPixelSize));
}

}  // namespace

struct TextRenderer::Font {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Font() {
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }

  // Line metrics at the current size, in whole pixels.
  int ascender() const { return static_cast<int>((face->size->metrics.ascender + 63) >> 6); }
  int descender() const { return static_cast<int>(-(face->size->metrics.descender >> 6)); }  // >= 0
  int line_height() const { return ascender() + descender(); }

  void set_size(int pixel_size) {
    check_pixel_size(pixel_size);
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixel_size)) != 0)
      throw Error("text: the font cannot be set to " + std::to_string(pixel_size) + " pixels");
  }

  // Lays out the text with the pen starting at x = 0 on the baseline and calls
  // glyph(bitmap, left, top) for every rendered glyph (left, top: its bitmap's top-left
  // corner relative to the pen start and the baseline, y up). Returns the box's horizontal
  // extent [ink_left, right).
  template <typename OnGlyph>
  std::pair<int, int> layout(std::string_view utf8, OnGlyph&& glyph) {
    int left = 0, right = 0;
    FT_Pos pen = 0;  // 26.6 fixed point
    FT_UInt previous = 0;
    for (const Character& character : decode_utf8(utf8)) {
      const FT_UInt index = FT_Get_Char_Index(face, character.code_point);
      if (previous != 0 && index != 0 && FT_HAS_KERNING(face)) {
        FT_Vector kerning{};
        if (FT_Get_Kerning(face, previous, index, FT_KERNING_DEFAULT, &kerning) == 0) pen += kerning.x;
      }
      if (FT_Load_Glyph(face, index, FT_LOAD_RENDER) != 0) continue;  // nothing to draw for it
      const FT_GlyphSlot slot = face->glyph;
      const int x = static_cast<int>(pen >> 6) + slot->bitmap_left;
      if (slot->bitmap.width > 0 && slot->bitmap.rows > 0) {
        left = std::min(left, x);
        right = std::max(right, x + static_cast<int>(slot->bitmap.width));
        glyph(slot->bitmap, x, slot->bitmap_top);
      }
      pen += slot->advance.x;
      right = std::max(right, static_cast<int>((pen + 63) >> 6));
      previous = index;
    }
    return {left, right};
  }
};

TextRenderer::TextRenderer(const std::string& font_path) : font_path_(font_path), font_(std::make_unique<Font>()) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(font_path, ec))
    throw Error(font_path + ": cannot load the label font: no such file");
  if (FT_Init_FreeType(&font_->library) != 0) throw Error(font_path + ": cannot initialise FreeType");
  if (FT_New_Face(font_->library, font_path.c_str(), 0, &font_->face) != 0) {
    font_->face = nullptr;
    throw Error(font_path + ": cannot load the label font: not a font file FreeType can read");
  }
  if (!FT_IS_SCALABLE(font_->face)) throw Error(font_path + ": the label font is not scalable");
}

TextRenderer::~TextRenderer() = default;

TextBox TextRenderer::measure(std::string_view utf8, int pixel_size) const {
  const std::lock_guard lock(mutex_);
  font_->set_size(pixel_size);
  const auto [left, right] = font_->layout(utf8, [](const FT_Bitmap&, int, int) {});
  return {right - left, font_->line_height()};
}

int TextRenderer::line_height(int pixel_size) const {
  const std::lock_guard lock(mutex_);
  font_->set_size(pixel_size);
  return font_->line_height();
}

void TextRenderer::draw(ImageRGB& image, int x, int y, std::string_view utf8, int pixel_size,
                        const Eigen::Array3f& colour) const {
  const std::lock_guard lock(mutex_);
  font_->set_size(pixel_size);
  const int left = font_->layout(utf8, [](const FT_Bitmap&, int, int) {}).first;
  const int height = font_->line_height();
  const long long origin_x = static_cast<long long>(x) - left;  // pen start
  const long long baseline_y = static_cast<long long>(y) + font_->ascender();
  font_->layout(utf8, [&](const FT_Bitmap& bitmap, int glyph_left, int glyph_top) {
    for (unsigned row = 0; row < bitmap.rows; ++row) {
      const long long py = baseline_y - glyph_top + row;
      if (py < y || py >= static_cast<long long>(y) + height || py < 0 || py >= image.height()) continue;
      const unsigned char* coverage = bitmap.buffer + static_cast<std::ptrdiff_t>(row) * bitmap.pitch;
      for (unsigned column = 0; column < bitmap.width; ++column) {
        const long long px = origin_x + glyph_left + column;
        if (coverage[column] == 0 || px < 0 || px >= image.width()) continue;
        auto pixel = image.at(static_cast<int>(px), static_cast<int>(py));
        if (coverage[column] == 255) {
          pixel = colour;  // full coverage: exactly the colour
        } else {
          const float a = static_cast<float>(coverage[column]) / 255.0f;
          pixel += a * (colour - pixel);
        }
      }
    }
  });
}

std::string TextRenderer::fit(std::string_view utf8, int max_width_px, int pixel_size) const {
  if (measure(utf8, pixel_size).width <= max_width_px) return std::string(utf8);
  const std::vector<Character> characters = decode_utf8(utf8);
  for (std::size_t keep = characters.size(); keep-- > 0;) {
    std::string candidate(utf8.substr(0, keep == 0 ? 0 : characters[keep - 1].end));
    while (!candidate.empty() && candidate.back() == ' ') candidate.pop_back();
    candidate += kEllipsis;
    if (measure(candidate, pixel_size).width <= max_width_px) return candidate;
  }
  return "";
}

std::vector<std::string> TextRenderer::wrap(std::string_view utf8, int max_width_px, int pixel_size) const {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start <= utf8.size()) {
    const std::size_t end = std::min(utf8.find(' ', start), utf8.size());
    const std::string_view word = utf8.substr(start, end - start);
    if (!word.empty()) {
      const std::string longer = line.empty() ? std::string(word) : line + " " + std::string(word);
      if (line.empty() || measure(longer, pixel_size).width <= max_width_px) {
        line = longer;
      } else {
        lines.push_back(std::move(line));
        line = std::string(word);
      }
    }
    start = end + 1;
  }
  if (!line.empty()) lines.push_back(std::move(line));
  return lines;
}

std::string label_font_path() { return SPECSHADE_FONT; }

const TextRenderer& label_text() {
  static const TextRenderer renderer = [] {
    const std::string path = label_font_path();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw Error(path + ": the label font (SPECSHADE_FONT, chosen when specshade was configured) does not exist; "
                  "install Debian's fonts-dejavu-core or reconfigure with -DSPECSHADE_FONT=/path/to/font.ttf");
    return TextRenderer(path);
  }();
  return renderer;
}

}  // namespace specshade
