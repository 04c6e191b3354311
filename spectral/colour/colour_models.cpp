#include "spectral/colour/colour_models.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "spectral/errors.hpp"

namespace specshade {

namespace {

template <typename Vector>
void require_finite(const Vector& v, const char* what) {
  if (!v.allFinite()) throw InvalidArgument(std::string(what) + ": non-finite component");
}

void require_white(const Eigen::Vector3d& white_XYZ, const char* what) {
  require_finite(white_XYZ, what);
  if (!(white_XYZ.array() > 0.0).all())
    throw InvalidArgument(std::string(what) + ": reference white XYZ must have every component > 0");
}

// CIE 015:2018: f(t) = t^(1/3) for t > epsilon, (kappa t + 16) / 116 otherwise.
double lab_f(double t) { return t > kCIE_epsilon ? std::cbrt(t) : (kCIE_kappa * t + 16.0) / 116.0; }

// Inverse of lab_f: f^3 when f^3 > epsilon, (116 f - 16) / kappa otherwise (Lindbloom).
double lab_f_inverse(double f) {
  const double f3 = f * f * f;
  return f3 > kCIE_epsilon ? f3 : (116.0 * f - 16.0) / kCIE_kappa;
}

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

// Projective map shared by the UCS conversions: (p x, q y) / (r x + s y + t).
Eigen::Vector2d projective(const Eigen::Vector2d& c, double p, double q, double r, double s, double t,
                           const char* what) {
  require_finite(c, what);
  const double d = r * c.x() + s * c.y() + t;
  const Eigen::Vector2d result(p * c.x() / d, q * c.y() / d);
  if (d == 0.0 || !result.allFinite())
    throw InvalidArgument(std::string(what) + ": chromaticity (" + std::to_string(c.x()) + ", " +
                          std::to_string(c.y()) + ") is at infinity of the UCS projection");
  return result;
}

}  // namespace

Eigen::Vector3d XYZ_to_xyY(const Eigen::Vector3d& XYZ, const Eigen::Vector2d& black_xy) {
  const Eigen::Vector2d xy = XYZ_to_xy(XYZ, black_xy);
  return Eigen::Vector3d(xy.x(), xy.y(), XYZ.y());
}

Eigen::Vector3d xyY_to_XYZ(const Eigen::Vector3d& xyY) {
  require_finite(xyY, "xyY_to_XYZ");
  const double x = xyY.x(), y = xyY.y(), Y = xyY.z();
  if (y == 0.0) return Eigen::Vector3d(0.0, Y, 0.0);
  const Eigen::Vector3d XYZ(x * Y / y, Y, (1.0 - x - y) * Y / y);
  if (!XYZ.allFinite()) throw InvalidArgument("xyY_to_XYZ: y = " + std::to_string(y) + " too small, X or Z overflows");
  return XYZ;
}

Eigen::Vector2d XYZ_to_xy(const Eigen::Vector3d& XYZ, const Eigen::Vector2d& black_xy) {
  require_finite(XYZ, "XYZ_to_xy");
  require_finite(black_xy, "XYZ_to_xy: black_xy");
  const double sum = XYZ.sum();
  if (sum == 0.0) return black_xy;
  const Eigen::Vector2d xy(XYZ.x() / sum, XYZ.y() / sum);
  // A sum so close to 0 that the quotients overflow is reported as black too.
  return xy.allFinite() ? xy : black_xy;
}

Eigen::Vector3d xy_to_XYZ(const Eigen::Vector2d& xy, double Y) {
  return xyY_to_XYZ(Eigen::Vector3d(xy.x(), xy.y(), Y));
}

Eigen::Vector3d XYZ_to_Lab(const Eigen::Vector3d& XYZ, const Eigen::Vector3d& white_XYZ) {
  require_finite(XYZ, "XYZ_to_Lab");
  require_white(white_XYZ, "XYZ_to_Lab");
  const double fx = lab_f(XYZ.x() / white_XYZ.x());
  const double fy = lab_f(XYZ.y() / white_XYZ.y());
  const double fz = lab_f(XYZ.z() / white_XYZ.z());
  return Eigen::Vector3d(116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz));
}

