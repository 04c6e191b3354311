#pragma once
// Renders and shows images: a render's CIE RGB through a display mode (display.hpp), and the
// paper's figures as labelled contact sheets, both as display bytes (for PNG) and as linear
// C̄ values (for EXR).

#include <cstddef>
#include <string>

#include "image/display.hpp"
#include "image/image.hpp"
#include "analysis/paper_figures.hpp"
#include "shading/render/renderer.hpp"

namespace specshade {

struct DisplaySettings {
  DisplayMode mode = DisplayMode::Paper;
  int levels = 32;              // paper mode: levels per channel (5 bits)
  std::string display = "srgb"; // colorimetric mode: the OCIO display
  // Colorimetric mode: the white the viewer is adapted to, "light" (each scene's main light)
  // or an illuminant name (adopted_white.hpp), and the chromatic adaptation that takes it to
  // the display's white.
  std::string adopted_white = "light";
  ChromaticAdaptation adaptation = ChromaticAdaptation::Bradford;
};

struct DisplayedRender {
  Image8 image;
  std::size_t clipped_pixels = 0;  // paper: clipped to 0…N−1; colorimetric: outside the display gamut
};

// A render of `scene` shown through settings (the scene gives the adopted white "light").
DisplayedRender display_render(const ImageRGB& cie_rgb, const Scene& scene, const DisplaySettings& settings);

// The display bytes as an image of values 0…1 (for composing and for reports).
ImageRGB displayed_image(const DisplayedRender& shown);

struct FigureSheet {
  ImageRGB linear;     // C̄ tiles composed, labels drawn at value 1
  DisplayedRender display;
  std::size_t clipped_pixels = 0;
};

FigureSheet render_figure_sheet(const PaperFigure& figure, const RenderOptions& options,
                                const DisplaySettings& settings);

}  // namespace specshade
