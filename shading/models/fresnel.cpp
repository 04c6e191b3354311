#include "shading/models/fresnel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

#include "shading/models/geometry.hpp"
#include "spectral/enum_names.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

// Beyond these the reflectance is 1 to rounding, and squares stay far from overflow/underflow.
constexpr double kHugeIndex = 1e100;
constexpr double kTinyIndex = 1e-100;

double clamp_unit(double x) { return x > 0.0 ? std::min(x, 1.0) : 0.0; }  // NaN > 0 is false

void check_index(const char* function, double n, double k) {
  if (std::isnan(n) || std::isnan(k))
    throw InvalidArgument(std::string(function) + ": the index n + ik must not be NaN (n = " + std::to_string(n) +
                          ", k = " + std::to_string(k) + ")");
}

// Below this magnitude squares and products of two values cannot overflow (or underflow to 0
// from a normal value): (1e150)² = 1e300 < DBL_MAX.
constexpr double kSquareSafe = 1e150;

// |a / b|² without a complex division (GCC's careful one is a library call, the bulk of a
// conductor's cost): |a|² / |b|², with both scaled by b's larger component first only when a
// square could overflow or underflow. Here |a| <= |b| (Re w >= 0, c >= 0), so nothing
// overflows; b = 0 cannot happen for the indices allowed, and would give the grazing limit 1.
double norm_of_ratio(std::complex<double> a, std::complex<double> b) {
  const double scale = std::max(std::abs(b.real()), std::abs(b.imag()));
  if (!(scale > 0.0)) return 1.0;
  if (scale < kSquareSafe && scale > 1.0 / kSquareSafe) return std::norm(a) / std::norm(b);
  return std::norm(a / scale) / std::norm(b / scale);
}

// The principal square root of z = x + iy with y >= 0 (here y = 2nk), without glibc's csqrt
// and hypot (general-purpose, a third of a conductor's cost): with r = |z|,
//   x >= 0: Re = √((r + x)/2), Im = y / (2 Re);   x < 0: Im = √((r − x)/2), Re = y / (2 Im),
// each branch adding two values of the same sign (no cancellation, Kahan's rule). |z| is
// √(x² + y²), scaled by the larger component when a square could overflow or underflow.
std::complex<double> sqrt_upper_half_plane(std::complex<double> z) {
  const double x = z.real(), y = z.imag();
  const double m = std::max(std::abs(x), y);
  if (!(m > 0.0)) return {0.0, 0.0};
  const double r = m < kSquareSafe && m > 1.0 / kSquareSafe
                       ? std::sqrt(x * x + y * y)
                       : m * std::sqrt((x / m) * (x / m) + (y / m) * (y / m));
  if (x >= 0.0) {
    const double re = std::sqrt(0.5 * (r + x));
    return {re, y / (2.0 * re)};
  }
  const double im = std::sqrt(0.5 * (r - x));
  return {y / (2.0 * im), im};
}

}  // namespace

PolarisedReflectance fresnel_conductor_polarised(double cos_theta, double n_in, double k_in) {
  check_index("fresnel_conductor", n_in, k_in);
  const double n = std::max(n_in, 0.0), k = std::max(k_in, 0.0);
  if (n > kHugeIndex || k > kHugeIndex) return {1.0, 1.0};  // |η| -> infinity: a perfect mirror
  if (n < kTinyIndex && k < kTinyIndex) return {1.0, 1.0};  // η -> 0: also a perfect mirror
  if (n == 1.0 && k == 0.0) return {0.0, 0.0};               // no interface
  const double c = clamp_cosine(cos_theta);
  const std::complex<double> eta2 = std::complex<double>(n, k) * std::complex<double>(n, k);
  const double sin2 = (1.0 - c) * (1.0 + c);
  // η cos θt = η sqrt(1 − sin²θ/η²) = sqrt(η² − sin²θ) (Born & Wolf; same branch for n, k >= 0).
  const std::complex<double> w = sqrt_upper_half_plane(eta2 - sin2);
  // The denominators vanish only for η² = 1 (c + w) or η = 0 (η²c + w), both excluded above.
  // rs = (c − w)/(c + w), rp = (η²c − w)/(η²c + w) ((η cos θ − cos θt)/(η cos θ + cos θt), times η/η).
  return {clamp_unit(norm_of_ratio(c - w, c + w)), clamp_unit(norm_of_ratio(eta2 * c - w, eta2 * c + w))};
}

double fresnel_conductor(double cos_theta, double n, double k) {
  return fresnel_conductor_polarised(cos_theta, n, k).unpolarised();
}

double fresnel_conductor_s(double cos_theta, double n, double k) {
  return fresnel_conductor_polarised(cos_theta, n, k).Rs;
}

