#pragma once
// Showing CIE 1931 RGB images on a display, two ways:
//
// - Paper: as the paper did (PAPER.md §2). The normalised colours C̄ of eq. (4) go straight
//   to the display's primaries: "A device with N levels per channel shows round((N−1)·C̄),
//   clamped to 0…N−1" (its frame buffer: 512 × 320, 5 bits, N = 32). This is NOT
//   colorimetric: the CIE primaries (700 / 546.1 / 435.8 nm) are not a monitor's, so hues
//   and saturations differ from what the numbers mean. It reproduces the paper's pictures.
// - Colorimetric: CIE RGB -> XYZ (the CIE 1931 matrix) -> chromatic adaptation from the
//   adopted white (E by default; the scene's light in the commands) to D65 -> the display's
//   encoding by an OpenColorIO builtin display transform (a plain colorimetric encoding, no
//   tone mapping) -> 8 bits.
//
// Pixel buffers are row-major, top row first, width * height RGB triples.
//
// Precision: everything is double except the OpenColorIO step, whose CPU processor works in
// float. Measured in tests/display_test.cpp (DisplayColorimetric.OcioFloatMatchesDoubleReference,
// 5914 in-gamut colours): the float arithmetic adds at most 1.9e-6 to the encoded value (a
// channel at 0 of a bright colour: float XYZ leaves ~1.5e-7 in linear, times the toe's slope
// 12.9), 8.4e-7 on the power segment. Against our IEC 61966-2-1 srgb_encode the difference
// is 1.03e-5, mostly definition, not floats: OCIO's sRGB curve is the continuous form
// (linear segment slope 12.923 up to 0.0030399) instead of the standard's 12.92 up to
// 0.0031308, 9.8e-6 apart near the break. Both are far below an 8-bit step (3.9e-3); the 8-bit
// values agreed exactly on every test colour.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.hpp"
#include "spectral/colour/chromatic_adaptation.hpp"

namespace specshade {

enum class DisplayMode {
  Paper,         // the paper's direct display of C̄ on the device primaries
  Colorimetric,  // XYZ-correct display through OpenColorIO
};

// "paper" / "colorimetric". Throws InvalidArgument naming the accepted values.
DisplayMode parse_display_mode(std::string_view name);
std::string to_string(DisplayMode mode);

// Paper mode result. levels holds 3 * width * height values, R, G, B per pixel.
struct QuantisedImage {
  Image8 image;                       // round(level · 255 / (N − 1)), for viewing today
  std::vector<std::uint16_t> levels;  // the device's level per channel, 0 … N − 1
  std::size_t clipped_pixels = 0;     // pixels with a channel < 0, > 1 or NaN
};

// PAPER.md §2: level = round((N − 1) · C̄), clamped to 0 … N − 1, per channel; round is half
// away from zero (std::round), so C̄ = 0.5 with N = 32 gives round(15.5) = 16. A channel
// below 0 or above 1 clips (to 0 or N − 1) and counts its pixel as clipped; NaN shows as 0
// and counts too. Throws InvalidArgument unless 2 <= levels <= 65536, width, height >= 1 and
// the span holds width * height pixels.
QuantisedImage display_paper(std::span<const Eigen::Array3d> normalised_CIE_RGB, int width, int height,
                             int levels = 32);

// Colorimetric mode result.
struct DisplayedImage {
  Image8 image;  // quantise_8bit(v) of the display encoding v
  // Only with keep_float: the display's linear RGB (our double matrix, stored as float) and
  // OCIO's encoded output before clamping, 3 * width * height each; empty otherwise.
  std::vector<float> display_linear;
  std::vector<float> display_encoded;
  // Pixels whose display-linear RGB has a component < 0 or > 1 (beyond a 1e-6 tolerance for
  // rounding), plus non-finite pixels (shown black). max_gamut_excess is the largest
  // distance outside [0, 1] among the counted finite pixels (0 when there are none).
  std::size_t out_of_gamut_pixels = 0;
  double max_gamut_excess = 0.0;
};

// Displays accepted by display_colorimetric with the linked OpenColorIO: "srgb" (builtin
// "DISPLAY - CIE-XYZ-D65_to_sRGB"), and "display-p3" only when the library provides
// "DISPLAY - CIE-XYZ-D65_to_DisplayP3" (OpenColorIO 2.1 does not).
std::vector<std::string> colorimetric_display_names();

// CIE RGB (the grid's scale: E of value 1 has Y = 1) -> XYZ -> adapted from the adopted
// white to the display's white D65 (x, y) = (0.3127, 0.3290) with `adaptation` (None:
// unchanged) -> the display encoding by one OpenColorIO CPU processor (lossless optimisation,
// float) -> 8 bits. adopted_white_XYZ is the XYZ of the colour the viewer takes as white
// (only its chromaticity counts: it is scaled to Y = 1, so a white of Y = 1 in the image
// shows at the display's peak); the default is E, (1, 1, 1). Out of gamut is judged on our
// own double XYZ -> display-linear matrix (rgb_colour_space of the display). Throws
// InvalidArgument for an unknown display (listing the available ones), a bad size or an
// adopted white that is not finite with Y > 0, Error when OpenColorIO fails.
DisplayedImage display_colorimetric(std::span<const Eigen::Array3d> CIE_RGB, int width, int height,
                                    std::string_view display = "srgb",
                                    ChromaticAdaptation adaptation = ChromaticAdaptation::Bradford,
                                    bool keep_float = false,
                                    const Eigen::Vector3d& adopted_white_XYZ = Eigen::Vector3d::Ones());

}  // namespace specshade
