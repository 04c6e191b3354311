#pragma once
// PNG output of the report's charts: a rasteriser for the SVG that report/svg_plot.hpp writes
// (and only that: it is not a general SVG renderer). It draws, in document order, <rect>,
// <line>, <polyline>, <polygon> (even-odd fill) and <circle> with fill, stroke, stroke-width
// and stroke-dasharray (inherited from <g>), nested <svg> (positioned by x, y, clipped to
// width x height), and <text> (x, y at the baseline; text-anchor; font-size; bold; the
// y-axis label's translate(...) rotate(-90)) in the labels' font (image/text_renderer.hpp).
// Colours are #rrggbb (or #rgb), white, black or none. Edges are anti-aliased by coverage
// (lines: distance to the segment; fills: 4 sub-rows per pixel row, exact along x) and
// composited over the pixels in sRGB-encoded values, as browsers composite.
// <title> (tooltips) is skipped.

#include <string>

#include "image/image.hpp"

namespace specshade {

// The SVG as an image of sRGB-encoded display values in [0, 1], its width x height (the root
// element's width and height attributes) times scale (1..4). Throws InvalidArgument for
// another element, colour or transform, or malformed markup.
ImageRGB rasterise_svg_plot(const std::string& svg, int scale = 1);

}  // namespace specshade
