#include "spectral/colour/colour_space.hpp"

#include <Eigen/LU>
#include <cmath>
#include <utility>

#include "spectral/colour/colour_models.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

Eigen::Vector3d xyz_column(const Eigen::Vector2d& xy) { return Eigen::Vector3d(xy.x(), xy.y(), 1.0 - xy.x() - xy.y()); }

// Functions rather than globals: the registry may be built during another file's static
// initialisation.
Eigen::Vector2d white_E_xy() { return Eigen::Vector2d(1.0 / 3.0, 1.0 / 3.0); }
// ACES white, SMPTE ST 2065-1 / S-2014-004 (close to D60).
Eigen::Vector2d white_ACES_xy() { return Eigen::Vector2d(0.32168, 0.33767); }

RGBColourSpace cie_rgb() {
  // Primaries as colour-science's 'CIE RGB' space (chromaticities of 700, 546.1, 435.8 nm).
  RGBColourSpace space = make_rgb_colour_space("cie-rgb", Eigen::Vector2d(0.734742840005998, 0.265257159994002),
                                               Eigen::Vector2d(0.273779033824340, 0.717477700256491),
                                               Eigen::Vector2d(0.166555696290999, 0.008847848938569), white_E_xy());
  // CIE 1931 RGB -> XYZ (CIE 1931; Fairman, Brill & Hemmendinger 1997). Each row sums to 1,
  // so RGB (1, 1, 1) is the equal-energy white E at Y = 1. The colour-matching functions
  // relate by the same matrix over 0.17697 (x̄ = M r̄ / 0.17697, colour-science's
  // RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs), which is a change of luminance unit only.
  Eigen::Matrix3d m;
  m << 0.49, 0.31, 0.20,
       0.17697, 0.81240, 0.01063,
       0.00, 0.01, 0.99;
  space.RGB_to_XYZ = m;
  space.XYZ_to_RGB = space.RGB_to_XYZ.inverse();
  return space;
}

RGBColourSpace xyz_space() {
  RGBColourSpace space{"xyz", Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.0, 0.0),
                       white_E_xy(), Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  return space;
}

std::vector<RGBColourSpace> build_registry() {
  using V = Eigen::Vector2d;
  const V d65 = D65_xy();
  std::vector<RGBColourSpace> spaces;
  spaces.push_back(cie_rgb());
  // IEC 61966-2-1:1999, whose primaries and white are those of ITU-R BT.709-6 items 1.3-1.4.
  spaces.push_back(make_rgb_colour_space("srgb", V(0.64, 0.33), V(0.30, 0.60), V(0.15, 0.06), d65));
  spaces.push_back(make_rgb_colour_space("rec709", V(0.64, 0.33), V(0.30, 0.60), V(0.15, 0.06), d65));
  // SMPTE EG 432-1:2010 (DCI-P3 primaries) with D65, as Apple's Display P3.
  spaces.push_back(make_rgb_colour_space("display-p3", V(0.680, 0.320), V(0.265, 0.690), V(0.150, 0.060), d65));
  // ITU-R BT.2020-2 Table 3.
  spaces.push_back(make_rgb_colour_space("rec2020", V(0.708, 0.292), V(0.170, 0.797), V(0.131, 0.046), d65));
  // Academy S-2014-004 (ACEScg), AP1.
  spaces.push_back(make_rgb_colour_space("acescg", V(0.713, 0.293), V(0.165, 0.830), V(0.128, 0.044), white_ACES_xy()));
  // SMPTE ST 2065-1:2012 / Academy TB-2014-004 (ACES2065-1), AP0.
  spaces.push_back(make_rgb_colour_space("aces2065-1", V(0.7347, 0.2653), V(0.0, 1.0), V(0.0001, -0.0770), white_ACES_xy()));
  spaces.push_back(xyz_space());
  return spaces;
}

const std::vector<RGBColourSpace>& registry() {
  static const std::vector<RGBColourSpace> spaces = build_registry();
  return spaces;
}

// Matrix adapting XYZ from illuminant_white_XYZ to the space's white, both at Y = 1.
Eigen::Matrix3d adaptation_to_space(const Eigen::Vector3d& illuminant_white_XYZ, const RGBColourSpace& space,
                                    ChromaticAdaptation method, const char* what) {
  if (!illuminant_white_XYZ.allFinite() || !(illuminant_white_XYZ.y() > 0.0))
    throw InvalidArgument(std::string(what) + ": illuminant white XYZ must be finite with Y > 0");
  return chromatic_adaptation_matrix(illuminant_white_XYZ / illuminant_white_XYZ.y(), xy_to_XYZ(space.white_xy, 1.0),
                                     method);
}

}  // namespace

