#pragma once
// Contact sheets: N same-sized tiles (renders of one scene under different models, lights,
// colour spaces...) in a grid, each with a label centred under it, and an optional title
// line on top, for looking at a comparison at a glance.
//
// Layout (all in pixels; s = label text scale = clamp(tile_width / 96, 1, 4), title scale
// s + 1; see ContactSheetLayout):
//
//   margin 8 | title: text_height(s + 1), then 8 (only with a title)
//   rows of:  tile_height, label band 13 s (3 s, text 7 s, 3 s), gap 8 between rows
//   margin 8
//   width = 2·8 + columns·tile_width + (columns − 1)·8
//
// Tiles fill rows left to right from the top; a label wider than its tile is cut to fit and
// ends in "..", as is the title.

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
  int label_scale = 1;
  int title_scale = 2;
  int title_band_px = 0;  // title text plus the gap under it; 0 without a title
  int label_band_px = 0;  // under each tile: 13 * label_scale
  int width = 0;
  int height = 0;

  // Top-left corner of tile `index` (row-major).
  Eigen::Vector2i tile_origin(int index) const;
  // Top of the label text under tile `index`.
  int label_top(int index) const;
};

// The layout for tile_count tiles of tile_width x tile_height. Throws InvalidArgument for
// tile_count or columns < 1, a bad tile size or a sheet beyond the ImageRGB limits.
ContactSheetLayout contact_sheet_layout(int tile_count, int tile_width, int tile_height, int columns, bool has_title);

// Composes the sheet: background everywhere, tiles copied in, labels[i] under tiles[i] and
// the title (if not empty) at the top left, in text_colour (image/bitmap_font.hpp).
// Throws InvalidArgument when tiles is empty, the tiles differ in size, labels.size() !=
// tiles.size(), or columns < 1.
ImageRGB compose_contact_sheet(const std::vector<ImageRGB>& tiles, const std::vector<std::string>& labels,
                               const std::string& title, int columns, Eigen::Array3f background,
                               Eigen::Array3f text_colour);

}  // namespace specshade
