#include "shading/render/renderer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "shading/render/approximations.hpp"
#include "shading/render/evaluation_paths.hpp"
#include "shading/render/exact_terms.hpp"
#include "shading/render/hero_band_sampler.hpp"
#include "shading/render/linear_basis_scene.hpp"
#include "shading/render/parallel_rows.hpp"
#include "shading/render/prepared_scene.hpp"
#include "shading/render/ray_hits.hpp"
#include "shading/render/render_plan.hpp"
#include "shading/render/shade.hpp"
#include "spectral/enum_names.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

constexpr std::array kEvaluationPathNames{EnumName<EvaluationPath>{EvaluationPath::Spectral, "spectral"},
                                          EnumName<EvaluationPath>{EvaluationPath::RGBShortcut, "rgb"},
                                          EnumName<EvaluationPath>{EvaluationPath::Exact, "exact"}};
constexpr std::array kRGBLightsNames{EnumName<RGBLights>{RGBLights::Actual, "actual"},
                                     EnumName<RGBLights>{RGBLights::Main, "main"},
                                     EnumName<RGBLights>{RGBLights::White, "white"}};

}  // namespace

EvaluationPath parse_evaluation_path(std::string_view name) {
  return parse_enum(name, kEvaluationPathNames, "evaluation path");
}

std::string to_string(EvaluationPath path) { return enum_name(path, kEvaluationPathNames); }

EvaluationPath automatic_path(const Scene& scene) {
  return scene_approximations(scene, RGBLights::Actual).empty() ? EvaluationPath::RGBShortcut : EvaluationPath::Exact;
}

RGBLights parse_rgb_lights(std::string_view name) { return parse_enum(name, kRGBLightsNames, "RGB light assumption"); }

std::string to_string(RGBLights lights) { return enum_name(lights, kRGBLightsNames); }

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Render render(const Scene& scene, const RenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const RenderPlan plan = plan_render(scene, options.threads);
  const bool spectral = options.path == EvaluationPath::Spectral;
  const bool exact = options.path == EvaluationPath::Exact;
  const SpectralSampling sampling = spectral ? options.sampling : SpectralSampling::Grid;
  if (spectral && options.keep_spectrum && sampling != SpectralSampling::Grid)
    throw InvalidArgument("a spectrum per pixel is kept only with grid sampling");
  if (sampling == SpectralSampling::HeroWavelength && options.hero_samples < 1)
    throw InvalidArgument("hero-wavelength sampling needs at least 1 sample per pixel");
  // The exact path, hero wavelengths and the linear basis work on 1 nm over the scene's range;
  // the exact path with every light's own spectrum.
  const SpectralShape one_nm{scene.wavelengths.start_nm, scene.wavelengths.end_nm, 1.0};
  const bool on_1nm = exact || sampling != SpectralSampling::Grid;
  const SpectralGrid grid = on_1nm ? SpectralGrid(one_nm)
                            : spectral && options.grid ? *options.grid
                                                       : SpectralGrid(scene.wavelengths);
  const PreparedScene p = prepare_scene(scene, grid, exact ? RGBLights::Actual : options.rgb_lights);
  std::optional<ExactTerms> exact_terms;
  if (exact) exact_terms.emplace(scene, p, plan, options.delta_E00_tolerance);
  std::optional<LinearBasisScene> basis;
  if (sampling == SpectralSampling::LinearBasis) basis.emplace(project_scene(p, options.basis_components));

  Render out{ImageRGB(scene.width, scene.height),
             std::vector<std::uint8_t>(static_cast<std::size_t>(scene.width) * static_cast<std::size_t>(scene.height), 0),
             std::nullopt, 0, 0, exact_terms ? exact_terms->table_count() : 0};
  if (spectral && options.keep_spectrum) out.spectrum.emplace(scene.width, scene.height, p.grid.wavelengths_nm());
  out.setup_seconds = seconds_since(start);
  const auto pixels_start = std::chrono::steady_clock::now();

  auto render_rows = [&](int first_row, int step) {
    std::vector<Hit> hits;
    ShadeScratch<RGB> rgb_scratch;
    ShadeScratch<Spectrum> spectrum_scratch;
    std::optional<HeroBandSampler> hero;
    if (sampling == SpectralSampling::HeroWavelength) hero.emplace(p);
    for (int y = first_row; y < scene.height; y += step) {
      for (int x = 0; x < scene.width; ++x) {
        const Eigen::Vector2d c = pixel_centre(scene, x, y);
        hits_along(scene, c.x(), c.y(), hits);
        RGB rgb;
        if (hits.empty()) {
          rgb = exact ? exact_terms->mask_terms(0).background : p.background_rgb;
          if (out.spectrum) {
            auto pixel = out.spectrum->spectrum(x, y);
            for (Eigen::Index i = 0; i < p.background_spectrum.size(); ++i)
              pixel[static_cast<std::size_t>(i)] = static_cast<float>(p.background_spectrum(i));
          }
        } else if (exact) {
          rgb = shade(ExactPath{*exact_terms, plan, &exact_terms->mask_terms(0)}, p, plan, hits, 0, rgb_scratch);
        } else if (!spectral) {
          rgb = shade(RGBPath{p}, p, plan, hits, 0, rgb_scratch);
        } else if (hero) {
          const std::uint64_t pixel_index = static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(scene.width) +
                                            static_cast<std::uint64_t>(x);
          Pcg32 rng(options.seed, pixel_index);  // one stream per pixel: independent of the threads
          rgb = hero->pixel(plan, hits, options.hero_samples, rng);
        } else if (basis) {
          Spectrum sigma = shade(LinearBasisPath{*basis}, p, plan, hits, 0, spectrum_scratch);
          make_finite(sigma);
          rgb = (basis->to_CIE_RGB * sigma.matrix()).array();
        } else {
          Spectrum S = shade(SpectralPath{p}, p, plan, hits, 0, spectrum_scratch);
          make_finite(S);
          rgb = p.grid.integrate(S);
          if (out.spectrum) {
            auto pixel = out.spectrum->spectrum(x, y);
            for (Eigen::Index i = 0; i < S.size(); ++i) pixel[static_cast<std::size_t>(i)] = static_cast<float>(S(i));
          }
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
