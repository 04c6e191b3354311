#pragma once
// Coloured objects with highlights (PAPER.md §2): Phong's model, eq. (1), eq. (2), and the
// paper's white-highlight modification, eq. (3), eq. (4). Generic over the representation:
// Value is a Spectrum (S(λ) before integration) or an RGB colour (after), with the same code.
//
// Several lights and an ambient light generalise the single-light equations: the ambient
// term d·C·I of eq. (1) is carried by an ambient light I_a of its own, and each light e adds
// a_e [(1−d) cosθ_e C I_e + W (cos δ_e)^n I_e]. With one light and I_a = I this is eq. (1).
// A light behind the surface (N·L <= 0) adds nothing, highlight included; 0⁰ = 1.

#include <algorithm>
#include <cmath>
#include <span>

#include "shading/models/lit_term.hpp"

namespace specshade {

struct PhongParameters {
  double d = 0.5;   // diffuse coefficient for ambient light
  double W = 1.0;   // specular ratio W (taken independent of θ, as in eq. (3))
  double n = 10.0;  // highlight exponent
};

// The highlight factor (cos δ)^n of one light, 0 where unlit.
inline double phong_highlight(const ShadingGeometry& g, double n) {
  return g.lit ? std::pow(g.cos_delta, n) : 0.0;
}

// eq. (1) (Value = Spectrum), eq. (2) (Value = RGB):
//   S = d C I_a + Σ_e a_e [(1 − d) cosθ_e C I_e + W (cos δ_e)^n I_e]
template <class Value>
Value phong(const Value& ambient_object, std::span<const LitTerm<Value>> lights, const PhongParameters& p) {
  Value c = p.d * ambient_object;
  for (const auto& l : lights) {
    if (!l.geometry.lit) continue;
    c += (l.weight * (1.0 - p.d) * l.geometry.cos_theta) * l.object;
    if (p.W != 0.0) c += (l.weight * p.W * phong_highlight(l.geometry, p.n)) * l.light;  // W = 0: no highlight to compute
  }
  return c;
}

// C̄_1 of eq. (4): d C̄_0a + Σ_e a_e (1 − d) cosθ_e C̄_0e (one light: [d + (1 − d) cosθ] C̄_0).
template <class Value>
Value phong_diffuse(const Value& ambient_object, std::span<const LitTerm<Value>> lights, double d) {
  Value c = d * ambient_object;
  for (const auto& l : lights)
    if (l.geometry.lit) c += l.weight * (1.0 - d) * l.geometry.cos_theta * l.object;
  return c;
}

// The highlight blend of eq. (3), eq. (4) towards the display white:
//   C̄ = C̄_1 + W (cos δ)^n (C̄_max − C̄_1).
// Several lights (PAPER.md writes one): light e blends with the strength a_e W (cos δ_e)^n,
// its weight a_e as in phong()'s highlight a_e W (cos δ_e)^n I_e, applied for each light in
// turn, so that C̄_max − C̄ = (C̄_max − C̄_1) Π_e (1 − a_e W h_e) (order-free). One light of
// weight 1 is eq. (3) exactly; a light of weight 0.25 gives a quarter-strength highlight.
// A strength above 1 (a_e W > 1) is taken as 1: the blend stops at white, never past it.
template <class Value>
Value blend_highlights(const Value& base, std::span<const LitTerm<Value>> lights, const Value& white, double W,
                       double n) {
  if (W == 0.0) return base;  // no highlight
  double keep = 1.0;
  for (const auto& l : lights) keep *= 1.0 - std::min(1.0, l.weight * W * phong_highlight(l.geometry, n));
  return white - keep * (white - base);
}

// eq. (3), eq. (4): Phong with the highlight blended towards the display white C̄_max.
template <class Value>
Value phong_white_highlight(const Value& ambient_object, std::span<const LitTerm<Value>> lights, const Value& white,
                            const PhongParameters& p) {
  return blend_highlights(phong_diffuse(ambient_object, lights, p.d), lights, white, p.W, p.n);
}

}  // namespace specshade
