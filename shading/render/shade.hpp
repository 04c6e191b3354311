#pragma once
// One pixel's value from the paper's models along a ray's hits (nearest first), written once for
// every evaluation path. A Path (evaluation_paths.hpp) says where an object's λ-products come
// from, how light behind a filter is filtered and what the Fresnel-weighted light of a metal
// is; the models themselves are phong.hpp, translucency.hpp and metal.hpp.

#include <algorithm>
#include <cmath>
#include <deque>
#include <span>
#include <vector>

#include "shading/render/prepared_scene.hpp"
#include "shading/render/ray_hits.hpp"
#include "shading/render/render_plan.hpp"

namespace specshade {

// The lit terms shade() builds, kept from pixel to pixel: one list per depth along the ray
// (a translucent object's list stays in use while the objects behind it are shaded), so once
// the lists have grown no pixel allocates, and spectra are assigned into storage of their
// size. One per thread.
template <class Value>
class ShadeScratch {
 public:
  std::vector<LitTerm<Value>>& lights_at(std::size_t depth) {
    while (per_depth_.size() <= depth) per_depth_.emplace_back();  // a deque: earlier lists stay put
    return per_depth_[depth];
  }

 private:
  std::deque<std::vector<LitTerm<Value>>> per_depth_;
};

// The value seen along hits[index...]: the background past the last hit. Only the lights the
// plan found active for an object are evaluated (the others add exactly 0).
template <class Path>
typename Path::Value shade(const Path& path, const PreparedScene& p, const RenderPlan& plan, const std::vector<Hit>& hits,
                           std::size_t index, ShadeScratch<typename Path::Value>& scratch) {
  using Value = typename Path::Value;
  if (index >= hits.size()) return path.background();
  const Hit& hit = hits[index];
  const auto i = static_cast<std::size_t>(hit.object);
  const Model& model = p.objects[i].object->model;
  const ObjectTerms<Value>& t = path.terms(i);
  const std::vector<std::size_t>& active = plan.objects[i].active_lights;  // the others add 0
  const Eigen::Vector3d V(0, 0, 1);
  std::vector<LitTerm<Value>>& lights = scratch.lights_at(index);
  lights.resize(active.size());
  for (std::size_t k = 0; k < active.size(); ++k) {
    const std::size_t e = active[k];
    lights[k].object = t.object_light[e];
    lights[k].light = t.light[e];
    lights[k].weight = p.light_weights[e];
    lights[k].geometry = ShadingGeometry::from_directions(hit.normal, p.light_directions[e], V);
  }
  const std::span<const LitTerm<Value>> span(lights);
  switch (model.kind) {
    case ModelKind::Phong: return phong<Value>(t.ambient_object, span, model.phong);
    case ModelKind::PhongWhiteHighlight: return phong_white_highlight<Value>(t.ambient_object, span, path.white(), model.phong);
    case ModelKind::Translucent: {
      Value behind = shade(path.behind(i), p, plan, hits, index + 1, scratch);
      if (model.translucency.filter) path.filter(behind, i);
      const double cos_view = std::clamp(hit.normal.dot(V), 0.0, 1.0);
      return translucent<Value>(behind, t.ambient_object, span, path.white(), cos_view, model.translucency);
    }
    case ModelKind::MetalMicrofacet:
    case ModelKind::MetalHalfVector:
    case ModelKind::MetalMirror: break;
  }
  // Metals: the per-light term is the Fresnel-weighted light at this pixel's V·H.
  const MetalParameters& m = model.metal;
  for (std::size_t k = 0; k < lights.size(); ++k)
    if (lights[k].geometry.lit && lights[k].geometry.has_half_vector)
      lights[k].object = path.fresnel_light(i, active[k], lights[k].geometry.cos_half_view, m.fresnel);
  const Value ambient = m.d * t.ambient_object;  // I_a = d I_w, R_a = R (assumptions 1, 4)
  if (model.kind == ModelKind::MetalMicrofacet) {
    auto distribution_for = [&](std::size_t k) {
      const std::size_t e = active[k];
      const std::vector<BeckmannLobe>& lobes =
          m.lobes_per_light.empty() ? m.lobes : m.lobes_per_light[std::min(e, m.lobes_per_light.size() - 1)];
      return [&lobes](double cos_alpha) { return two_lobe_beckmann(lobes, cos_alpha); };
    };
    return metal_microfacet<Value>(ambient, span, distribution_for,
                                   m.normalised ? kEq12SpecularScale : kEq11SpecularScale);
  }
  auto lobes_for = [&](std::size_t k) {
    const std::size_t e = active[k];
    if (m.cosine_lobes_per_light.empty()) return std::span<const CosineLobe>();
    return std::span<const CosineLobe>(m.cosine_lobes_per_light[std::min(e, m.cosine_lobes_per_light.size() - 1)]);
  };
  return metal_cosine_power<Value>(ambient, span, lobes_for,
                                   model.kind == ModelKind::MetalHalfVector ? CosinePowerForm::HalfVector
                                                                            : CosinePowerForm::MirrorDirection);
}

// Replaces anything non-finite by 0 (no NaN or Inf leaves the renderer).
template <class Value>
void make_finite(Value& v) {
  if (!v.allFinite()) v = v.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; });
}

}  // namespace specshade
