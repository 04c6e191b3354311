#include "image/contact_sheet.hpp"

#include <algorithm>
#include <cstring>

#include "image/text_renderer.hpp"
#include "spectral/errors.hpp"

namespace specshade {

Eigen::Vector2i ContactSheetLayout::tile_origin(int index) const {
  if (index < 0 || index >= tile_count)
    throw InvalidArgument("contact sheet: tile " + std::to_string(index) + " out of " + std::to_string(tile_count));
  const int column = index % columns;
  const int row = index / columns;
  return {margin_px + column * (tile_width + gap_px),
          margin_px + title_band_px + row * (tile_height + label_band_px + gap_px)};
}

int ContactSheetLayout::label_top(int index) const { return tile_origin(index).y() + tile_height + label_padding_px; }

ContactSheetLayout contact_sheet_layout(int tile_count, int tile_width, int tile_height, int columns,
                                        const std::string& title) {
  if (tile_count < 1) throw InvalidArgument("contact sheet: no tiles");
  if (columns < 1) throw InvalidArgument("contact sheet: columns must be at least 1, not " + std::to_string(columns));
  validate_image_size(tile_width, tile_height, "contact sheet tile");
  ContactSheetLayout layout;
  layout.tile_count = tile_count;
  layout.columns = std::min(columns, tile_count);
  layout.rows = (tile_count + layout.columns - 1) / layout.columns;
  layout.tile_width = tile_width;
  layout.tile_height = tile_height;
  const TextRenderer& text = label_text();
  layout.label_size_px = std::clamp(tile_width / 10, 11, 32);
  layout.title_size_px = layout.label_size_px * 5 / 4;
  layout.label_padding_px = std::max(2, layout.label_size_px / 4);
  layout.label_band_px = 2 * layout.label_padding_px + text.line_height(layout.label_size_px);
  long long width = 2LL * layout.margin_px + static_cast<long long>(layout.columns) * tile_width +
                    static_cast<long long>(layout.columns - 1) * layout.gap_px;
  if (!title.empty()) {
    const int text_width = static_cast<int>(std::min<long long>(width - 2LL * layout.margin_px, kMaxImageSide));
    layout.title_lines = text.wrap(title, text_width, layout.title_size_px);
    for (const std::string& line : layout.title_lines)
      width = std::max(width, 2LL * layout.margin_px + text.measure(line, layout.title_size_px).width);
    layout.title_line_px = text.line_height(layout.title_size_px);
    layout.title_band_px = static_cast<int>(layout.title_lines.size()) * layout.title_line_px + layout.gap_px;
  }
  const long long height = 2LL * layout.margin_px + layout.title_band_px +
                           static_cast<long long>(layout.rows) * (tile_height + layout.label_band_px) +
                           static_cast<long long>(layout.rows - 1) * layout.gap_px;
  if (width > kMaxImageSide || height > kMaxImageSide || width * height > static_cast<long long>(kMaxImagePixels))
    throw InvalidArgument("contact sheet: " + std::to_string(tile_count) + " tiles of " + std::to_string(tile_width) +
                          " x " + std::to_string(tile_height) + " in " + std::to_string(layout.columns) +
                          " columns make a " + std::to_string(width) + " x " + std::to_string(height) +
                          " sheet, beyond 16384 per side / 2^28 pixels");
  layout.width = static_cast<int>(width);
  layout.height = static_cast<int>(height);
  return layout;
}

ImageRGB compose_contact_sheet(const std::vector<ImageRGB>& tiles, const std::vector<std::string>& labels,
                               const std::string& title, int columns, Eigen::Array3f background,
                               Eigen::Array3f text_colour) {
  if (tiles.empty()) throw InvalidArgument("contact sheet: no tiles");
  if (labels.size() != tiles.size())
    throw InvalidArgument("contact sheet: " + std::to_string(labels.size()) + " labels for " +
                          std::to_string(tiles.size()) + " tiles");
  const int tile_width = tiles.front().width();
  const int tile_height = tiles.front().height();
  for (std::size_t i = 1; i < tiles.size(); ++i)
    if (tiles[i].width() != tile_width || tiles[i].height() != tile_height)
      throw InvalidArgument("contact sheet: tile " + std::to_string(i) + " is " + std::to_string(tiles[i].width()) +
                            " x " + std::to_string(tiles[i].height()) + ", tile 0 is " + std::to_string(tile_width) +
                            " x " + std::to_string(tile_height));
  const ContactSheetLayout layout =
      contact_sheet_layout(static_cast<int>(tiles.size()), tile_width, tile_height, columns, title);
  const TextRenderer& text = label_text();

  ImageRGB sheet(layout.width, layout.height, background);
  const std::size_t row_floats = 3 * static_cast<std::size_t>(tile_width);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const Eigen::Vector2i origin = layout.tile_origin(static_cast<int>(i));
    for (int y = 0; y < tile_height; ++y)
      std::memcpy(sheet.at(origin.x(), origin.y() + y).data(), tiles[i].at(0, y).data(), row_floats * sizeof(float));
    const std::string label = text.fit(labels[i], tile_width, layout.label_size_px);
    const int label_x = origin.x() + (tile_width - text.measure(label, layout.label_size_px).width) / 2;
    text.draw(sheet, label_x, layout.label_top(static_cast<int>(i)), label, layout.label_size_px, text_colour);
  }
  for (std::size_t line = 0; line < layout.title_lines.size(); ++line)
    text.draw(sheet, layout.margin_px, layout.margin_px + static_cast<int>(line) * layout.title_line_px,
              layout.title_lines[line], layout.title_size_px, text_colour);
  return sheet;
}

}  // namespace specshade
