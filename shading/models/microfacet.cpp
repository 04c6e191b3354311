#include "shading/models/microfacet.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "spectral/errors.hpp"

namespace specshade {
namespace {

constexpr double kMinConstraintRoughness = 1e-150;  // 1/m² = kBeckmannCap

void check_roughness(const char* function, double m) {
  if (!(m > 0.0) || !std::isfinite(m))
    throw InvalidArgument(std::string(function) + ": Beckmann roughness m must be finite and > 0 (got " +
                          std::to_string(m) + ")");
}

}  // namespace

double beckmann(double m, double cos_alpha) {
  check_roughness("beckmann", m);
  const double c = clamp_cosine(cos_alpha);
  if (c == 0.0) return 0.0;  // α = 90°: exp(−tan²α/m²) vanishes faster than cos⁴α
  const double c2 = c * c;
  const double tan_over_m = std::sqrt((1.0 - c) * (1.0 + c)) / c / m;  // may be +inf, never NaN
  const double exponent = tan_over_m * tan_over_m;                    // tan²α/m²
  const double denominator = m * m * c2 * c2;                          // m² cos⁴α
  if (denominator >= DBL_MIN)                                          // eq. (17), direct
    return std::min(std::exp(-exponent) / denominator, kBeckmannCap);
  // m² cos⁴α underflows: eq. (17) in logarithms, log D = −tan²α/m² − 2 log m − 4 log cos α.
  const double log_D = -exponent - 2.0 * std::log(m) - 4.0 * std::log(c);
  return log_D >= std::log(kBeckmannCap) ? kBeckmannCap : std::exp(log_D);
}

double two_lobe_beckmann(std::span<const BeckmannLobe> lobes, double cos_alpha) {
  double D = 0.0;
  for (const BeckmannLobe& lobe : lobes) {
    if (!(lobe.weight >= 0.0) || !std::isfinite(lobe.weight))
      throw InvalidArgument("two_lobe_beckmann: lobe weight must be finite and >= 0 (got " +
                            std::to_string(lobe.weight) + ")");
    D += lobe.weight * beckmann(lobe.m, cos_alpha);  // eq. (13)
  }
  return std::min(D, kBeckmannCap);
}

std::array<BeckmannLobe, 2> lobes_from_constraint(double d, double m1, double m2, double share1) {
  if (!(d >= 0.0 && d <= 1.0))
    throw InvalidArgument("lobes_from_constraint: d must be in [0, 1] (got " + std::to_string(d) + ")");
  if (!(share1 >= 0.0 && share1 <= 1.0))
    throw InvalidArgument("lobes_from_constraint: share1 must be in [0, 1] (got " + std::to_string(share1) + ")");
  for (const double m : {m1, m2})
    if (!(m >= kMinConstraintRoughness) || !std::isfinite(m))
      throw InvalidArgument("lobes_from_constraint: m must be finite and >= 1e-150 (got " + std::to_string(m) + ")");
  const double rest = 1.0 - d;  // eq. (14): w1/m1² + w2/m2² = 1 − d
  return {BeckmannLobe{share1 * rest * (m1 * m1), m1}, BeckmannLobe{(1.0 - share1) * rest * (m2 * m2), m2}};
}

double highlight_centre_value(double d, std::span<const BeckmannLobe> lobes) {
  return d + two_lobe_beckmann(lobes, 1.0);  // eq. (12) at α = 0: d + D(0)
}

double attenuation_over_cos_view(const ShadingGeometry& geometry) {
  if (!geometry.lit || !geometry.has_half_vector) return 0.0;
  const double n_dot_h = clamp_cosine(geometry.cos_alpha);
  const double n_dot_v = clamp_cosine(geometry.cos_view);
  const double n_dot_l = clamp_cosine(geometry.cos_theta);
  const double v_dot_h = clamp_cosine(geometry.cos_half_view);
  if (!(n_dot_h > 0.0 && n_dot_l > 0.0)) return 0.0;  // G = 0
  constexpr double kTiny = 1e-300;  // caps 1/(N·V) at N·V = 0, so that the minimum is the limit
  const double inv_n_dot_v = 1.0 / std::max(n_dot_v, kTiny);
  if (!(v_dot_h > 0.0)) return n_dot_v > 0.0 ? inv_n_dot_v : 0.0;  // the ratios are +∞ (see header)
  const double masking = 2.0 * n_dot_h / v_dot_h;
  return std::min({inv_n_dot_v, masking, masking * n_dot_l * inv_n_dot_v});  // eq. (18) / (N·V)
}

double geometric_attenuation(const ShadingGeometry& geometry) {
  return std::min(1.0, clamp_cosine(geometry.cos_view) * attenuation_over_cos_view(geometry));  // eq. (18)
}

}  // namespace specshade
