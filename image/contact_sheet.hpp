#pragma once
// Contact sheets: N same-sized tiles (renders of one scene under different models, lights,
// colour spaces...) in a grid, each with a label centred under it, and an optional title
// line on top, for looking at a comparison at a glance.
//
// Layout (all in pixels; text in the label font, image/text_renderer.hpp; see
// ContactSheetLayout): label size L = clamp(tile_width / 10, 11, 32) px, title size 5 L / 4,
// a line of size P is label_text().line_height(P) high, padding p = max(2, L / 4):
//
//   margin 8 | title: its lines, then 8 (only with a title)
//   rows of:  tile_height, label band (p, a line of L, p), gap 8 between rows
//   margin 8
//   width = 2·8 + columns·tile_width + (columns − 1)·8, or wider when one word of the title
//   needs it
//
// Tiles fill rows left to right from the top; a label wider than its tile is cut to fit and
// ends in "…". The title is never cut: it wraps at spaces to the sheet's width.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace specshade {

struct ContactSheetLayout {
  int tile_count = 0;
  int columns = 0;  // min(requested columns, tile_count)
  int rows = 0;     // ceil(tile_count / columns)
  int tile_width = 0;
  int tile_height = 0;
  int margin_px = 8;
  int gap_px = 8;
  int label_size_px = 11;  // em size of the label font
  int title_size_px = 13;
  int label_padding_px = 2;  // above and below a label's line
  int title_line_px = 0;     // height of one line of the title
  std::vector<std::string> title_lines;  // the title wrapped to the sheet's width
  int title_band_px = 0;  // title lines plus the gap under them; 0 without a title
  int label_band_px = 0;  // under each tile: padding, a line of label text, padding
  int width = 0;
  int height = 0;

  // Top-left corner of tile `index` (row-major).
  Eigen::Vector2i tile_origin(int index) const;
  // Top of the label's text box under tile `index`.
  int label_top(int index) const;
};

// The layout for tile_count tiles of tile_width x tile_height under `title` (none if empty).
// Throws InvalidArgument for tile_count or columns < 1, a bad tile size or a sheet beyond the
// ImageRGB limits; Error when the label font cannot be loaded.
ContactSheetLayout contact_sheet_layout(int tile_count, int tile_width, int tile_height, int columns,
                                        const std::string& title);

// Composes the sheet: background everywhere, tiles copied in, labels[i] under tiles[i] and
// the title (if not empty) at the top left, in text_colour (image/text_renderer.hpp).
// Throws InvalidArgument when tiles is empty, the tiles differ in size, labels.size() !=
// tiles.size(), or columns < 1.
ImageRGB compose_contact_sheet(const std::vector<ImageRGB>& tiles, const std::vector<std::string>& labels,
                               const std::string& title, int columns, Eigen::Array3f background,
                               Eigen::Array3f text_colour);

}  // namespace specshade
