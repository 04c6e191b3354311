#pragma once
// Fresnel reflectance at one wavelength, from a medium of index 1 onto a surface of complex
// index n + ik (PAPER.md section 4): the exact conductor formula (Born & Wolf), the paper's
// eq. (19) for a real index (Cook & Torrance 1982) with n from the normal-incidence
// reflectance, Schlick's (1994) approximation, and the paper's assumption 3, F(λ, θ) ≈ F(λ, 0);
// one switch over these models, and the same lifted over the wavelengths of a spectrum (as
// pbrt-v4 lifts FrComplex to a SampledSpectrum): every evaluation path calls these.
//
// Domains and degenerate limits — every function returns a finite value in [0, 1]:
// - cos θ is clamped to [0, 1] (clamp_cosine: back-facing or NaN gives 0, i.e. grazing;
//   1 + 1e-15 gives 1);
// - n and k are clamped to >= 0 (a passive medium; cubic-spline overshoot of tabulated data
//   can dip below 0); NaN n or k throws InvalidArgument;
// - |n + ik| -> infinity (n or k infinite or above 1e100): R = 1 at every angle;
// - n + ik -> 0 (n and k both below 1e-100): R = 1 at every angle;
// - grazing incidence (cos θ = 0): R = 1, except for n = 1, k = 0 exactly;
// - n = 1, k = 0 (no interface): R = 0 at every angle, grazing included (the limit θ -> 90°
//   at fixed n = 1; the grazing value for n != 1 is 1).

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <type_traits>

#include "spectral/errors.hpp"

namespace specshade {

// Reflectance for s- (perpendicular) and p- (parallel) polarised light (same limits as R).
struct PolarisedReflectance {
  double Rs = 0;
  double Rp = 0;
  double unpolarised() const { return 0.5 * (Rs + Rp); }
};

// Exact Fresnel reflectance of a conductor n + ik (Born & Wolf): with η = n + ik,
// η cos θt = sqrt(η² − sin²θ), rs = (cos θ − η cos θt)/(cos θ + η cos θt),
// rp = (η cos θ − cos θt)/(η cos θ + cos θt), Rs = |rs|², Rp = |rp|², R = (Rs + Rp)/2.
// With k = 0 it is the dielectric Fresnel reflectance (total reflection for n < 1 beyond
// the critical angle).
PolarisedReflectance fresnel_conductor_polarised(double cos_theta, double n, double k);
double fresnel_conductor(double cos_theta, double n, double k);
double fresnel_conductor_s(double cos_theta, double n, double k);
double fresnel_conductor_p(double cos_theta, double n, double k);

// Reflectance at normal incidence, R0 = ((n − 1)² + k²)/((n + 1)² + k²).
double normal_incidence_reflectance(double n, double k);

// eq. (19) (Cook & Torrance 1982), unpolarised dielectric reflectance for a real index n:
// F = ½ (g − c)²/(g + c)² {1 + [c(g + c) − 1]²/[c(g − c) + 1]²}, g² = n² + c² − 1, c = cos θ.
// g² < 0 (n < 1 beyond the critical angle, total internal reflection): F = 1.
// n < 1e-100 (n -> 0, negative n included) and n > 1e100 (n -> infinity): F = 1. n = 1: F = 0
// (no interface). NaN n throws InvalidArgument. At c = 1 it is ((n − 1)/(n + 1))².
double fresnel_dielectric_cook_torrance(double c, double n);

// The paper's inverse of R0 for a real index: n = (1 + √R)/(1 − √R), computed as
// (1 + √R)²/(1 − R). R is clamped to [0, 1 − 2⁻⁵³] (NaN counts as 0): R <= 0 gives n = 1,
// R >= 1 gives the largest finite n of the formula, kMaxIndexFromReflectance, for which
// eq. (19) is 1 to 1e-15 for cos θ >= 0.1 and at grazing (its Brewster-like dip lies at
// cos θ ~ 1/n ≈ 3e-17).
inline constexpr double kMaxIndexFromReflectance = 36028797018963964.0;  // 2⁵⁵ − 4, at R = 1 − 2⁻⁵³
double index_from_normal_reflectance(double R);

// Schlick's weight (1 − cos θ)⁵ of the form on colours below, cos θ clamped to [0, 1] (NaN
// counts as 0, grazing).
double schlick_weight(double cos_theta);

// Schlick (1994): F = F0 + (1 − F0)(1 − cos θ)⁵. F0 clamped to [0, 1] (NaN counts as 0).
double fresnel_schlick(double cos_theta, double F0);

// Schlick's form on colours, C_0 + (C_s − C_0)(1 − cos θ)⁵, with C_0 = ∫ c̄ R I dλ the object's
// colour and C_s = ∫ c̄ I dλ the light's: the integral of the spectral Schlick term
// [R + (1 − R)(1 − cos θ)⁵] I, which is linear in R (so exact in RGB). Value: RGB or any
// Eigen array or vector of colour channels.
template <class Value>
Value fresnel_schlick_colour(double cos_theta, const Value& object_colour, const Value& light_colour) {
  return object_colour + (light_colour - object_colour) * schlick_weight(cos_theta);
}

enum class FresnelModel {
  NormalIncidence,    // F(λ, θ) ≈ F(λ, 0) = R0, the paper's assumption 3
  CookTorranceFromR,  // eq. (19) with n = (1 + √R0)/(1 − √R0)
  ExactConductor,     // the measured n + ik, fresnel_conductor
  Schlick,            // fresnel_schlick with F0 = R0
};

// "normal-incidence", "eq19", "conductor", "schlick". parse throws InvalidArgument naming them.
FresnelModel parse_fresnel_model(std::string_view name);
std::string to_string(FresnelModel model);

// Whether the model reads the complex index n + ik (the conductor) rather than R0 alone.
bool reads_complex_index(FresnelModel model);

// The model at cos θ (= V·H in eq. (10)) for a surface of normal-incidence reflectance R0
// and complex index n + ik: the conductor reads n and k, the other models R0 only (n, k
// unused). The one switch over the models.
double fresnel(FresnelModel model, double cos_theta, double R0, double n, double k);

// The model from the complex index alone: R0 = normal_incidence_reflectance(n, k).
double fresnel(FresnelModel model, double cos_theta, double n, double k);

// The model over the wavelengths of a spectrum, sample by sample: F(λ_i) = fresnel(model,
// cos θ, R0(λ_i), n(λ_i), k(λ_i)). Samples: an Eigen column array or vector (Spectrum,
// Eigen::VectorXd). n and k are read only where reads_complex_index(model) and may be empty
// otherwise; then they must have R0's length, else InvalidArgument.
template <class Samples>
  requires(!std::is_arithmetic_v<Samples>)
Samples fresnel(FresnelModel model, double cos_theta, const Samples& R0, const Samples& n, const Samples& k) {
  const bool index = reads_complex_index(model);
  if (index && (n.size() != R0.size() || k.size() != R0.size()))
    throw InvalidArgument("fresnel: the " + to_string(model) + " model needs n and k on the wavelengths of R0 (" +
                          std::to_string(R0.size()) + " samples; got n " + std::to_string(n.size()) + ", k " +
                          std::to_string(k.size()) + ")");
  Samples F(R0.size());
  for (Eigen::Index i = 0; i < F.size(); ++i) F(i) = fresnel(model, cos_theta, R0(i), index ? n(i) : 0.0, index ? k(i) : 0.0);
  return F;
}

}  // namespace specshade
