// Labels through FreeType and contact sheets: ink inside the measured box, Greek letters and
// subscripts drawn, clear errors for a missing font, titles wrapped rather than cut, sheets
// laid out as documented with a label under every tile.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "image/contact_sheet.hpp"
#include "image/image.hpp"
#include "image/png_io.hpp"
#include "image/text_renderer.hpp"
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

// Bounding box of the pixels inside [x0, x1) x [y0, y1) (x1, y1 < 0: to the edge) for which
// `selected(pixel)` holds.
template <class Predicate>
Box box_of(const ImageRGB& image, Predicate selected, int x0, int y0, int x1, int y1) {
  if (x1 < 0) x1 = image.width();
  if (y1 < 0) y1 = image.height();
  Box box;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (selected(image.at(x, y))) {
        box.x0 = std::min(box.x0, x);
        box.y0 = std::min(box.y0, y);
        box.x1 = std::max(box.x1, x);
        box.y1 = std::max(box.y1, y);
        ++box.count;
      }
  return box;
}

// The pixels equal to `colour`.
Box find(const ImageRGB& image, const Eigen::Array3f& colour, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) {
  return box_of(image, [&](const auto& pixel) { return (pixel == colour).all(); }, x0, y0, x1, y1);
}

// The pixels differing from `background` (ink, anti-aliased edges included).
Box ink(const ImageRGB& image, const Eigen::Array3f& background, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) {
  return box_of(image, [&](const auto& pixel) { return (pixel != background).any(); }, x0, y0, x1, y1);
}

// ---- Text ----

TEST(ContactSheetText, TheLabelFontIsTheConfiguredFile) {
  const std::string path = label_font_path();
  EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
  EXPECT_EQ(label_text().font_path(), path);
}

TEST(ContactSheetText, AMissingOrBadFontFileGivesAClearError) {
  const std::string missing = "/nonexistent/specshade/NoSuchFont.ttf";
  try {
    TextRenderer renderer(missing);
    FAIL() << "no error for a missing font";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
  const std::string not_font =
      (std::filesystem::temp_directory_path() / ("specshade_not_a_font_" + std::to_string(::getpid()) + ".ttf")).string();
  { std::ofstream(not_font) << "not a font\n"; }
  try {
    TextRenderer renderer(not_font);
    FAIL() << "no error for a text file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a font file"), std::string::npos) << e.what();
  }
  std::filesystem::remove(not_font);
}

TEST(ContactSheetText, InkLiesInsideItsBox) {
  const TextRenderer& text = label_text();
  for (int size : {11, 16, 32})
    for (const std::string label : {"Hg", "\xCE\xB8 \xCE\xBB \xCE\x94" "E", "t\xE2\x82\x95 = 0.2, t\xE2\x82\x9A = 0",
                                    "(R\xC2\xB7V)\xC2\xB2\xE2\x81\xB0", "jpqy|"}) {
      const TextBox box = text.measure(label, size);
      ASSERT_GT(box.width, 0) << label;
      EXPECT_EQ(box.height, text.line_height(size));
      ImageRGB image(box.width + 20, box.height + 20);
      text.draw(image, 7, 5, label, size, kWhite);
      const Box drawn = ink(image, kBlack);
      ASSERT_FALSE(drawn.empty()) << label;
      EXPECT_GE(drawn.x0, 7) << label << " at " << size;
      EXPECT_GE(drawn.y0, 5) << label << " at " << size;
      EXPECT_LT(drawn.x1, 7 + box.width) << label << " at " << size;
      EXPECT_LT(drawn.y1, 5 + box.height) << label << " at " << size;
      // The box is tight: at most the side bearings are left blank.
      EXPECT_LE(drawn.x0 - 7, size / 4) << label << " at " << size;
      EXPECT_LE(7 + box.width - 1 - drawn.x1, size / 4) << label << " at " << size;
      EXPECT_GT(drawn.height(), box.height / 2) << label << " at " << size;
    }
}

TEST(ContactSheetText, WiderTextMeasuresWider) {
  const TextRenderer& text = label_text();
  const int short_title = text.measure("Fig. 9", 16).width;
  const int full_title = text.measure("Fig. 9: translucent before opaque", 16).width;
  EXPECT_GT(short_title, 0);
  EXPECT_GT(full_title, 3 * short_title);
  EXPECT_GT(text.measure("Fig. 9", 32).width, short_title + short_title / 2);
  EXPECT_EQ(text.measure("", 16).width, 0);
  EXPECT_EQ(text.measure("x", 16).height, text.measure("\xCE\xB8\xC2\xB2", 16).height);
  EXPECT_THROW(text.measure("x", 3), InvalidArgument);
  EXPECT_THROW(text.measure("x", 257), InvalidArgument);
}