Eigen::Vector3d Lab_to_XYZ(const Eigen::Vector3d& Lab, const Eigen::Vector3d& white_XYZ) {
  require_finite(Lab, "Lab_to_XYZ");
  require_white(white_XYZ, "Lab_to_XYZ");
  const double L = Lab.x();
  const double fy = (L + 16.0) / 116.0;
  const double fx = fy + Lab.y() / 500.0;
  const double fz = fy - Lab.z() / 200.0;
  // Y from L directly on the linear segment (L <= kappa epsilon = 8), Lindbloom.
  const double yr = L > 8.0 ? fy * fy * fy : L / kCIE_kappa;
  const Eigen::Vector3d XYZ(lab_f_inverse(fx) * white_XYZ.x(), yr * white_XYZ.y(), lab_f_inverse(fz) * white_XYZ.z());
  if (!XYZ.allFinite()) throw InvalidArgument("Lab_to_XYZ: L*a*b* too large, XYZ overflows");
  return XYZ;
}

Eigen::Vector3d Lab_to_LCHab(const Eigen::Vector3d& Lab) {
  require_finite(Lab, "Lab_to_LCHab");
  const double a = Lab.y(), b = Lab.z();
  const double C = std::hypot(a, b);
  double h = (a == 0.0 && b == 0.0) ? 0.0 : std::atan2(b, a) * kDegreesPerRadian;
  if (h < 0.0) h += 360.0;
  if (h >= 360.0) h -= 360.0;  // -tiny + 360 rounds to 360
  return Eigen::Vector3d(Lab.x(), C, h + 0.0);  // + 0.0 turns -0 into +0
}

Eigen::Vector3d LCHab_to_Lab(const Eigen::Vector3d& LCHab) {
  require_finite(LCHab, "LCHab_to_Lab");
  const double h = LCHab.z() / kDegreesPerRadian;
  return Eigen::Vector3d(LCHab.x(), LCHab.y() * std::cos(h), LCHab.y() * std::sin(h));
}

Eigen::Vector2d XYZ_to_UCS_uv(const Eigen::Vector3d& XYZ, const Eigen::Vector2d& black_xy) {
  require_finite(XYZ, "XYZ_to_UCS_uv");
  const double d = XYZ.x() + 15.0 * XYZ.y() + 3.0 * XYZ.z();
  if (d != 0.0) {
    const Eigen::Vector2d uv(4.0 * XYZ.x() / d, 6.0 * XYZ.y() / d);
    if (uv.allFinite()) return uv;
  }
  return xy_to_UCS_uv(black_xy);
}

Eigen::Vector2d XYZ_to_Luv_uv(const Eigen::Vector3d& XYZ, const Eigen::Vector2d& black_xy) {
  require_finite(XYZ, "XYZ_to_Luv_uv");
  const double d = XYZ.x() + 15.0 * XYZ.y() + 3.0 * XYZ.z();
  if (d != 0.0) {
    const Eigen::Vector2d uv(4.0 * XYZ.x() / d, 9.0 * XYZ.y() / d);
    if (uv.allFinite()) return uv;
  }
  return xy_to_Luv_uv(black_xy);
}

Eigen::Vector2d xy_to_UCS_uv(const Eigen::Vector2d& xy) {
  return projective(xy, 4.0, 6.0, -2.0, 12.0, 3.0, "xy_to_UCS_uv");
}

Eigen::Vector2d UCS_uv_to_xy(const Eigen::Vector2d& uv) {
  return projective(uv, 3.0, 2.0, 2.0, -8.0, 4.0, "UCS_uv_to_xy");
}

Eigen::Vector2d xy_to_Luv_uv(const Eigen::Vector2d& xy) {
  return projective(xy, 4.0, 9.0, -2.0, 12.0, 3.0, "xy_to_Luv_uv");
}

Eigen::Vector2d Luv_uv_to_xy(const Eigen::Vector2d& uv_prime) {
  return projective(uv_prime, 9.0, 4.0, 6.0, -16.0, 12.0, "Luv_uv_to_xy");
}

}  // namespace specshade
