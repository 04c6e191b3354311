#include "spectral/colour/colour_difference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "spectral/errors.hpp"
#include "spectral/nearest_name.hpp"

namespace specshade {

namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
// Hue differences this close to ±180° are opposite hues up to atan2 rounding.
constexpr double kOppositeHueTolerance_deg = 1e-9;

void require_finite_Lab(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2, const char* what) {
  if (!Lab_1.allFinite() || !Lab_2.allFinite()) throw InvalidArgument(std::string(what) + ": non-finite L*a*b*");
}

double finite_result(double delta_E, const char* what) {
  if (!std::isfinite(delta_E)) throw InvalidArgument(std::string(what) + ": L*a*b* values too large, ΔE overflows");
  return delta_E;
}

// C^7 / (C^7 + 25^7) written so that it neither overflows nor divides 0 by 0.
double chroma_weight(double C) {
  if (C == 0.0) return 0.0;
  const double r = 25.0 / C;
  const double r2 = r * r;
  return 1.0 / (1.0 + r2 * r2 * r2 * r);
}

// Sharma et al. (2005) eq. (7): h' = atan2(b, a') in degrees in [0, 360), 0 when a' = b = 0.
double hue_prime_deg(double a_prime, double b) {
  if (a_prime == 0.0 && b == 0.0) return 0.0;
  double h = std::atan2(b, a_prime) / kRadiansPerDegree;
  if (h < 0.0) h += 360.0;
  if (h >= 360.0) h -= 360.0;
  return h + 0.0;
}

// ΔC*ab (test - reference) and ΔH*ab signed by the hue angle difference (CIE 015:2018,
// CIELAB colour differences): ΔH*² = Δa*² + Δb*² - ΔC*², >= 0 up to rounding.
struct ChromaHueDifference {
  double C_1, delta_C, delta_H;
};

ChromaHueDifference chroma_hue_difference(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2) {
  const double C_1 = std::hypot(Lab_1.y(), Lab_1.z());
  const double C_2 = std::hypot(Lab_2.y(), Lab_2.z());
  const double delta_C = C_2 - C_1;
  const double delta_a = Lab_2.y() - Lab_1.y();
  const double delta_b = Lab_2.z() - Lab_1.z();
  const double delta_H_2 = std::max(0.0, delta_a * delta_a + delta_b * delta_b - delta_C * delta_C);
  // sign of sin(h2 - h1) = sign of (a1 b2 - a2 b1)
  const double cross = Lab_1.y() * Lab_2.z() - Lab_2.y() * Lab_1.z();
  return {C_1, delta_C, std::copysign(std::sqrt(delta_H_2), cross < 0.0 ? -1.0 : 1.0)};
}

ColourDifferenceTerms finite_terms(ColourDifferenceTerms terms, const char* what) {
  finite_result(terms.delta_E, what);
  if (!std::isfinite(terms.delta_L) || !std::isfinite(terms.delta_C) || !std::isfinite(terms.delta_H))
    throw InvalidArgument(std::string(what) + ": L*a*b* values too large, ΔE overflows");
  return terms;
}

}  // namespace

ColourDifferenceTerms delta_E_CIE1976_terms(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2) {
  require_finite_Lab(Lab_1, Lab_2, "delta_E_CIE1976");
  const ChromaHueDifference d = chroma_hue_difference(Lab_1, Lab_2);
  return finite_terms({(Lab_1 - Lab_2).stableNorm(), Lab_2.x() - Lab_1.x(), d.delta_C, d.delta_H}, "delta_E_CIE1976");
}

ColourDifferenceTerms delta_E_CIE1994_terms(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2,
                                            CIE1994Application application) {
  require_finite_Lab(Lab_1, Lab_2, "delta_E_CIE1994");
  const bool textiles = application == CIE1994Application::Textiles;
  const double k_L = textiles ? 2.0 : 1.0;
  const double K_1 = textiles ? 0.048 : 0.045;
  const double K_2 = textiles ? 0.014 : 0.015;
  const ChromaHueDifference d = chroma_hue_difference(Lab_1, Lab_2);
  const double S_L = 1.0;
  const double S_C = 1.0 + K_1 * d.C_1;
  const double S_H = 1.0 + K_2 * d.C_1;
  const double l = (Lab_2.x() - Lab_1.x()) / (k_L * S_L);
  const double c = d.delta_C / S_C;
  const double h = d.delta_H / S_H;
  return finite_terms({std::sqrt(l * l + c * c + h * h), l, c, h}, "delta_E_CIE1994");
}

double delta_E_CIE1994(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2, CIE1994Application application) {
  return delta_E_CIE1994_terms(Lab_1, Lab_2, application).delta_E;
}

