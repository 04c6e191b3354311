#include "shading/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <thread>

#include "shading/approximations.hpp"
#include "shading/exact_terms.hpp"
#include "shading/prepared_scene.hpp"
#include "shading/ray_hits.hpp"
#include "shading/render_plan.hpp"
#include "spectral/errors.hpp"

namespace specshade {

EvaluationPath parse_evaluation_path(std::string_view name) {
  if (name == "spectral") return EvaluationPath::Spectral;
  if (name == "rgb") return EvaluationPath::RGBShortcut;
  if (name == "exact") return EvaluationPath::Exact;
  throw InvalidArgument("unknown evaluation path '" + std::string(name) + "' (expected spectral, rgb or exact)");
}

std::string to_string(EvaluationPath path) {
  switch (path) {
    case EvaluationPath::Spectral: return "spectral";
    case EvaluationPath::RGBShortcut: return "rgb";
    case EvaluationPath::Exact: return "exact";
  }
  return "?";
}

EvaluationPath automatic_path(const Scene& scene) {
  return scene_approximations(scene, RGBLights::Actual).empty() ? EvaluationPath::RGBShortcut : EvaluationPath::Exact;
}

RGBLights parse_rgb_lights(std::string_view name) {
  if (name == "actual") return RGBLights::Actual;
  if (name == "main") return RGBLights::Main;
  if (name == "white") return RGBLights::White;
  throw InvalidArgument("unknown RGB light assumption '" + std::string(name) + "' (expected actual, main or white)");
}

std::string to_string(RGBLights lights) {
  switch (lights) {
    case RGBLights::Actual: return "actual";
    case RGBLights::Main: return "main";
    case RGBLights::White: return "white";
  }
  return "?";
}

namespace {

// What differs between the evaluation paths, for shade() below: where an object's terms come
// from, how the light behind a filter is filtered, and the Fresnel-weighted light of a metal.

// S(λ) per pixel.
struct SpectralPath {
  using Value = Spectrum;
  const PreparedScene& p;
  const ObjectTerms<Spectrum>& terms(std::size_t i) const { return p.objects[i].spectral; }
  const Value& white() const { return p.white_spectrum; }
  const Value& background() const { return p.background_spectrum; }
  SpectralPath behind(std::size_t) const { return *this; }
  void filter(Value& behind_value, std::size_t i) const { behind_value *= p.objects[i].transmission_spectral; }
  Value fresnel_light(std::size_t i, std::size_t e, double cos_theta, FresnelModel model) const {
    return fresnel_times_light(p.objects[i], e, cos_theta, model);
  }
};

// The paper's shortcut. In RGB there is no λ: F(λ, θ) ≈ F(λ, 0) folded into C_0
// (assumption 3), or Schlick's form on the RGB colours, C_0 + (C_s − C_0)(1 − cos θ)^5 (which
// is the integral of the spectral Schlick term: it is linear in R). eq. (19) and the conductor
// term need a spectrum, so the RGB path makes assumption 3 for them.
struct RGBPath {
  using Value = RGB;
  const PreparedScene& p;
  const ObjectTerms<RGB>& terms(std::size_t i) const { return p.objects[i].rgb; }
  const Value& white() const { return p.white_rgb; }
  const Value& background() const { return p.background_rgb; }
  RGBPath behind(std::size_t) const { return *this; }
  void filter(Value& behind_value, std::size_t i) const { behind_value *= p.objects[i].transmission_rgb; }
  Value fresnel_light(std::size_t i, std::size_t e, double cos_theta, FresnelModel model) const {
    const ObjectTerms<RGB>& t = p.objects[i].rgb;
    if (model == FresnelModel::Schlick) return t.object_light[e] + (t.light[e] - t.object_light[e]) * std::pow(1.0 - cos_theta, 5);
    return t.object_light[e];
  }
};

// Integrals of the products, seen through the filter set `mask` (exact_terms.hpp).
struct ExactPath {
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
  ExactPath behind(std::size_t i) const {
    if (plan.filter_bit[i] < 0) return *this;
    return {exact, plan, &exact.mask_terms(m->mask | FilterMask{1} << plan.filter_bit[i])};
  }
  void filter(Value&, std::size_t) const {}
  Value fresnel_light(std::size_t i, std::size_t e, double cos_theta, FresnelModel model) const {
    const ExactObjectTerms& o = object(i);
    switch (model) {
      case FresnelModel::NormalIncidence: return o.rgb.object_light[e];
      case FresnelModel::Schlick:
        return o.rgb.object_light[e] + (o.rgb.light[e] - o.rgb.object_light[e]) * std::pow(1.0 - cos_theta, 5);
      case FresnelModel::ExactConductor:
      case FresnelModel::CookTorranceFromR: return o.fresnel[e](cos_theta);
    }
    return o.rgb.object_light[e];
  }
};

template <class Path>
typename Path::Value shade(const Path& path, const PreparedScene& p, const RenderPlan& plan, const std::vector<Hit>& hits,
                           std::size_t index) {
  using Value = typename Path::Value;
  if (index >= hits.size()) return path.background();
  const Hit& hit = hits[index];
  const auto i = static_cast<std::size_t>(hit.object);
  const Model& model = p.objects[i].object->model;
  const ObjectTerms<Value>& t = path.terms(i);
  const std::vector<std::size_t>& active = plan.objects[i].active_lights;  // the others add 0
  const Eigen::Vector3d V(0, 0, 1);
  std::vector<LitTerm<Value>> lights;
  lights.reserve(active.size());
  for (std::size_t e : active)
    lights.push_back({t.object_light[e], t.light[e], p.light_weights[e],
                      ShadingGeometry::from_directions(hit.normal, p.light_directions[e], V)});
  const std::span<const LitTerm<Value>> span(lights);
  switch (model.kind) {
    case ModelKind::Phong: return phong<Value>(t.ambient_object, span, model.phong);
    case ModelKind::PhongWhiteHighlight: return phong_white_highlight<Value>(t.ambient_object, span, path.white(), model.phong);
    case ModelKind::Translucent: {
      Value behind = shade(path.behind(i), p, plan, hits, index + 1);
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

// Runs rows(first_row, step) on the threads, rows interleaved; an exception in any of them
// is rethrown here.
template <class Rows>
void run_on_threads(int requested_threads, const Rows& rows) {
  const int threads =
      std::max(1, requested_threads > 0 ? requested_threads : static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  auto guarded = [&](int t) {
    try {
      rows(t, threads);
    } catch (...) {
      errors[static_cast<std::size_t>(t)] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(guarded, t);
  guarded(0);
  for (auto& w : workers) w.join();
  for (const auto& error : errors)
    if (error) std::rethrow_exception(error);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Render render(const Scene& scene, const RenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const RenderPlan plan = plan_render(scene);
  const bool exact = options.path == EvaluationPath::Exact;
  // The exact path integrates on 1 nm over the scene's range, with every light's own spectrum.
  const SpectralShape wavelengths =
      exact ? SpectralShape{scene.wavelengths.start_nm, scene.wavelengths.end_nm, 1.0} : scene.wavelengths;
  const PreparedScene p = prepare_scene(scene, wavelengths, exact ? RGBLights::Actual : options.rgb_lights);
  std::optional<ExactTerms> exact_terms;
  if (exact) exact_terms.emplace(scene, p, plan, options.delta_E00_tolerance);

  Render out{ImageRGB(scene.width, scene.height),
             std::vector<std::uint8_t>(static_cast<std::size_t>(scene.width) * static_cast<std::size_t>(scene.height), 0),
             std::nullopt, 0, 0, exact_terms ? exact_terms->table_count() : 0};
  if (options.path == EvaluationPath::Spectral && options.keep_spectrum)
    out.spectrum.emplace(scene.width, scene.height, p.grid.wavelengths_nm());
  out.setup_seconds = seconds_since(start);
  const auto pixels_start = std::chrono::steady_clock::now();

  auto render_rows = [&](int first_row, int step) {
    std::vector<Hit> hits;
    for (int y = first_row; y < scene.height; y += step) {
      for (int x = 0; x < scene.width; ++x) {
        const Eigen::Vector2d c = pixel_centre(scene, x, y);
        hits_along(scene, c.x(), c.y(), hits);
        RGB rgb;
        if (options.path == EvaluationPath::Spectral) {
          Spectrum S = hits.empty() ? p.background_spectrum : shade(SpectralPath{p}, p, plan, hits, 0);
          make_finite(S);
          rgb = hits.empty() ? p.background_rgb : RGB(p.grid.integrate(S));
          if (out.spectrum) {
            auto pixel = out.spectrum->spectrum(x, y);
            for (Eigen::Index i = 0; i < S.size(); ++i) pixel[static_cast<std::size_t>(i)] = static_cast<float>(S(i));
          }
        } else if (exact) {
          rgb = shade(ExactPath{*exact_terms, plan, &exact_terms->mask_terms(0)}, p, plan, hits, 0);
        } else {
          rgb = hits.empty() ? p.background_rgb : shade(RGBPath{p}, p, plan, hits, 0);
        }
        make_finite(rgb);
        out.cie_rgb.at(x, y) = rgb.cast<float>();
        out.coverage[static_cast<std::size_t>(y) * static_cast<std::size_t>(scene.width) + static_cast<std::size_t>(x)] =
            hits.empty() ? 0 : 1;
      }
    }
  };
  run_on_threads(options.threads, render_rows);
  out.pixel_seconds = seconds_since(pixels_start);
  return out;
}

}  // namespace specshade
