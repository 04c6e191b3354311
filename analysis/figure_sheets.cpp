#include "analysis/figure_sheets.hpp"

#include <string>
#include <utility>
#include <vector>

#include "analysis/adopted_white.hpp"
#include "image/contact_sheet.hpp"

namespace specshade {

namespace {

std::vector<Eigen::Array3d> pixels_of(const ImageRGB& image) {
  std::vector<Eigen::Array3d> pixels(image.pixel_count());
  const float* data = image.data();
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = Eigen::Array3d(data[3 * i], data[3 * i + 1], data[3 * i + 2]);
  return pixels;
}

}  // namespace

ImageRGB displayed_image(const DisplayedRender& shown) { return display_values(shown.image); }

DisplayedRender display_render(const ImageRGB& cie_rgb, const Scene& scene, const DisplaySettings& settings) {
  const auto pixels = pixels_of(cie_rgb);
  if (settings.mode == DisplayMode::Paper) {
    auto q = display_paper(pixels, cie_rgb.width(), cie_rgb.height(), settings.levels);
    return {std::move(q.image), q.clipped_pixels};
  }
  auto d = display_colorimetric(pixels, cie_rgb.width(), cie_rgb.height(), settings.display, settings.adaptation, false,
                                adopted_white_XYZ(scene, settings.adopted_white));
  return {std::move(d.image), d.out_of_gamut_pixels};
}

FigureSheet render_figure_sheet(const PaperFigure& figure, const RenderOptions& options,
                                const DisplaySettings& settings) {
  std::vector<ImageRGB> linear_tiles, display_tiles;
  std::vector<std::string> labels;
  std::size_t clipped = 0;
  for (const FigureTile& tile : figure.tiles) {
    Render r = render(tile.scene, options);
    const DisplayedRender shown = display_render(r.cie_rgb, tile.scene, settings);
    clipped += shown.clipped_pixels;
    display_tiles.push_back(displayed_image(shown));
    linear_tiles.push_back(std::move(r.cie_rgb));
    labels.push_back(tile.label);
  }
  const Eigen::Array3f black = Eigen::Array3f::Zero(), white = Eigen::Array3f::Ones();
  ImageRGB linear = compose_contact_sheet(linear_tiles, labels, figure.title, figure.columns, black, white);
  const ImageRGB shown = compose_contact_sheet(display_tiles, labels, figure.title, figure.columns, black, white);
  DisplayedRender display{quantise_8bit(shown), clipped};
  return {std::move(linear), std::move(display), clipped};
}

}  // namespace specshade
