// The bitmap font and contact sheets: every glyph present and distinct, text measured as
// drawn, sheets laid out as documented with a label under every tile.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "image/bitmap_font.hpp"
#include "image/contact_sheet.hpp"
#include "image/image.hpp"
#include "image/png_io.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

const Eigen::Array3f kBlack = Eigen::Array3f::Zero();
const Eigen::Array3f kWhite = Eigen::Array3f::Ones();

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // inclusive; empty while x1 < x0
  int count = 0;
  bool empty() const { return count == 0; }
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

// Bounding box of the pixels equal to `colour` inside [x0, x1) x [y0, y1).
Box find(const ImageRGB& image, const Eigen::Array3f& colour, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) {
  if (x1 < 0) x1 = image.width();
  if (y1 < 0) y1 = image.height();
  Box box;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if ((image.at(x, y) == colour).all()) {
        box.x0 = std::min(box.x0, x);
        box.y0 = std::min(box.y0, y);
        box.x1 = std::max(box.x1, x);
        box.y1 = std::max(box.y1, y);
        ++box.count;
      }
  return box;
}

// ---- Font ----

TEST(ContactSheetFont, EveryPrintableGlyphHasInkExceptSpace) {
  for (int c = 32; c <= 126; ++c) {
    const auto& rows = glyph_rows(static_cast<char>(c));
    int lit = 0;
    for (std::uint8_t row : rows) {
      EXPECT_EQ(row & ~0x1F, 0) << "glyph " << c << " uses more than 5 columns";
      lit += __builtin_popcount(row);
    }
    if (c == ' ') {
      EXPECT_EQ(lit, 0);
    } else {
      EXPECT_GT(lit, 0) << "glyph '" << static_cast<char>(c) << "' is blank";
    }
  }
}

TEST(ContactSheetFont, GlyphsDifferPairwise) {
  std::set<std::array<std::uint8_t, kGlyphHeight>> seen;
  for (int c = 32; c <= 126; ++c)
    EXPECT_TRUE(seen.insert(glyph_rows(static_cast<char>(c))).second)
        << "glyph '" << static_cast<char>(c) << "' repeats an earlier one";
  EXPECT_EQ(seen.size(), 95u);
  // And drawn, they differ too (draw_text uses the same table, bit 4 leftmost).
  std::set<std::vector<float>> drawn;
  for (int c = 33; c <= 126; ++c) {
    ImageRGB image(kGlyphWidth, kGlyphHeight);
    draw_text(image, 0, 0, std::string(1, static_cast<char>(c)), kWhite);
    drawn.insert(std::vector<float>(image.data(), image.data() + 3 * image.pixel_count()));
  }
  EXPECT_EQ(drawn.size(), 94u);
}

TEST(ContactSheetFont, OutsideTheRangeDrawsAQuestionMark) {
  EXPECT_EQ(glyph_rows('\x7f'), glyph_rows('?'));
  EXPECT_EQ(glyph_rows('\n'), glyph_rows('?'));
  EXPECT_EQ(glyph_rows(static_cast<char>(0xE9)), glyph_rows('?'));
  EXPECT_EQ(text_length("\xCE\xBB nm"), 4);  // "λ nm": one character for the two-byte λ
  EXPECT_EQ(text_length("\tA"), 2);
  ImageRGB a(40, 8), b(40, 8);
  draw_text(a, 0, 0, "\xCE\xBB=\x01", kWhite);
  draw_text(b, 0, 0, "?=?", kWhite);
  EXPECT_EQ(a, b);
}

TEST(ContactSheetFont, TextWidthMatchesWhatIsDrawn) {
  EXPECT_EQ(text_width("", 1), 0);
  EXPECT_EQ(text_width("A", 1), 5);
  EXPECT_EQ(text_width("AB", 1), 11);
  EXPECT_EQ(text_width("AB", 3), 33);
  EXPECT_EQ(text_height(2), 14);
  EXPECT_THROW(text_width("A", 0), InvalidArgument);
  for (int scale : {1, 2, 3}) {
    // 'M' and 'H' use both outer columns and all seven rows: ink spans exactly text_width.
    for (const std::string text : {"M", "HM", "MHHM", "Hello, World M"}) {
      ImageRGB image(300, 40);
      draw_text(image, 7, 5, text, kWhite, scale);
      const Box box = find(image, kWhite);
      ASSERT_FALSE(box.empty());
      EXPECT_EQ(box.x0, 7);
      EXPECT_EQ(box.y0, 5);
      EXPECT_EQ(box.width(), text_width(text, scale)) << text;  // each starts with H or M, ends in M
      EXPECT_EQ(box.height(), text_height(scale)) << text;
    }
  }
  // Advancing by text_width + one scaled column continues a string seamlessly.
  ImageRGB whole(100, 10), parts(100, 10);
  draw_text(whole, 0, 0, "ab12", kWhite, 1);
  draw_text(parts, 0, 0, "ab", kWhite, 1);
  draw_text(parts, text_width("ab", 1) + 1, 0, "12", kWhite, 1);
  EXPECT_EQ(whole, parts);
}

