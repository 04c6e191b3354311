#pragma once
// Colorimetric representations derived from CIE XYZ tristimulus values (CIE 015:2018):
// chromaticity xy / xyY, CIE 1976 L*a*b* (CIELAB) and its cylindrical form L*C*h,
// CIE 1960 UCS uv and CIE 1976 UCS u'v'. Names follow colour-science
// (XYZ_to_xyY, XYZ_to_Lab, Lab_to_LCHab, xy_to_UCS_uv, xy_to_Luv_uv, ...).
//
// Every function accepts any finite input and returns finite values; a non-finite input
// throws InvalidArgument. Where a formula divides by zero the result is defined below
// (black -> the fallback chromaticity, y = 0 -> X = Z = 0).

#include <Eigen/Core>

namespace specshade {

// Chromaticity of CIE illuminant D65, CIE 1931 2° observer, as tabulated to 4 decimals in
// CIE 015:2018 (colour-science's CCS_ILLUMINANTS D65). The default chromaticity reported for black.
inline Eigen::Vector2d D65_xy() { return Eigen::Vector2d(0.3127, 0.3290); }

// Constants of the CIE L*a*b* / L*u*v* lightness function as exact rationals (CIE 015:2018
// CIELAB; Lindbloom, "A Continuity Study of the CIE L* Function"):
// epsilon = (6/29)^3, kappa = (29/3)^3, and kappa * epsilon = 8.
inline constexpr double kCIE_epsilon = 216.0 / 24389.0;
inline constexpr double kCIE_kappa = 24389.0 / 27.0;

// xyY = (X/(X+Y+Z), Y/(X+Y+Z), Y) (CIE 015:2018). When X+Y+Z = 0 (black), xy is
// black_xy (D65 by default) and Y = 0.
Eigen::Vector3d XYZ_to_xyY(const Eigen::Vector3d& XYZ, const Eigen::Vector2d& black_xy = D65_xy());
// XYZ = (x Y / y, Y, (1 - x - y) Y / y). When y = 0, X = Z = 0 and Y is kept (colour-science's
// convention).
Eigen::Vector3d xyY_to_XYZ(const Eigen::Vector3d& xyY);

// Chromaticity xy of XYZ; black_xy when X+Y+Z = 0.
Eigen::Vector2d XYZ_to_xy(const Eigen::Vector3d& XYZ, const Eigen::Vector2d& black_xy = D65_xy());
// XYZ of chromaticity xy at luminance Y (1 by default: the usual normalised white).
Eigen::Vector3d xy_to_XYZ(const Eigen::Vector2d& xy, double Y = 1.0);

// CIE 1976 L*a*b* (CIE 015:2018) relative to white_XYZ (same scale as XYZ, every
// component > 0). f(t) = cbrt(t) for t > epsilon, else (kappa t + 16) / 116; the linear
// segment also covers negative t, so XYZ outside the spectrum locus (e.g. Y < 0) is defined.
// The white itself maps to (100, 0, 0) exactly.
Eigen::Vector3d XYZ_to_Lab(const Eigen::Vector3d& XYZ, const Eigen::Vector3d& white_XYZ);
// Inverse of XYZ_to_Lab (Lindbloom, "Lab to XYZ"), same white.
Eigen::Vector3d Lab_to_XYZ(const Eigen::Vector3d& Lab, const Eigen::Vector3d& white_XYZ);

// (L*, C*ab, h_ab) with C = hypot(a, b) and h = atan2(b, a) in degrees in [0, 360)
// (CIE 015:2018); h = 0 when a = b = 0.
Eigen::Vector3d Lab_to_LCHab(const Eigen::Vector3d& Lab);
// (L*, C cos h, C sin h), h in degrees (any finite value).
Eigen::Vector3d LCHab_to_Lab(const Eigen::Vector3d& LCHab);

// CIE 1960 UCS: u = 4X / (X + 15Y + 3Z), v = 6Y / (X + 15Y + 3Z) (CIE 1960 UCS,
// v = 2/3 v'). When the denominator is 0 (black) the result is the uv of black_xy.
Eigen::Vector2d XYZ_to_UCS_uv(const Eigen::Vector3d& XYZ, const Eigen::Vector2d& black_xy = D65_xy());
// CIE 1976 UCS: u' = 4X / (X + 15Y + 3Z), v' = 9Y / (X + 15Y + 3Z) (CIE 015:2018).
Eigen::Vector2d XYZ_to_Luv_uv(const Eigen::Vector3d& XYZ, const Eigen::Vector2d& black_xy = D65_xy());

// xy <-> CIE 1960 uv: u = 4x / (-2x + 12y + 3), v = 6y / (-2x + 12y + 3);
// x = 3u / (2u - 8v + 4), y = 2v / (2u - 8v + 4). A zero denominator (a point at infinity of
// the projective map, far outside any real chromaticity) throws InvalidArgument.
Eigen::Vector2d xy_to_UCS_uv(const Eigen::Vector2d& xy);
Eigen::Vector2d UCS_uv_to_xy(const Eigen::Vector2d& uv);
// xy <-> CIE 1976 u'v': u' = 4x / (-2x + 12y + 3), v' = 9y / (-2x + 12y + 3);
// x = 9u' / (6u' - 16v' + 12), y = 4v' / (6u' - 16v' + 12). Zero denominators throw.
Eigen::Vector2d xy_to_Luv_uv(const Eigen::Vector2d& xy);
Eigen::Vector2d Luv_uv_to_xy(const Eigen::Vector2d& uv_prime);

}  // namespace specshade