ColourDifferenceTerms delta_E_CMC_terms(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2, double l, double c) {
  require_finite_Lab(Lab_1, Lab_2, "delta_E_CMC");
  if (!(std::isfinite(l) && std::isfinite(c) && l > 0.0 && c > 0.0))
    throw InvalidArgument("delta_E_CMC: l and c must be finite and > 0");
  const ChromaHueDifference d = chroma_hue_difference(Lab_1, Lab_2);
  const double L_1 = Lab_1.x(), C_1 = d.C_1;
  const double S_L = L_1 < 16.0 ? 0.511 : 0.040975 * L_1 / (1.0 + 0.01765 * L_1);
  const double S_C = 0.0638 * C_1 / (1.0 + 0.0131 * C_1) + 0.638;
  const double h_1 = hue_prime_deg(Lab_1.y(), Lab_1.z());
  const double T = h_1 >= 164.0 && h_1 <= 345.0 ? 0.56 + std::abs(0.2 * std::cos((h_1 + 168.0) * kRadiansPerDegree))
                                                 : 0.36 + std::abs(0.4 * std::cos((h_1 + 35.0) * kRadiansPerDegree));
  const double C_1_4 = C_1 * C_1 * C_1 * C_1;
  const double F = std::sqrt(C_1_4 / (C_1_4 + 1900.0));
  const double S_H = S_C * (F * T + 1.0 - F);
  const double dl = (Lab_2.x() - L_1) / (l * S_L);
  const double dc = d.delta_C / (c * S_C);
  const double dh = d.delta_H / S_H;
  return finite_terms({std::sqrt(dl * dl + dc * dc + dh * dh), dl, dc, dh}, "delta_E_CMC");
}

double delta_E_CMC(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2, double l, double c) {
  return delta_E_CMC_terms(Lab_1, Lab_2, l, c).delta_E;
}

double delta_E_CIE1976(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2) {
  require_finite_Lab(Lab_1, Lab_2, "delta_E_CIE1976");
  return finite_result((Lab_1 - Lab_2).stableNorm(), "delta_E_CIE1976");
}

ColourDifferenceTerms delta_E_CIE2000_terms(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2, double k_L,
                                            double k_C, double k_H) {
  require_finite_Lab(Lab_1, Lab_2, "delta_E_CIE2000");
  if (!(std::isfinite(k_L) && std::isfinite(k_C) && std::isfinite(k_H) && k_L > 0.0 && k_C > 0.0 && k_H > 0.0))
    throw InvalidArgument("delta_E_CIE2000: k_L, k_C and k_H must be finite and > 0");
  const double L_1 = Lab_1.x(), a_1 = Lab_1.y(), b_1 = Lab_1.z();
  const double L_2 = Lab_2.x(), a_2 = Lab_2.y(), b_2 = Lab_2.z();

  // Step 1 (Sharma eq. 2-7): C'i, h'i.
  const double C_bar_ab = (std::hypot(a_1, b_1) + std::hypot(a_2, b_2)) / 2.0;
  const double G = 0.5 * (1.0 - std::sqrt(chroma_weight(C_bar_ab)));
  const double a_p_1 = (1.0 + G) * a_1;
  const double a_p_2 = (1.0 + G) * a_2;
  const double C_p_1 = std::hypot(a_p_1, b_1);
  const double C_p_2 = std::hypot(a_p_2, b_2);
  const double h_p_1 = hue_prime_deg(a_p_1, b_1);
  const double h_p_2 = hue_prime_deg(a_p_2, b_2);

  // Step 2 (eq. 8-11): ΔL', ΔC', ΔH'.
  const double delta_L_p = L_2 - L_1;
  const double delta_C_p = C_p_2 - C_p_1;
  const double C_p_product = C_p_1 * C_p_2;
  const double h_difference = h_p_2 - h_p_1;
  const bool within_180 = std::abs(h_difference) <= 180.0 + kOppositeHueTolerance_deg;
  double delta_h_p = 0.0;
  if (C_p_product != 0.0) {
    if (within_180)
      delta_h_p = h_difference;
    else if (h_difference > 180.0)
      delta_h_p = h_difference - 360.0;
    else
      delta_h_p = h_difference + 360.0;
  }
  const double delta_H_p = 2.0 * std::sqrt(C_p_product) * std::sin(delta_h_p * kRadiansPerDegree / 2.0);

  // Step 3 (eq. 12-22): weighting functions and ΔE00.
  const double L_bar_p = (L_1 + L_2) / 2.0;
  const double C_bar_p = (C_p_1 + C_p_2) / 2.0;
  const double h_sum = h_p_1 + h_p_2;
  double h_bar_p = h_sum;  // C'1 C'2 = 0
  if (C_p_product != 0.0) {
    if (within_180)
      h_bar_p = h_sum / 2.0;
    else if (h_sum < 360.0)
      h_bar_p = (h_sum + 360.0) / 2.0;
    else
      h_bar_p = (h_sum - 360.0) / 2.0;
  }

  const double T = 1.0 - 0.17 * std::cos((h_bar_p - 30.0) * kRadiansPerDegree) +
                   0.24 * std::cos(2.0 * h_bar_p * kRadiansPerDegree) +
                   0.32 * std::cos((3.0 * h_bar_p + 6.0) * kRadiansPerDegree) -
                   0.20 * std::cos((4.0 * h_bar_p - 63.0) * kRadiansPerDegree);
  const double h_offset = (h_bar_p - 275.0) / 25.0;
  const double delta_theta_deg = 30.0 * std::exp(-h_offset * h_offset);
  const double R_C = 2.0 * std::sqrt(chroma_weight(C_bar_p));
  const double L_offset_2 = (L_bar_p - 50.0) * (L_bar_p - 50.0);
  const double S_L = 1.0 + 0.015 * L_offset_2 / std::sqrt(20.0 + L_offset_2);
  const double S_C = 1.0 + 0.045 * C_bar_p;
  const double S_H = 1.0 + 0.015 * C_bar_p * T;
  const double R_T = -std::sin(2.0 * delta_theta_deg * kRadiansPerDegree) * R_C;

  const double l = delta_L_p / (k_L * S_L);
  const double c = delta_C_p / (k_C * S_C);
  const double h = delta_H_p / (k_H * S_H);
  // |R_T| < 2 makes the form positive definite; max() guards the rounding.
  return finite_terms({std::sqrt(std::max(0.0, l * l + c * c + h * h + R_T * c * h)), l, c, h}, "delta_E_CIE2000");
}

