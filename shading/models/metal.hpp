#pragma once
// Metals (PAPER.md §4): the microfacet model eq. (9), eq. (10) and its RGB forms eq. (11),
// eq. (12), and the cheaper cosine-power forms eq. (15) and eq. (16). Generic over
// Spectrum / RGB.
//
// Each light's term carries in `object` what the representation knows of F(λ, θ) I_e(λ):
// spectrally the product for this pixel's θ (Fresnel evaluated per wavelength), in RGB the
// paper's assumption 3, C_0 = ∫ c̄ R I_e dλ with F ≈ F(λ, 0) = R(λ) (or any RGB stand-in
// such as Schlick's). The models are then one formula for both.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "shading/models/lit_term.hpp"
#include "shading/models/microfacet.hpp"

namespace specshade {

// The specular term of eq. (10) without F and the 1/π: D(α) G / (N·V), G of eq. (18).
template <class Distribution>
double microfacet_factor(const ShadingGeometry& g, const Distribution& D) {
  if (!g.lit || !g.has_half_vector) return 0.0;
  return std::min(D(g.cos_alpha) * attenuation_over_cos_view(g), 0x1.fffffffffffffp+1023);  // saturate at DBL_MAX: Inf · 0 = NaN
}

// eq. (9), eq. (10) (spectral) and eq. (11) (RGB) with specular_scale = 1/π; eq. (12) and its
// spectral analogue with specular_scale = 1 (the normalisation drops the 1/π, PAPER.md):
//   S = I_a R_a + Σ_e a_e · specular_scale · F(λ, θ_e) I_e D(α_e) G_e / (N·V)
// ambient_reflected is I_a(λ) R_a(λ) (RGB: d C_0 under assumptions 1 and 4).
// distribution_for(e) returns the facet distribution D of light e (the paper allows separate
// (w, m) for main and secondary lights).
template <class Value, class DistributionFor>
Value metal_microfacet(const Value& ambient_reflected, std::span<const LitTerm<Value>> lights,
                       const DistributionFor& distribution_for, double specular_scale) {
  Value c = ambient_reflected;
  for (std::size_t e = 0; e < lights.size(); ++e) {
    const auto& l = lights[e];
    const double f = microfacet_factor(l.geometry, distribution_for(e));
    if (f != 0.0) c += (l.weight * specular_scale * f) * l.object;
  }
  return c;
}

inline constexpr double kEq11SpecularScale = 1.0 / std::numbers::pi;  // eq. (10), eq. (11)
inline constexpr double kEq12SpecularScale = 1.0;                      // eq. (12)

// One cosine-power lobe of eq. (15), eq. (16): a (cos)^exponent.
struct CosineLobe {
  double a = 1.0;
  double exponent = 10.0;
};

// eq. (15) (Blinn-Phong, with N·H) and eq. (16) (Phong, with R·V):
//   C̄ = { d + Σ_e Σ_j a_ej (cos)^{n_ej} } C̄_0
// lobes_for(e) gives the lobes of light e (fig. 13 uses two for the main light); the
// light's own weight multiplies them (1 in the paper's figures, where a_e is in the lobes).
enum class CosinePowerForm { HalfVector /* eq. (15) */, MirrorDirection /* eq. (16) */ };

template <class Value, class LobesFor>
Value metal_cosine_power(const Value& ambient_reflected, std::span<const LitTerm<Value>> lights,
                         const LobesFor& lobes_for, CosinePowerForm form) {
  Value c = ambient_reflected;
  for (std::size_t e = 0; e < lights.size(); ++e) {
    const auto& l = lights[e];
    if (!l.geometry.lit) continue;
    if (form == CosinePowerForm::HalfVector && !l.geometry.has_half_vector) continue;
    const double cosine = form == CosinePowerForm::HalfVector ? l.geometry.cos_alpha : l.geometry.cos_delta;
    double s = 0.0;
    for (const CosineLobe& lobe : lobes_for(e)) s += lobe.a * std::pow(cosine, lobe.exponent);
    if (s != 0.0) c += (l.weight * s) * l.object;
  }
  return c;
}

}  // namespace specshade