Eigen::Matrix3d normalised_primary_matrix(const Eigen::Vector2d& red_xy, const Eigen::Vector2d& green_xy,
                                          const Eigen::Vector2d& blue_xy, const Eigen::Vector2d& white_xy) {
  if (!red_xy.allFinite() || !green_xy.allFinite() || !blue_xy.allFinite() || !white_xy.allFinite())
    throw InvalidArgument("normalised_primary_matrix: non-finite chromaticity");
  if (!(white_xy.y() > 0.0))
    throw InvalidArgument("normalised_primary_matrix: white point y must be > 0, got " + std::to_string(white_xy.y()));
  Eigen::Matrix3d P;
  P << xyz_column(red_xy), xyz_column(green_xy), xyz_column(blue_xy);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(P);
  if (!lu.isInvertible()) throw InvalidArgument("normalised_primary_matrix: primaries are collinear");
  const Eigen::Vector3d W = xy_to_XYZ(white_xy, 1.0);
  const Eigen::Vector3d C = lu.solve(W);
  return P * C.asDiagonal();
}

RGBColourSpace make_rgb_colour_space(std::string name, const Eigen::Vector2d& red_xy, const Eigen::Vector2d& green_xy,
                                     const Eigen::Vector2d& blue_xy, const Eigen::Vector2d& white_xy) {
  const Eigen::Matrix3d npm = normalised_primary_matrix(red_xy, green_xy, blue_xy, white_xy);
  const Eigen::Matrix3d inverse = npm.inverse();
  if (!inverse.allFinite()) throw InvalidArgument("make_rgb_colour_space: singular primary matrix for " + name);
  return RGBColourSpace{std::move(name), red_xy, green_xy, blue_xy, white_xy, npm, inverse};
}

const RGBColourSpace& rgb_colour_space(std::string_view name) {
  for (const RGBColourSpace& space : registry())
    if (space.name == name) return space;
  std::string names;
  for (const RGBColourSpace& space : registry()) names += (names.empty() ? "" : ", ") + space.name;
  throw InvalidArgument("unknown RGB colour space \"" + std::string(name) + "\"; expected one of " + names);
}

std::vector<std::string> rgb_colour_space_names() {
  std::vector<std::string> names;
  for (const RGBColourSpace& space : registry()) names.push_back(space.name);
  return names;
}

Eigen::Vector3d XYZ_to_RGB(const Eigen::Vector3d& XYZ, const RGBColourSpace& space,
                           const std::optional<Eigen::Vector3d>& illuminant_white_XYZ, ChromaticAdaptation method) {
  if (!XYZ.allFinite()) throw InvalidArgument("XYZ_to_RGB: non-finite XYZ");
  if (!illuminant_white_XYZ) return space.XYZ_to_RGB * XYZ;
  return space.XYZ_to_RGB * (adaptation_to_space(*illuminant_white_XYZ, space, method, "XYZ_to_RGB") * XYZ);
}

Eigen::Vector3d RGB_to_XYZ(const Eigen::Vector3d& RGB, const RGBColourSpace& space,
                           const std::optional<Eigen::Vector3d>& illuminant_white_XYZ, ChromaticAdaptation method) {
  if (!RGB.allFinite()) throw InvalidArgument("RGB_to_XYZ: non-finite RGB");
  const Eigen::Vector3d XYZ = space.RGB_to_XYZ * RGB;
  if (!illuminant_white_XYZ) return XYZ;
  const Eigen::Vector3d white = *illuminant_white_XYZ;
  if (!white.allFinite() || !(white.y() > 0.0))
    throw InvalidArgument("RGB_to_XYZ: illuminant white XYZ must be finite with Y > 0");
  return chromatic_adaptation_matrix(xy_to_XYZ(space.white_xy, 1.0), white / white.y(), method) * XYZ;
}

double srgb_encode(double linear) {
  if (!std::isfinite(linear)) throw InvalidArgument("srgb_encode: non-finite value");
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

double srgb_decode(double encoded) {
  if (!std::isfinite(encoded)) throw InvalidArgument("srgb_decode: non-finite value");
  const double linear = encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
  if (!std::isfinite(linear)) throw InvalidArgument("srgb_decode: value " + std::to_string(encoded) + " overflows");
  return linear;
}

}  // namespace specshade