TEST(ContactSheetFont, ClipsAtTheImageEdges) {
  ImageRGB image(10, 6);
  EXPECT_NO_THROW(draw_text(image, -3, -2, "WW", kWhite, 2));
  EXPECT_NO_THROW(draw_text(image, 8, 4, "long text off the edge", kWhite, 3));
  EXPECT_NO_THROW(draw_text(image, -2000000000, 0, "far", kWhite));
  EXPECT_FALSE(find(image, kWhite).empty());
  EXPECT_THROW(draw_text(image, 0, 0, "x", kWhite, 0), InvalidArgument);
  EXPECT_THROW(draw_text(image, 0, 0, "x", kWhite, 65), InvalidArgument);
}

TEST(ContactSheetFont, FitText) {
  EXPECT_EQ(fit_text("short", 100, 1), "short");
  EXPECT_EQ(fit_text("exactly", text_width("exactly", 1), 1), "exactly");
  const std::string cut = fit_text("a rather long label", 59, 1);  // 10 characters fit
  EXPECT_EQ(cut, "a rather..");
  EXPECT_LE(text_width(cut, 1), 59);
  EXPECT_EQ(fit_text("abcdef", 11, 1), "ab");  // two fit: no room for ".."
  EXPECT_EQ(fit_text("abcdef", 3, 1), "");
  EXPECT_EQ(fit_text("\xCE\xBB\xCE\xBB\xCE\xBB\xCE\xBB", 17, 1), "\xCE\xBB..");  // whole UTF-8 characters
  EXPECT_EQ(fit_text("abcdef", 34, 2), "a..");
}

// ---- Contact sheets ----

std::vector<ImageRGB> coloured_tiles(int n, int width, int height) {
  std::vector<ImageRGB> tiles;
  for (int i = 0; i < n; ++i)
    tiles.emplace_back(width, height,
                       Eigen::Array3f(0.1f + 0.15f * static_cast<float>(i), 0.5f, 0.9f - 0.1f * static_cast<float>(i)));
  return tiles;
}

TEST(ContactSheetLayout, DimensionsAsDocumented) {
  // 5 tiles of 64 x 48 in 3 columns with a title: label scale 1 (64 / 96 -> 1), title scale 2.
  const ContactSheetLayout layout = contact_sheet_layout(5, 64, 48, 3, true);
  EXPECT_EQ(layout.columns, 3);
  EXPECT_EQ(layout.rows, 2);
  EXPECT_EQ(layout.label_scale, 1);
  EXPECT_EQ(layout.title_scale, 2);
  EXPECT_EQ(layout.title_band_px, 14 + 8);
  EXPECT_EQ(layout.label_band_px, 13);
  EXPECT_EQ(layout.width, 8 + 3 * 64 + 2 * 8 + 8);
  EXPECT_EQ(layout.height, 8 + 22 + 2 * (48 + 13) + 8 + 8);
  EXPECT_EQ(layout.tile_origin(0), Eigen::Vector2i(8, 30));
  EXPECT_EQ(layout.tile_origin(4), Eigen::Vector2i(8 + 72, 30 + 48 + 13 + 8));
  EXPECT_EQ(layout.label_top(4), 30 + 48 + 13 + 8 + 48 + 3);

  // Large tiles scale the text; more columns than tiles are clamped; no title, no band.
  const ContactSheetLayout big = contact_sheet_layout(2, 200, 100, 4, false);
  EXPECT_EQ(big.columns, 2);
  EXPECT_EQ(big.rows, 1);
  EXPECT_EQ(big.label_scale, 2);
  EXPECT_EQ(big.title_band_px, 0);
  EXPECT_EQ(big.width, 16 + 400 + 8);
  EXPECT_EQ(big.height, 16 + 100 + 26);

  EXPECT_THROW(contact_sheet_layout(0, 10, 10, 1, false), InvalidArgument);
  EXPECT_THROW(contact_sheet_layout(3, 10, 10, 0, false), InvalidArgument);
  EXPECT_THROW(contact_sheet_layout(3, 0, 10, 1, false), InvalidArgument);
  EXPECT_THROW(contact_sheet_layout(1000, 1000, 1000, 1000, false), InvalidArgument);  // sheet too wide
}

