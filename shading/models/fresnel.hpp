#pragma once
// Fresnel reflectance at one wavelength, from a medium of index 1 onto a surface of complex
// index n + ik (PAPER.md section 4): the exact conductor formula (Born & Wolf), the paper's
// eq. (19) for a real index (Cook & Torrance 1982) with n from the normal-incidence
// reflectance, Schlick's (1994) approximation, and the paper's assumption 3, F(λ, θ) ≈ F(λ, 0).
// The caller lifts these over wavelengths with a loop.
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

#include <string>
#include <string_view>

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

// Schlick (1994): F = F0 + (1 − F0)(1 − cos θ)⁵. F0 clamped to [0, 1] (NaN counts as 0).
double fresnel_schlick(double cos_theta, double F0);

enum class FresnelModel {
  NormalIncidence,    // F(λ, θ) ≈ F(λ, 0) = R0, the paper's assumption 3
  CookTorranceFromR,  // eq. (19) with n = (1 + √R0)/(1 − √R0)
  ExactConductor,     // the measured n + ik, fresnel_conductor
  Schlick,            // fresnel_schlick with F0 = R0
};

// "normal-incidence", "eq19", "conductor", "schlick". parse throws InvalidArgument naming them.
FresnelModel parse_fresnel_model(std::string_view name);
std::string to_string(FresnelModel model);

// The model evaluated from the complex index n + ik at cos θ (= V·H in eq. 10); R0 as in
// normal_incidence_reflectance for the normal-incidence, eq. (19) and Schlick models.
double fresnel(FresnelModel model, double cos_theta, double n, double k);

}  // namespace specshade
