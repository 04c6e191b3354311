#include "spectral/colour/cam02_ucs.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "spectral/errors.hpp"

namespace specshade {

namespace {

// The CAT02 and Hunt-Pointer-Estevez matrices of CIE 159:2004.
const Eigen::Matrix3d& M_CAT02() {
  static const Eigen::Matrix3d m = (Eigen::Matrix3d() << 0.7328, 0.4296, -0.1624,  //
                                    -0.7036, 1.6975, 0.0061,                      //
                                    0.0030, 0.0136, 0.9834)
                                       .finished();
  return m;
}

// M_HPE · M_CAT02⁻¹, taking the adapted CAT02 responses to HPE cone responses.
const Eigen::Matrix3d& M_HPE_CAT02_inverse() {
  static const Eigen::Matrix3d m = [] {
    const Eigen::Matrix3d hpe = (Eigen::Matrix3d() << 0.38971, 0.68898, -0.07868,  //
                                 -0.22981, 1.18340, 0.04641,                      //
                                 0.00000, 0.00000, 1.00000)
                                    .finished();
    return Eigen::Matrix3d(hpe * M_CAT02().inverse());
  }();
  return m;
}

// Post-adaptation non-linear compression, odd in its argument (CIE 159 uses |R'| and the
// sign of R' for negative responses) so that every stimulus stays finite.
double compress(double F_L, double value) {
  const double p = std::pow(F_L * std::abs(value) / 100.0, 0.42);
  return std::copysign(400.0 * p / (27.13 + p), value) + 0.1;
}

Eigen::Vector3d compressed(double F_L, const Eigen::Vector3d& RGB_p) {
  return {compress(F_L, RGB_p.x()), compress(F_L, RGB_p.y()), compress(F_L, RGB_p.z())};
}

// Achromatic response A.
double achromatic(const Eigen::Vector3d& RGB_a, double N_bb) {
  return (2.0 * RGB_a.x() + RGB_a.y() + RGB_a.z() / 20.0 - 0.305) * N_bb;
}

// Hue quadrature H from the unique hues (h_i, e_i, H_i) tabulated in CIE 159.
double hue_quadrature(double h_deg) {
  constexpr double h_i[] = {20.14, 90.00, 164.25, 237.53, 380.14};
  constexpr double e_i[] = {0.8, 0.7, 1.0, 1.2, 0.8};
  constexpr double H_i[] = {0.0, 100.0, 200.0, 300.0, 400.0};
  const double hp = h_deg < h_i[0] ? h_deg + 360.0 : h_deg;
  int i = 0;
  while (i < 3 && hp >= h_i[i + 1]) ++i;
  const double a = (hp - h_i[i]) / e_i[i];
  const double b = (h_i[i + 1] - hp) / e_i[i + 1];
  return H_i[i] + 100.0 * a / (a + b);
}

}  // namespace

CIECAM02::CIECAM02(const CIECAM02ViewingConditions& conditions) : conditions_(conditions) {
  const auto& c = conditions_;
  if (!c.XYZ_w.allFinite() || !(c.XYZ_w.minCoeff() > 0.0))
    throw InvalidArgument("CIECAM02: the white's XYZ must be finite and positive");
  if (!std::isfinite(c.L_A_cdm2) || !(c.L_A_cdm2 > 0.0))
    throw InvalidArgument("CIECAM02: the adapting luminance L_A must be finite and > 0 cd/m², got " +
                          std::to_string(c.L_A_cdm2));
  if (!std::isfinite(c.Y_b) || !(c.Y_b > 0.0))
    throw InvalidArgument("CIECAM02: the background's Y_b must be finite and > 0, got " + std::to_string(c.Y_b));
  if (!std::isfinite(c.surround.F) || !std::isfinite(c.surround.c) || !std::isfinite(c.surround.N_c) ||
      !(c.surround.c > 0.0))
    throw InvalidArgument("CIECAM02: non-finite surround parameters");
  const double L_A = c.L_A_cdm2;
  const double Y_w = c.XYZ_w.y();
  // Degree of adaptation.
  D_ = c.D ? *c.D : c.surround.F * (1.0 - (1.0 / 3.6) * std::exp((-L_A - 42.0) / 92.0));
  if (!(D_ >= 0.0 && D_ <= 1.0)) throw InvalidArgument("CIECAM02: the degree of adaptation D must be within [0, 1]");
  const Eigen::Vector3d RGB_w = M_CAT02() * c.XYZ_w;
  if (!(RGB_w.minCoeff() > 0.0)) throw InvalidArgument("CIECAM02: the white has a non-positive CAT02 response");
  D_RGB_ = (Y_w * D_ / RGB_w.array() + 1.0 - D_).matrix();  // von Kries gains: R_c = (Y_w D / R_w + 1 − D) R
  // Luminance-level adaptation factor F_L.
  const double k = 1.0 / (5.0 * L_A + 1.0);
  const double k4 = k * k * k * k;
  F_L_ = 0.2 * k4 * (5.0 * L_A) + 0.1 * (1.0 - k4) * (1.0 - k4) * std::cbrt(5.0 * L_A);
  // Background induction factors n, N_bb = N_cb and the base exponent z.
  n_ = c.Y_b / Y_w;
  N_bb_ = N_cb_ = 0.725 * std::pow(1.0 / n_, 0.2);
  z_ = 1.48 + std::sqrt(n_);
  const Eigen::Vector3d RGB_pw = M_HPE_CAT02_inverse() * (D_RGB_.array() * RGB_w.array()).matrix();
  A_w_ = achromatic(compressed(F_L_, RGB_pw), N_bb_);
  if (!(A_w_ > 0.0)) throw InvalidArgument("CIECAM02: the white's achromatic response is not positive");
}

CIECAM02Appearance CIECAM02::appearance(const Eigen::Vector3d& XYZ) const {
  if (!XYZ.allFinite()) throw InvalidArgument("CIECAM02: non-finite XYZ");
  const auto& sr = conditions_.surround;
  // Chromatic adaptation in the CAT02 space, then HPE cone responses and compression.
  const Eigen::Vector3d RGB_c = (D_RGB_.array() * (M_CAT02() * XYZ).array()).matrix();
  const Eigen::Vector3d RGB_a = compressed(F_L_, M_HPE_CAT02_inverse() * RGB_c);
  // Opponent dimensions a, b and hue angle h.
  const double a = RGB_a.x() - 12.0 * RGB_a.y() / 11.0 + RGB_a.z() / 11.0;
  const double b = (RGB_a.x() + RGB_a.y() - 2.0 * RGB_a.z()) / 9.0;
  double h = std::atan2(b, a) * 180.0 / std::numbers::pi;
  if (h < 0.0) h += 360.0;
  if (h >= 360.0) h -= 360.0;
  // Eccentricity factor e_t.
  const double e_t = 0.25 * (std::cos(h * std::numbers::pi / 180.0 + 2.0) + 3.8);
  // Lightness J and brightness Q; A below 0 (a stimulus darker than the model's
  // noise floor) is clamped so that J stays real.
  const double A = std::max(achromatic(RGB_a, N_bb_), 0.0);
  const double J = 100.0 * std::pow(A / A_w_, sr.c * z_);
  const double Q = (4.0 / sr.c) * std::sqrt(J / 100.0) * (A_w_ + 4.0) * std::pow(F_L_, 0.25);
  // Chroma C (through the temporary t), colourfulness M, saturation s.
  const double denominator = RGB_a.x() + RGB_a.y() + 21.0 / 20.0 * RGB_a.z();
  const double t = denominator != 0.0
                       ? (50000.0 / 13.0 * sr.N_c * N_cb_ * e_t * std::hypot(a, b)) / denominator
                       : 0.0;
  const double C = std::pow(std::max(t, 0.0), 0.9) * std::sqrt(J / 100.0) * std::pow(1.64 - std::pow(0.29, n_), 0.73);
  const double M = C * std::pow(F_L_, 0.25);
  const double s = Q > 0.0 ? 100.0 * std::sqrt(M / Q) : 0.0;
  return {J, C, h, hue_quadrature(h), Q, M, s};
}

Eigen::Vector3d JMh_to_CAM02UCS(double J, double M, double h_deg, const CAM02UCSCoefficients& coefficients) {
  const double Jp = (1.0 + 100.0 * coefficients.c1) * J / (1.0 + coefficients.c1 * J);
  const double Mp = std::log1p(coefficients.c2 * M) / coefficients.c2;                 
  const double h = h_deg * std::numbers::pi / 180.0;
  return {Jp, Mp * std::cos(h), Mp * std::sin(h)};
}

Eigen::Vector3d CIECAM02_to_CAM02UCS(const CIECAM02Appearance& appearance, const CAM02UCSCoefficients& coefficients) {
  return JMh_to_CAM02UCS(appearance.J, appearance.M, appearance.h_deg, coefficients);
}

double delta_E_CAM02UCS(const Eigen::Vector3d& Jpapbp_1, const Eigen::Vector3d& Jpapbp_2,
                        const CAM02UCSCoefficients& coefficients) {
  const Eigen::Vector3d d = Jpapbp_1 - Jpapbp_2;
  return std::sqrt(d.x() * d.x() / (coefficients.K_L * coefficients.K_L) + d.y() * d.y() + d.z() * d.z());
}

}  // namespace specshade
