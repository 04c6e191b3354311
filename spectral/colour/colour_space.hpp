#pragma once
// Linear RGB colour spaces defined by primaries and white point, with the normalised primary
// matrix of SMPTE RP 177-1993 (colour-science's normalised_primary_matrix), a registry of
// common spaces, and the sRGB transfer function of IEC 61966-2-1:1999.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/colour/chromatic_adaptation.hpp"

namespace specshade {

struct RGBColourSpace {
  std::string name;
  Eigen::Vector2d primary_red_xy;
  Eigen::Vector2d primary_green_xy;
  Eigen::Vector2d primary_blue_xy;
  Eigen::Vector2d white_xy;
  Eigen::Matrix3d RGB_to_XYZ;  // linear RGB -> XYZ, columns are the primaries' XYZ
  Eigen::Matrix3d XYZ_to_RGB;  // its inverse
};

// SMPTE RP 177-1993: NPM = P diag(P^-1 W), P's columns the primaries' (x, y, 1 - x - y),
// W the white's XYZ with Y = 1, so NPM (1, 1, 1) = W. Throws InvalidArgument when the
// primaries are collinear, a chromaticity is not finite or the white has y <= 0.
Eigen::Matrix3d normalised_primary_matrix(const Eigen::Vector2d& red_xy, const Eigen::Vector2d& green_xy,
                                          const Eigen::Vector2d& blue_xy, const Eigen::Vector2d& white_xy);

// A space whose matrices are the normalised primary matrix and its inverse.
RGBColourSpace make_rgb_colour_space(std::string name, const Eigen::Vector2d& red_xy, const Eigen::Vector2d& green_xy,
                                     const Eigen::Vector2d& blue_xy, const Eigen::Vector2d& white_xy);

// Registered spaces (linear, no transfer function):
//   "cie-rgb"    CIE 1931 RGB (700 / 546.1 / 435.8 nm primaries), white E. Its RGB_to_XYZ is
//                the CIE 1931 matrix [[0.49, 0.31, 0.20], [0.17697, 0.81240, 0.01063],
//                [0.00, 0.01, 0.99]] exactly (rows sum to 1: RGB (1, 1, 1) is E at Y = 1).
//   "srgb"       IEC 61966-2-1 (ITU-R BT.709 primaries), D65 (0.3127, 0.3290)
//   "rec709"     ITU-R BT.709-6: same primaries, white and matrices as "srgb"
//   "display-p3" DCI-P3 primaries (SMPTE EG 432-1), D65
//   "rec2020"    ITU-R BT.2020-2, D65
//   "acescg"     ACES AP1 (S-2014-004), ACES white (0.32168, 0.33767)
//   "aces2065-1" ACES AP0 (SMPTE ST 2065-1), ACES white
//   "xyz"        CIE XYZ itself: identity matrices, white E
// Throws InvalidArgument listing the names when name is not one of them.
const RGBColourSpace& rgb_colour_space(std::string_view name);
std::vector<std::string> rgb_colour_space_names();

// RGB of XYZ in space. With illuminant_white_XYZ, XYZ is first adapted (method) from that
// white to the space's white; only the whites' chromaticities matter (both are taken at
// Y = 1), so the scale of XYZ is kept. Throws InvalidArgument for non-finite input or an
// illuminant white with Y <= 0.
Eigen::Vector3d XYZ_to_RGB(const Eigen::Vector3d& XYZ, const RGBColourSpace& space,
                           const std::optional<Eigen::Vector3d>& illuminant_white_XYZ = std::nullopt,
                           ChromaticAdaptation method = ChromaticAdaptation::Bradford);
// XYZ of linear RGB in space; with illuminant_white_XYZ, the result is adapted from the
// space's white to that white (the inverse of XYZ_to_RGB with the same arguments).
Eigen::Vector3d RGB_to_XYZ(const Eigen::Vector3d& RGB, const RGBColourSpace& space,
                           const std::optional<Eigen::Vector3d>& illuminant_white_XYZ = std::nullopt,
                           ChromaticAdaptation method = ChromaticAdaptation::Bradford);

// sRGB transfer function, IEC 61966-2-1:1999: encode (linear -> non-linear)
// 12.92 L for L <= 0.0031308, else 1.055 L^(1/2.4) - 0.055; decode V / 12.92 for
// V <= 0.04045, else ((V + 0.055) / 1.055)^2.4. The linear segments extend to negative
// values. Throws InvalidArgument for a non-finite value.
double srgb_encode(double linear);
double srgb_decode(double encoded);

}  // namespace specshade