double fresnel_conductor_p(double cos_theta, double n, double k) {
  return fresnel_conductor_polarised(cos_theta, n, k).Rp;
}

double normal_incidence_reflectance(double n_in, double k_in) {
  check_index("normal_incidence_reflectance", n_in, k_in);
  const double n = std::max(n_in, 0.0), k = std::max(k_in, 0.0);
  if (n > kHugeIndex || k > kHugeIndex) return 1.0;
  const double k2 = k * k;
  return clamp_unit(((n - 1.0) * (n - 1.0) + k2) / ((n + 1.0) * (n + 1.0) + k2));  // denominator >= 1
}

double fresnel_dielectric_cook_torrance(double cos_theta, double n) {
  if (std::isnan(n)) throw InvalidArgument("fresnel_dielectric_cook_torrance: the index n must not be NaN");
  if (n < kTinyIndex || n > kHugeIndex) return 1.0;  // the limits n -> 0 and n -> infinity
  if (n == 1.0) return 0.0;                          // no interface
  const double c = clamp_cosine(cos_theta);
  const double g2 = n * n - (1.0 - c) * (1.0 + c);  // g² = n² + c² − 1, eq. (19)
  if (g2 < 0.0) return 1.0;                          // total internal reflection (n < 1)
  const double g = std::sqrt(g2);
  // g + c = 0 needs n = 1; c(g − c) + 1 = 0 needs c = 1 and g = 0, i.e. n = 0: both excluded.
  // c(g ± c) ∓ 1 written as c g ± (c² − 1) = c g ∓ (1 − c)(1 + c), so that tiny n at c = 1
  // does not cancel to 0/0.
  const double one_minus_c2 = (1.0 - c) * (1.0 + c);
  const double a = (g - c) / (g + c);
  const double b = (c * g - one_minus_c2) / (c * g + one_minus_c2);
  return clamp_unit(0.5 * a * a * (1.0 + b * b));  // eq. (19)
}

double index_from_normal_reflectance(double R) {
  constexpr double kMaxR = 1.0 - 0x1p-53;  // the largest double below 1
  const double r = R > 0.0 ? std::min(R, kMaxR) : 0.0;
  const double s = std::sqrt(r);
  // n = (1 + √R)/(1 − √R), multiplied by (1 + √R)/(1 + √R) so that 1 − R carries no cancellation.
  return std::min((1.0 + s) * (1.0 + s) / (1.0 - r), kMaxIndexFromReflectance);
}

// (1 − cos θ)⁵ as m²·m²·m (three multiplications, no std::pow); the one definition of the
// weight, for the spectral Schlick term and for Schlick on RGB colours alike.
double schlick_weight(double cos_theta) {
  const double m = 1.0 - clamp_cosine(cos_theta);
  const double m2 = m * m;
  return m2 * m2 * m;
}

double fresnel_schlick(double cos_theta, double F0_in) {
  const double F0 = clamp_unit(F0_in);
  return clamp_unit(F0 + (1.0 - F0) * schlick_weight(cos_theta));  // Schlick 1994
}

namespace {

constexpr std::array kFresnelModelNames{EnumName<FresnelModel>{FresnelModel::NormalIncidence, "normal-incidence"},
                                        EnumName<FresnelModel>{FresnelModel::CookTorranceFromR, "eq19"},
                                        EnumName<FresnelModel>{FresnelModel::ExactConductor, "conductor"},
                                        EnumName<FresnelModel>{FresnelModel::Schlick, "schlick"}};

}  // namespace

FresnelModel parse_fresnel_model(std::string_view name) { return parse_enum(name, kFresnelModelNames, "Fresnel model"); }

std::string to_string(FresnelModel model) { return enum_name(model, kFresnelModelNames); }

bool reads_complex_index(FresnelModel model) { return model == FresnelModel::ExactConductor; }

double fresnel(FresnelModel model, double cos_theta, double R0, double n, double k) {
  switch (model) {
    case FresnelModel::NormalIncidence: return R0;  // assumption 3
    case FresnelModel::CookTorranceFromR: return fresnel_dielectric_cook_torrance(cos_theta, index_from_normal_reflectance(R0));
    case FresnelModel::ExactConductor: return fresnel_conductor(cos_theta, n, k);
    case FresnelModel::Schlick: return fresnel_schlick(cos_theta, R0);
  }
  throw InvalidArgument("unknown FresnelModel " + std::to_string(static_cast<int>(model)));
}

double fresnel(FresnelModel model, double cos_theta, double n, double k) {
  return fresnel(model, cos_theta, normal_incidence_reflectance(n, k), n, k);
}

}  // namespace specshade
