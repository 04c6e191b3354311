#pragma once
// Translucent objects (PAPER.md §3): Newell's mix eq. (5), Kay's enhancement eq. (6), and the
// paper's combination with a white highlight, eq. (7), eq. (8). Generic over Spectrum / RGB.

#include <algorithm>
#include <cmath>
#include <span>

#include "shading/models/phong.hpp"

namespace specshade {

struct TranslucencyParameters {
  double d = 0.5;    // diffuse coefficient of the translucent surface
  double w = 1.0;    // highlight strength (0 <= w <= 1, usually 1)
  double n = 10.0;   // highlight exponent
  double t_h = 0.8;  // t_h: opacity level of Kay's enhancement (0 < t_h < 1)
  double t_p = 1.0;  // t_p: strength of the enhancement (t_p = 0: constant t = t_h)
  // The light from behind passes through the object and is filtered by its colour (a product
  // of spectra, PAPER.md §5) instead of Newell's plain mix.
  bool filter = false;
};

// eq. (6), reading of PAPER.md: t = t_h (1 − cos β)^{t_p}, cos β = N·V, clamped to [0, 1];
// 0⁰ = 1, so t_p = 0 gives t = t_h exactly (also where the surface faces the viewer).
inline double kay_opacity(double cos_view, double t_h, double t_p) {
  const double c = std::clamp(cos_view, 0.0, 1.0);
  return std::clamp(t_h * std::pow(1.0 - c, t_p), 0.0, 1.0);
}

// eq. (5): C = (1 − t) C_B + t C_t.
template <class Value>
Value newell_mix(const Value& behind, const Value& surface, double t) {
  return (1.0 - t) * behind + t * surface;
}

// eq. (7), eq. (8): C̄ = C̄_1 + w (cos δ)^n (C̄_max − C̄_1),
//              C̄_1 = (1 − t) C̄_B + t [d + (1 − d) cos θ] C̄_0, t from eq. (6).
// behind is C̄_B, the colour of what lies behind (itself shaded, e.g. with eq. (4)); it arrives
// already multiplied by the object's transmission when p.filter is set (spectrally T(λ) S_B(λ);
// in RGB the channel-wise product, which is the approximation to measure).
template <class Value>
Value translucent(const Value& behind, const Value& ambient_object, std::span<const LitTerm<Value>> lights,
                  const Value& white, double cos_view, const TranslucencyParameters& p) {
  const double t = kay_opacity(cos_view, p.t_h, p.t_p);
  const Value base = newell_mix(behind, phong_diffuse(ambient_object, lights, p.d), t);
  return blend_highlights(base, lights, white, p.w, p.n);
}

}  // namespace specshade
