#pragma once
// False-colour images of a per-pixel scalar (e.g. ΔE00) with the perceptually uniform
// colour map viridis (S. van der Walt & N. Smith, matplotlib 1.5, 2015; data CC0), and the
// same with a labelled colour bar.
//
// The colour map is 32 of the 256 entries of matplotlib's viridis table (_viridis_data in
// lib/matplotlib/_cm_listed.py, entries round(255 k / 31)), linearly interpolated in
// sRGB-encoded values; it stays within 0.0065 (under 2/255) of the full table.
//
// The images hold sRGB-encoded display values in [0, 1] (not linear light): for
// HtmlReport::add_image, or multiplied by 255 and rounded for an 8-bit PNG.

#include <Eigen/Core>
#include <span>
#include <string>

#include "image/image.hpp"

namespace specshade {

// viridis at t in [0, 1] (t is clamped; NaN gives the colour at 0), sRGB-encoded.
Eigen::Array3f viridis(double t);

// The colour of pixels whose value is NaN ("no data"): mid grey.
inline Eigen::Array3f heat_map_no_data_colour() { return Eigen::Array3f::Constant(0.5f); }

// values (width x height, row-major from the top row) mapped by viridis(value / max_value):
// 0 and below give the first colour, max_value and above (and +infinity) the last; NaN gives
// heat_map_no_data_colour(). Throws InvalidArgument for a bad size, values.size() !=
// width * height, or max_value not finite and > 0.
ImageRGB heat_map(std::span<const double> values, int width, int height, double max_value);

// heat_map with, on its right, a vertical colour bar from 0 (bottom) to max_value (top),
// ticks at round values (nice_numbers.hpp: 0 2 4 6 8 10 for 10), and `label` (e.g. "dE00") above it, drawn in the label font
// (image/text_renderer.hpp) on white. The heat map keeps its pixels at the top left; the image is taller than
// `height` (white below the map) when the bar needs more room. Same errors as heat_map.
ImageRGB heat_map_with_colour_bar(std::span<const double> values, int width, int height, double max_value,
                                  const std::string& label);

}  // namespace specshade