TEST(ContactSheetText, GreekAndSubscriptsAreTheirOwnGlyphs) {
  const TextRenderer& text = label_text();
  const auto drawn = [&](const std::string& label) {
    ImageRGB image(40, 30);
    text.draw(image, 2, 2, label, 20, kWhite);
    return image;
  };
  const ImageRGB theta = drawn("\xCE\xB8"), lambda = drawn("\xCE\xBB"), question = drawn("?");
  const ImageRGB sub_h = drawn("\xE2\x82\x95"), h = drawn("h");
  EXPECT_FALSE(ink(theta, kBlack).empty());
  EXPECT_FALSE(theta == lambda);
  EXPECT_FALSE(theta == question);
  // A subscript sits lower and is smaller than the letter.
  const Box small = ink(sub_h, kBlack), big = ink(h, kBlack);
  EXPECT_GT(small.y0, big.y0);
  EXPECT_LT(small.height(), big.height());
  // Ink is anti-aliased: some pixels lie strictly between background and colour.
  bool partial = false;
  for (int y = 0; y < theta.height(); ++y)
    for (int x = 0; x < theta.width(); ++x) partial |= theta.at(x, y)[0] > 0.0f && theta.at(x, y)[0] < 1.0f;
  EXPECT_TRUE(partial);
  // Invalid UTF-8 still draws (U+FFFD), and clipping at the edges is safe.
  EXPECT_FALSE(ink(drawn("\xFF"), kBlack).empty());
  ImageRGB tiny(5, 5);
  EXPECT_NO_THROW(text.draw(tiny, -30, -10, "long text off the edge", 24, kWhite));
  EXPECT_NO_THROW(text.draw(tiny, -2000000000, 2000000000, "far", 12, kWhite));
}

TEST(ContactSheetText, FitCutsWithAnEllipsisAndWrapKeepsEveryWord) {
  const TextRenderer& text = label_text();
  EXPECT_EQ(text.fit("short", 1000, 16), "short");
  const std::string label = "a rather long label";
  const std::string cut = text.fit(label, 60, 16);
  ASSERT_FALSE(cut.empty());
  EXPECT_EQ(cut.substr(cut.size() - 3), "\xE2\x80\xA6");
  EXPECT_LE(text.measure(cut, 16).width, 60);
  EXPECT_EQ(label.rfind(cut.substr(0, cut.size() - 3), 0), 0u) << cut;
  EXPECT_EQ(text.fit(label, 1, 16), "");

  const std::string title = "Fig. 9: translucent before opaque";
  const int width = text.measure("Fig. 9: translucent", 16).width;
  const std::vector<std::string> lines = text.wrap(title, width, 16);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "Fig. 9: translucent");
  EXPECT_EQ(lines[1], "before opaque");
  for (const std::string& line : lines) EXPECT_LE(text.measure(line, 16).width, width);
  const std::vector<std::string> narrow = text.wrap("unbreakable word", 5, 16);
  EXPECT_EQ(narrow, (std::vector<std::string>{"unbreakable", "word"}));
  EXPECT_TRUE(text.wrap("", 100, 16).empty());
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
  // 5 tiles of 64 x 48 in 3 columns with a short title: label size 11 px (64 / 10 -> 11),
  // title 13 px, padding 2, the title on one line.
  const TextRenderer& text = label_text();
  const ContactSheetLayout layout = contact_sheet_layout(5, 64, 48, 3, "Models");
  const int label_band = 2 + text.line_height(11) + 2;
  const int title_band = text.line_height(13) + 8;
  EXPECT_EQ(layout.columns, 3);
  EXPECT_EQ(layout.rows, 2);
  EXPECT_EQ(layout.label_size_px, 11);
  EXPECT_EQ(layout.title_size_px, 13);
  EXPECT_EQ(layout.title_lines, std::vector<std::string>{"Models"});
  EXPECT_EQ(layout.title_band_px, title_band);
  EXPECT_EQ(layout.label_band_px, label_band);
  EXPECT_EQ(layout.width, 8 + 3 * 64 + 2 * 8 + 8);
  EXPECT_EQ(layout.height, 8 + title_band + 2 * (48 + label_band) + 8 + 8);
  EXPECT_EQ(layout.tile_origin(0), Eigen::Vector2i(8, 8 + title_band));
  EXPECT_EQ(layout.tile_origin(4), Eigen::Vector2i(8 + 72, 8 + title_band + 48 + label_band + 8));
  EXPECT_EQ(layout.label_top(4), 8 + title_band + 48 + label_band + 8 + 48 + 2);

  // Large tiles get larger text; more columns than tiles are clamped; no title, no band.
  const ContactSheetLayout big = contact_sheet_layout(2, 200, 100, 4, "");
  EXPECT_EQ(big.columns, 2);
  EXPECT_EQ(big.rows, 1);
  EXPECT_EQ(big.label_size_px, 20);
  EXPECT_EQ(big.title_band_px, 0);
  EXPECT_EQ(big.width, 16 + 400 + 8);
  EXPECT_EQ(big.height, 16 + 100 + 2 * 5 + text.line_height(20));

  EXPECT_THROW(contact_sheet_layout(0, 10, 10, 1, ""), InvalidArgument);
  EXPECT_THROW(contact_sheet_layout(3, 10, 10, 0, ""), InvalidArgument);
  EXPECT_THROW(contact_sheet_layout(3, 0, 10, 1, ""), InvalidArgument);
  EXPECT_THROW(contact_sheet_layout(1000, 1000, 1000, 1000, ""), InvalidArgument);  // sheet too wide
}