double delta_E_CIE2000(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2, double k_L, double k_C,
                       double k_H) {
  return delta_E_CIE2000_terms(Lab_1, Lab_2, k_L, k_C, k_H).delta_E;
}

namespace {

struct DeltaEMethodName {
  DeltaEMethod method;
  std::string_view key;  // lower case, without separators
};
// The first entry of each method is its name.
constexpr std::array kDeltaEMethodNames{DeltaEMethodName{DeltaEMethod::CIE1976, "cie1976"},
                                        DeltaEMethodName{DeltaEMethod::CIE1994, "cie1994"},
                                        DeltaEMethodName{DeltaEMethod::CIE2000, "cie2000"},
                                        DeltaEMethodName{DeltaEMethod::CMC, "cmc"},
                                        DeltaEMethodName{DeltaEMethod::CIE2000, "ciede2000"}};

}  // namespace

DeltaEMethod parse_delta_E_method(std::string_view name) {
  std::string key;
  for (const char c : name)
    if (c != ' ' && c != '-' && c != '_') key.push_back(c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c);
  for (const auto& entry : kDeltaEMethodNames)
    if (entry.key == key) return entry.method;
  const std::vector<std::string> names{"cie1976", "cie1994", "cie2000", "cmc"};
  throw InvalidArgument("unknown colour difference method '" + std::string(name) + "'" + did_you_mean(key, names) +
                        " (expected cie1976, cie1994, cie2000 or cmc)");
}

std::string to_string(DeltaEMethod method) {
  for (const auto& entry : kDeltaEMethodNames)
    if (entry.method == method) return std::string(entry.key);
  throw InvalidArgument("no name for colour difference method " + std::to_string(static_cast<int>(method)));
}

double delta_E(DeltaEMethod method, const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2,
               const DeltaEParameters& p) {
  switch (method) {
    case DeltaEMethod::CIE1976: return delta_E_CIE1976(Lab_1, Lab_2);
    case DeltaEMethod::CIE1994: return delta_E_CIE1994(Lab_1, Lab_2, p.application);
    case DeltaEMethod::CIE2000: return delta_E_CIE2000(Lab_1, Lab_2, p.k_L, p.k_C, p.k_H);
    case DeltaEMethod::CMC: return delta_E_CMC(Lab_1, Lab_2, p.l, p.c);
  }
  throw InvalidArgument("no colour difference method " + std::to_string(static_cast<int>(method)));
}

ColourDifferenceTerms delta_E_terms(DeltaEMethod method, const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2,
                                    const DeltaEParameters& p) {
  switch (method) {
    case DeltaEMethod::CIE1976: return delta_E_CIE1976_terms(Lab_1, Lab_2);
    case DeltaEMethod::CIE1994: return delta_E_CIE1994_terms(Lab_1, Lab_2, p.application);
    case DeltaEMethod::CIE2000: return delta_E_CIE2000_terms(Lab_1, Lab_2, p.k_L, p.k_C, p.k_H);
    case DeltaEMethod::CMC: return delta_E_CMC_terms(Lab_1, Lab_2, p.l, p.c);
  }
  throw InvalidArgument("no colour difference method " + std::to_string(static_cast<int>(method)));
}

}  // namespace specshade