TEST(ContactSheet, TilesAndLabelsWhereTheLayoutSays) {
  const std::vector<ImageRGB> tiles = coloured_tiles(5, 64, 48);
  const std::vector<std::string> labels = {"Phong", "Blinn", "Cook-Torrance", "a label much too long to fit", ""};
  const ImageRGB sheet = compose_contact_sheet(tiles, labels, "Shading models, D65", 3, kBlack, kWhite);
  const ContactSheetLayout layout = contact_sheet_layout(5, 64, 48, 3, true);
  ASSERT_EQ(sheet.width(), layout.width);
  ASSERT_EQ(sheet.height(), layout.height);
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector2i o = layout.tile_origin(i);
    // The tile is copied whole.
    const Box tile = find(sheet, tiles[static_cast<std::size_t>(i)].at(0, 0), o.x(), o.y(), o.x() + 64, o.y() + 48);
    EXPECT_EQ(tile.count, 64 * 48) << "tile " << i;
    // Its label lies in the band under it, centred, and nowhere else.
    const Box label = find(sheet, kWhite, o.x(), o.y() + 48, o.x() + 64, o.y() + 48 + layout.label_band_px);
    if (labels[static_cast<std::size_t>(i)].empty()) {
      EXPECT_TRUE(label.empty()) << "tile " << i;
      continue;
    }
    ASSERT_FALSE(label.empty()) << "no label pixels under tile " << i;
    EXPECT_GE(label.y0, layout.label_top(i));
    EXPECT_LE(label.y1, layout.label_top(i) + 6);
    EXPECT_LE(label.width(), 64);
    const int centre_twice = label.x0 + label.x1 - 2 * o.x();
    EXPECT_NEAR(centre_twice, 63, 6) << "label " << i << " is not centred";
  }
  // The long label was cut to the tile width; the title is at the top left.
  const Eigen::Vector2i o3 = layout.tile_origin(3);
  const Box long_label = find(sheet, kWhite, o3.x(), o3.y() + 48, o3.x() + 64, o3.y() + 48 + 13);
  EXPECT_LE(long_label.width(), 64);
  const Box title = find(sheet, kWhite, 0, 0, sheet.width(), layout.margin_px + layout.title_band_px);
  ASSERT_FALSE(title.empty());
  EXPECT_EQ(title.x0, 8);
  EXPECT_EQ(title.y0, 8);
  EXPECT_EQ(title.height(), text_height(2));
  // The empty sixth cell is background.
  EXPECT_EQ(find(sheet, kBlack, 8 + 2 * 72, 30 + 61 + 8, 8 + 2 * 72 + 64, 30 + 61 + 8 + 61).count, 64 * 61);
}

TEST(ContactSheet, RejectsBadInput) {
  EXPECT_THROW(compose_contact_sheet({}, {}, "", 1, kBlack, kWhite), InvalidArgument);
  std::vector<ImageRGB> tiles = coloured_tiles(2, 8, 8);
  EXPECT_THROW(compose_contact_sheet(tiles, {"one"}, "", 1, kBlack, kWhite), InvalidArgument);
  EXPECT_THROW(compose_contact_sheet(tiles, {"a", "b"}, "", 0, kBlack, kWhite), InvalidArgument);
  tiles.emplace_back(8, 9);
  try {
    compose_contact_sheet(tiles, {"a", "b", "c"}, "", 2, kBlack, kWhite);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("tile 2 is 8 x 9"), std::string::npos) << e.what();
  }
}

// A sheet as a person sees it, through PNG. Set SPECSHADE_CONTACT_SHEET_PNG=/some/file.png
// to keep the picture for a look.
TEST(ContactSheet, RendersToPng) {
  const int w = 120, h = 90;
  std::vector<ImageRGB> tiles;
  std::vector<std::string> labels;
  const char* names[] = {"Lambert", "Phong n=20", "Blinn-Phong", "Cook-Torrance", "Ward (aniso)",
                         "Gold, Au", "Copper: Cu", "Glass 1.5", "The quick brown fox jumps over"};
  for (int i = 0; i < 9; ++i) {
    ImageRGB tile(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float dx = (static_cast<float>(x) - w / 2.0f) / 40.0f, dy = (static_cast<float>(y) - h / 2.0f) / 40.0f;
        const float shade = std::max(0.0f, 1.0f - dx * dx - dy * dy);
        tile.at(x, y) = Eigen::Array3f(0.2f + 0.08f * static_cast<float>(i), 0.3f, 0.8f - 0.08f * static_cast<float>(i)) *
                        shade;
      }
    labels.emplace_back(names[i]);
    tiles.push_back(std::move(tile));
  }
  const ImageRGB sheet = compose_contact_sheet(tiles, labels, "specshade contact sheet: 0123456789 !?@#$%&*()[]{}<>",
                                               3, Eigen::Array3f::Constant(0.02f), Eigen::Array3f::Constant(0.9f));
  const std::vector<std::uint8_t> bytes = encode_srgb8(sheet);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("specshade_contact_sheet_" + std::to_string(::getpid()) + ".png"))
          .string();
  write_png_rgb8(path, sheet.width(), sheet.height(), bytes, {{{"Software", "specshade"}}, true});
  const PngImageRGB8 back = read_png_rgb8(path);
  EXPECT_EQ(back.rgb, bytes);
  if (const char* keep = std::getenv("SPECSHADE_CONTACT_SHEET_PNG"))
    std::filesystem::copy_file(path, keep, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace specshade
