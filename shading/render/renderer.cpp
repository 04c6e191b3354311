#include "shading/render/renderer.hpp"

#include <chrono>
#include <variant>

#include "shading/render/evaluation_paths.hpp"
#include "shading/render/exact_terms.hpp"
#include "shading/render/hero_band_sampler.hpp"
#include "shading/render/linear_basis_scene.hpp"
#include "shading/render/parallel_rows.hpp"
#include "shading/render/prepared_scene.hpp"
#include "shading/render/ray_hits.hpp"
#include "shading/render/render_plan.hpp"
#include "shading/render/shade.hpp"
#include "shading/render/thread_cpu_time.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// What every path's render shares: the scene, its plan, the threads and when the render began.
struct RenderContext {
  const Scene& scene;
  const RenderPlan& plan;
  int threads;
  Clock::time_point start;
};

// The image before shading: black, nothing covered.
Render blank_render(const Scene& scene) {
  const auto pixels = static_cast<std::size_t>(scene.width) * static_cast<std::size_t>(scene.height);
  return {ImageRGB(scene.width, scene.height), std::vector<std::uint8_t>(pixels, 0), std::vector<std::int32_t>(pixels, -1),
          std::nullopt};
}

// The pixels of one path, for shade_pixels below: background(x, y) where the ray hits nothing,
// pixel(x, y, hits, scratch) otherwise; Scratch is what a thread keeps from pixel to pixel.

struct RGBPixels {
  using Scratch = ShadeScratch<RGB>;
  const PreparedScene& p;
  const RenderPlan& plan;
  Scratch scratch() const { return {}; }
  RGB background(int, int) const { return p.background_rgb; }
  RGB pixel(int, int, const std::vector<Hit>& hits, Scratch& scratch) const {
    return shade(RGBShading{p}, p, plan, hits, 0, scratch);
  }
};

struct ExactPixels {
  using Scratch = ShadeScratch<RGB>;
  const PreparedScene& p;
  const RenderPlan& plan;
  const ExactTerms& exact;
  Scratch scratch() const { return {}; }
  RGB background(int, int) const { return exact.mask_terms(0).background; }
  RGB pixel(int, int, const std::vector<Hit>& hits, Scratch& scratch) const {
    return shade(ExactShading{exact, plan, &exact.mask_terms(0)}, p, plan, hits, 0, scratch);
  }
};

// S(λ) on the grid of p, integrated; also stored per pixel when `spectrum` is not null.
struct GridPixels {
  using Scratch = ShadeScratch<Spectrum>;
  const PreparedScene& p;
  const RenderPlan& plan;
  SpectralImage* spectrum;
  Scratch scratch() const { return {}; }
  RGB background(int x, int y) const {
    if (spectrum) store(x, y, p.background_spectrum);
    return p.background_rgb;
  }
  RGB pixel(int x, int y, const std::vector<Hit>& hits, Scratch& scratch) const {
    Spectrum S = shade(SpectralShading{p}, p, plan, hits, 0, scratch);
    make_finite(S);
    const RGB rgb = p.grid.integrate(S);
    if (spectrum) store(x, y, S);
    return rgb;
  }
  void store(int x, int y, const Spectrum& S) const {
    auto pixel = spectrum->spectrum(x, y);
    for (Eigen::Index i = 0; i < S.size(); ++i) pixel[static_cast<std::size_t>(i)] = static_cast<float>(S(i));
  }
};

struct HeroPixels {
  using Scratch = HeroBandSampler;
  const PreparedScene& p;
  const RenderPlan& plan;
  HeroSampling sampling;
  int width;
  Scratch scratch() const { return HeroBandSampler(p); }
  RGB background(int, int) const { return p.background_rgb; }
  RGB pixel(int x, int y, const std::vector<Hit>& hits, Scratch& hero) const {
    const std::uint64_t pixel_index =
        static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(width) + static_cast<std::uint64_t>(x);
    Pcg32 rng(sampling.seed, pixel_index);  // one stream per pixel: independent of the threads
    return hero.pixel(plan, hits, sampling.samples, rng);
  }
};

struct BasisPixels {
  using Scratch = ShadeScratch<Spectrum>;
  const PreparedScene& p;
  const RenderPlan& plan;
  const LinearBasisScene& basis;
  Scratch scratch() const { return {}; }
  RGB background(int, int) const { return p.background_rgb; }
  RGB pixel(int, int, const std::vector<Hit>& hits, Scratch& scratch) const {
    Spectrum sigma = shade(LinearBasisShading{basis}, p, plan, hits, 0, scratch);
    make_finite(sigma);
    return (basis.to_CIE_RGB * sigma.matrix()).array();
  }
};