TEST(ContactSheetLayout, ALongTitleWrapsAndIsNeverCut) {
  // One narrow tile under fig. 9's title: the title takes as many lines as it needs.
  const TextRenderer& text = label_text();
  const std::string title = "Fig. 9: translucent before opaque";
  const ContactSheetLayout layout = contact_sheet_layout(1, 96, 64, 1, title);
  ASSERT_GE(layout.title_lines.size(), 2u);
  std::string joined;
  for (const std::string& line : layout.title_lines) {
    EXPECT_LE(text.measure(line, layout.title_size_px).width, layout.width - 2 * layout.margin_px) << line;
    joined += (joined.empty() ? "" : " ") + line;
  }
  EXPECT_EQ(joined, title);
  EXPECT_EQ(layout.title_band_px, static_cast<int>(layout.title_lines.size()) * layout.title_line_px + 8);
  // A word wider than the tiles widens the sheet instead of being cut.
  const std::string word = "Photometrically-Indistinguishable";
  const ContactSheetLayout wide = contact_sheet_layout(1, 16, 16, 1, word);
  EXPECT_EQ(wide.title_lines, std::vector<std::string>{word});
  EXPECT_EQ(wide.width, 16 + text.measure(word, wide.title_size_px).width);
}

TEST(ContactSheet, TilesAndLabelsWhereTheLayoutSays) {
  const std::vector<ImageRGB> tiles = coloured_tiles(5, 64, 48);
  const std::vector<std::string> labels = {"Phong", "t\xE2\x82\x95 = 0.2", "Cook-Torrance", "a label much too long to fit",
                                           ""};
  const std::string title = "Shading models, D65, \xCE\xB8 = 30\xC2\xB0";
  const ImageRGB sheet = compose_contact_sheet(tiles, labels, title, 3, kBlack, kWhite);
  const ContactSheetLayout layout = contact_sheet_layout(5, 64, 48, 3, title);
  ASSERT_EQ(sheet.width(), layout.width);
  ASSERT_EQ(sheet.height(), layout.height);
  const int line = label_text().line_height(layout.label_size_px);
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector2i o = layout.tile_origin(i);
    // The tile is copied whole.
    const Box tile = find(sheet, tiles[static_cast<std::size_t>(i)].at(0, 0), o.x(), o.y(), o.x() + 64, o.y() + 48);
    EXPECT_EQ(tile.count, 64 * 48) << "tile " << i;
    // Its label lies in the band under it, centred, and nowhere else.
    const Box label = ink(sheet, kBlack, o.x() - 4, o.y() + 48, o.x() + 68, o.y() + 48 + layout.label_band_px);
    if (labels[static_cast<std::size_t>(i)].empty()) {
      EXPECT_TRUE(label.empty()) << "tile " << i;
      continue;
    }
    ASSERT_FALSE(label.empty()) << "no label pixels under tile " << i;
    EXPECT_GE(label.y0, layout.label_top(i));
    EXPECT_LT(label.y1, layout.label_top(i) + line);
    EXPECT_GE(label.x0, o.x());
    EXPECT_LT(label.x1, o.x() + 64);
    const int centre_twice = label.x0 + label.x1 - 2 * o.x();
    EXPECT_NEAR(centre_twice, 63, 6) << "label " << i << " is not centred";
  }
  // The title is at the top left, inside its band.
  const Box title_ink = ink(sheet, kBlack, 0, 0, sheet.width(), layout.margin_px + layout.title_band_px);
  ASSERT_FALSE(title_ink.empty());
  EXPECT_GE(title_ink.x0, 8);
  EXPECT_LE(title_ink.x0, 10);
  EXPECT_GE(title_ink.y0, 8);
  EXPECT_LT(title_ink.y1, 8 + layout.title_band_px - layout.gap_px);
  // The empty sixth cell is background.
  const Eigen::Vector2i o5(8 + 2 * 72, layout.tile_origin(3).y());
  EXPECT_TRUE(ink(sheet, kBlack, o5.x(), o5.y(), o5.x() + 64, o5.y() + 48 + layout.label_band_px).empty());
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
  const Image8 bytes = encode_srgb8(sheet);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("specshade_contact_sheet_" + std::to_string(::getpid()) + ".png"))
          .string();
  write_png_rgb8(path, bytes, {{{"Software", "specshade"}}, true});
  const PngImage back = read_png_rgb8(path);
  EXPECT_EQ(back.image, bytes);
  if (const char* keep = std::getenv("SPECSHADE_CONTACT_SHEET_PNG"))
    std::filesystem::copy_file(path, keep, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace specshade
