#pragma once
// How each evaluation path (render_paths.hpp) reads a scene's terms: the policies of shade() (shade.hpp).

#include <cmath>

#include "shading/render/exact_terms.hpp"
#include "shading/render/linear_basis_scene.hpp"
#include "shading/render/prepared_scene.hpp"
#include "shading/render/render_plan.hpp"
#include "spectral/errors.hpp"

namespace specshade {

// What differs between the evaluation paths, for shade() below: where an object's terms come
// from, how the light behind a filter is filtered, and the Fresnel-weighted light of a metal.

// S(λ) per pixel.
struct SpectralShading {
  using Value = Spectrum;
  const PreparedScene& p;
  const ObjectTerms<Spectrum>& terms(std::size_t i) const { return p.objects[i].spectral; }
  const Value& white() const { return p.white_spectrum; }
  const Value& background() const { return p.background_spectrum; }
  SpectralShading behind(std::size_t) const { return *this; }
  void filter(Value& behind_value, std::size_t i) const { behind_value *= p.objects[i].transmission_spectral; }
  Value fresnel_light(std::size_t i, std::size_t e, double cos_theta, FresnelModel model) const {
    return fresnel_times_light(p.objects[i], e, cos_theta, model);
  }
};

// The paper's shortcut. In RGB there is no λ: F(λ, θ) ≈ F(λ, 0) folded into C_0
// (assumption 3), or Schlick's form on the RGB colours, C_0 + (C_s − C_0)(1 − cos θ)^5 (which
// is the integral of the spectral Schlick term: it is linear in R). eq. (19) and the conductor
// term need a spectrum, so the RGB path makes assumption 3 for them.
struct RGBShading {
  using Value = RGB;
  const PreparedScene& p;
  const ObjectTerms<RGB>& terms(std::size_t i) const { return p.objects[i].rgb; }
  const Value& white() const { return p.white_rgb; }
  const Value& background() const { return p.background_rgb; }
  RGBShading behind(std::size_t) const { return *this; }
  void filter(Value& behind_value, std::size_t i) const { behind_value *= p.objects[i].transmission_rgb; }
  Value fresnel_light(std::size_t i, std::size_t e, double cos_theta, FresnelModel model) const {
    const ObjectTerms<RGB>& t = p.objects[i].rgb;
    if (model == FresnelModel::Schlick) return fresnel_schlick_colour(cos_theta, t.object_light[e], t.light[e]);
    return t.object_light[e];
  }
};

// Integrals of the products, seen through the filter set `mask` (exact_terms.hpp).
struct ExactShading {
  using Value = RGB;
  const ExactTerms& exact;
  const RenderPlan& plan;
  const ExactMaskTerms* m;
  const ExactObjectTerms& object(std::size_t i) const {
    const auto& o = m->objects[i];
    if (!o) throw Error("exact path: an object was reached through a filter set the plan did not find");
    return *o;
  }
  const ObjectTerms<RGB>& terms(std::size_t i) const { return object(i).rgb; }
  const Value& white() const { return m->white; }
  const Value& background() const { return m->background; }
  // Behind a filter the products carry its transmission: T(λ) is inside the integrals.
  ExactShading behind(std::size_t i) const {
    if (plan.filter_bit[i] < 0) return *this;
    return {exact, plan, &exact.mask_terms(m->mask | FilterMask{1} << plan.filter_bit[i])};
  }
  void filter(Value&, std::size_t) const {}
  Value fresnel_light(std::size_t i, std::size_t e, double cos_theta, FresnelModel model) const {
    const ExactObjectTerms& o = object(i);
    switch (model) {
      case FresnelModel::NormalIncidence: return o.rgb.object_light[e];
      case FresnelModel::Schlick:
        return fresnel_schlick_colour(cos_theta, o.rgb.object_light[e], o.rgb.light[e]);
      case FresnelModel::ExactConductor:
      case FresnelModel::CookTorranceFromR: return o.fresnel(cos_theta, o.fresnel_output[e]);
    }
    return o.rgb.object_light[e];
  }
};

// Coefficients on the scene's linear basis (linear_basis_scene.hpp). Value holds m
// coefficients, not a spectrum: filtering multiplies by the transmission's m × m matrix.
struct LinearBasisShading {
  using Value = Spectrum;
  const LinearBasisScene& b;
  const ObjectTerms<Spectrum>& terms(std::size_t i) const { return b.objects[i]; }
  const Value& white() const { return b.white; }
  const Value& background() const { return b.background; }
  LinearBasisShading behind(std::size_t) const { return *this; }
  void filter(Value& behind_value, std::size_t i) const { behind_value = (b.transmission[i] * behind_value.matrix()).array(); }
  Value fresnel_light(std::size_t i, std::size_t e, double cos_theta, FresnelModel model) const {
    if (model == FresnelModel::NormalIncidence) return b.objects[i].object_light[e];
    const Spectrum s = fresnel_times_light(b.full->objects[i], e, cos_theta, model);
    return (b.basis.transpose() * s.matrix()).array();
  }
};

}  // namespace specshade