// Shades every pixel of `out` with one path's Pixels, rows spread over the threads; the set-up
// time is what passed since the render began.
template <class Pixels>
void shade_pixels(const RenderContext& c, const Pixels& pixels, Render& out) {
  out.setup_seconds = seconds_since(c.start);
  const auto pixels_start = Clock::now();
  const Scene& scene = c.scene;
  std::vector<double> cpu_seconds(static_cast<std::size_t>(thread_count(c.threads)), 0.0);
  run_on_rows(c.threads, scene.height, [&](int thread, RowQueue& rows) {
    const double cpu_start = thread_cpu_seconds();
    std::vector<Hit> hits;
    typename Pixels::Scratch scratch = pixels.scratch();
    for (int y; rows.next(y);) {
      for (int x = 0; x < scene.width; ++x) {
        const Eigen::Vector2d centre = pixel_centre(scene, x, y);
        hits_along(scene, centre.x(), centre.y(), hits);
        RGB rgb = hits.empty() ? pixels.background(x, y) : pixels.pixel(x, y, hits, scratch);
        make_finite(rgb);
        out.cie_rgb.at(x, y) = rgb.cast<float>();
        const std::size_t index = static_cast<std::size_t>(y) * static_cast<std::size_t>(scene.width) + static_cast<std::size_t>(x);
        out.coverage[index] = hits.empty() ? 0 : 1;
        out.front_object[index] = hits.empty() ? -1 : hits.front().object;
      }
    }
    cpu_seconds[static_cast<std::size_t>(thread)] = thread_cpu_seconds() - cpu_start;
  });
  out.pixel_seconds = seconds_since(pixels_start);
  for (const double s : cpu_seconds) out.pixel_cpu_seconds += s;
}

// The exact path, hero wavelengths and the linear basis work on 1 nm over the scene's range.
SpectralGrid one_nm_grid(const Scene& scene) {
  return SpectralGrid(SpectralShape{scene.wavelengths.start_nm, scene.wavelengths.end_nm, 1.0});
}

Render render_on(const RenderContext& c, const RGBPath& path) {
  const PreparedScene p = prepare_scene(c.scene, SpectralGrid(c.scene.wavelengths), path.lights);
  Render out = blank_render(c.scene);
  shade_pixels(c, RGBPixels{p, c.plan}, out);
  return out;
}

// With every light's own spectrum.
Render render_on(const RenderContext& c, const ExactPath& path) {
  const PreparedScene p = prepare_scene(c.scene, one_nm_grid(c.scene), RGBLights::Actual);
  const ExactTerms exact(c.scene, p, c.plan, path.tolerance_delta_E00);
  Render out = blank_render(c.scene);
  out.fresnel_tables = exact.table_count();
  out.fresnel_table_evaluations = exact.table_evaluations();
  out.largest_fresnel_table = exact.largest_table();
  out.largest_dense_fresnel_table = exact.largest_dense_table();
  shade_pixels(c, ExactPixels{p, c.plan, exact}, out);
  return out;
}

Render render_on(const RenderContext& c, const GridSampling& sampling, bool keep_spectrum) {
  const PreparedScene p =
      prepare_scene(c.scene, sampling.grid ? *sampling.grid : SpectralGrid(c.scene.wavelengths), RGBLights::Actual);
  Render out = blank_render(c.scene);
  if (keep_spectrum) out.spectrum.emplace(c.scene.width, c.scene.height, p.grid.wavelengths_nm());
  shade_pixels(c, GridPixels{p, c.plan, out.spectrum ? &*out.spectrum : nullptr}, out);
  return out;
}

Render render_on(const RenderContext& c, const HeroSampling& sampling) {
  if (sampling.samples < 1) throw InvalidArgument("hero-wavelength sampling needs at least 1 sample per pixel");
  const PreparedScene p = prepare_scene(c.scene, one_nm_grid(c.scene), RGBLights::Actual);
  Render out = blank_render(c.scene);
  shade_pixels(c, HeroPixels{p, c.plan, sampling, c.scene.width}, out);
  return out;
}

Render render_on(const RenderContext& c, const BasisSampling& sampling) {
  const PreparedScene p = prepare_scene(c.scene, one_nm_grid(c.scene), RGBLights::Actual);
  const LinearBasisScene basis = project_scene(p, sampling.components);
  Render out = blank_render(c.scene);
  shade_pixels(c, BasisPixels{p, c.plan, basis}, out);
  return out;
}

// The visitor of a variant from one lambda per alternative.
template <class... Lambdas>
struct Overloaded : Lambdas... {
  using Lambdas::operator()...;
};
// Clang 14 does not deduce aggregate template arguments (P1816) without this guide.
template <class... Lambdas>
Overloaded(Lambdas...) -> Overloaded<Lambdas...>;

Render render_on(const RenderContext& c, const SpectralPath& path) {
  if (path.keep_spectrum && !std::holds_alternative<GridSampling>(path.sampling))
    throw InvalidArgument("a spectrum per pixel is kept only with grid sampling");
  return std::visit(Overloaded{[&](const GridSampling& grid) -> Render { return render_on(c, grid, path.keep_spectrum); },
                               [&](const auto& sampling) -> Render { return render_on(c, sampling); }},
                    path.sampling);
}

}  // namespace

Render render(const Scene& scene, const RenderOptions& options) {
  const auto start = Clock::now();
  const RenderPlan plan = plan_render(scene, options.threads);
  const RenderContext context{scene, plan, options.threads, start};
  return std::visit([&context](const auto& path) { return render_on(context, path); }, options.path);
}

}  // namespace specshade
