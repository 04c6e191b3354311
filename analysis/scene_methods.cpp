#include "analysis/scene_methods.hpp"

#include "analysis/timing_spread.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <thread>
#include <utility>

#include "analysis/colour_error.hpp"
#include "analysis/error_statistics.hpp"
#include "shading/models/metal_ior.hpp"
#include "shading/render/renderer.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/errors.hpp"
#include "spectral/sample_colours.hpp"
#include "spectral/integration/wavelength_rule.hpp"
#include "spectral/spectral_grid.hpp"

namespace specshade {

namespace {

// One method: the render options and, for brute force, the wavelength interval.
struct SceneMethod {
  std::string name;
  MethodFamily family;
  std::size_t parameter;
  RenderOptions options;
  double interval_nm = 0;  // > 0: the scene's wavelengths at this interval
  Render run(const Scene& scene) const {
    if (interval_nm <= 0) return render(scene, options);
    Scene at = scene;
    at.wavelengths.interval_nm = interval_nm;
    return render(at, options);
  }
};

// Timings of several methods on one scene, measured interleaved: round r measures every
// method once, in turn (A B C … A B C …), so that a change in the machine's load over the
// rounds reaches every method alike instead of whichever ran at that moment. A method's
// measurement in a round renders it again until min_round_seconds have passed (at least once)
// and keeps the fastest render: the time a render takes is its work plus whatever the machine
// added (another process holding a core, a thread woken late), never less, so the least
// disturbed of several renders is the one that measures the work (the minimum as the robust
// estimator: Chen & Revels 2016, "Robust benchmarking in noisy environments", arXiv:1608.04295).
// Per method, over the rounds: the spread of the shading time per pixel and of the set-up time
// (planning, sampling spectra, integrating, tabulating: once per scene, whatever its size),
// apart.
struct Timed {
  Render render;  // the last of the runs
  TimingSpread shading_ns_per_pixel;      // wall time
  TimingSpread shading_cpu_ns_per_pixel;  // CPU time of the shading threads
  TimingSpread setup_ns;
  std::vector<double> shading_seconds;      // one per round, in round order
  std::vector<double> shading_cpu_seconds;  // likewise
};

std::vector<Timed> timed_interleaved(const std::vector<std::function<Render(const Scene&)>>& runs, const Scene& scene,
                                     std::size_t rounds, double min_round_seconds) {
  using Clock = std::chrono::steady_clock;
  std::vector<std::vector<double>> shading(runs.size()), cpu(runs.size()), setups(runs.size());
  std::vector<std::optional<Render>> last(runs.size());
  for (std::size_t r = 0; r < std::max<std::size_t>(rounds, 1); ++r)
    for (std::size_t m = 0; m < runs.size(); ++m) {
      const auto start = Clock::now();
      double fastest_shading = std::numeric_limits<double>::infinity(), fastest_cpu = fastest_shading,
             fastest_setup = fastest_shading;
      do {
        last[m].emplace(runs[m](scene));
        fastest_shading = std::min(fastest_shading, last[m]->pixel_seconds);
        fastest_cpu = std::min(fastest_cpu, last[m]->pixel_cpu_seconds);
        fastest_setup = std::min(fastest_setup, last[m]->setup_seconds);
      } while (std::chrono::duration<double>(Clock::now() - start).count() < min_round_seconds);
      shading[m].push_back(fastest_shading);
      cpu[m].push_back(fastest_cpu);
      setups[m].push_back(fastest_setup * 1e9);
    }
  const double ns_per_second_pixel = 1e9 / (static_cast<double>(scene.width) * scene.height);
  const auto per_pixel = [&](const std::vector<double>& seconds) {
    std::vector<double> ns;
    for (const double t : seconds) ns.push_back(t * ns_per_second_pixel);
    return timing_spread(std::move(ns));
  };
  std::vector<Timed> out;
  for (std::size_t m = 0; m < runs.size(); ++m)
    out.push_back({std::move(*last[m]), per_pixel(shading[m]), per_pixel(cpu[m]), timing_spread(setups[m]), shading[m], cpu[m]});
  return out;
}

ErrorStatistics delta_E00_statistics(const Render& reference, const Render& test) {
  const DeltaEImage d = delta_E00_image(reference.cie_rgb, test.cie_rgb, cie_rgb_display_white_XYZ());
  return error_statistics(d.delta_E, reference.coverage);
}

RenderOptions options(RenderPath path, const SceneMethodSettings& s) {
  RenderOptions o;
  o.path = std::move(path);
  o.threads = s.threads;
  return o;
}

Render brute_force(const Scene& scene, double interval_nm, const SceneMethodSettings& s) {
  Scene at = scene;
  at.wavelengths.interval_nm = interval_nm;
  return render(at, options(SpectralPath{}, s));
}

std::vector<SceneMethod> scene_methods(const Scene& scene, const SceneMethodSettings& s) {
  std::vector<SceneMethod> methods;
  const double start = scene.wavelengths.start_nm, end = scene.wavelengths.end_nm;
  const RenderOptions spectral = options(SpectralPath{}, s);
  for (RGBLights lights : {RGBLights::White, RGBLights::Actual}) {
    const RenderOptions o = options(RGBPath{lights}, s);
    methods.push_back({"RGB shortcut (" + to_string(lights) + " lights)", MethodFamily::RGBShortcut, 0, o});
  }
  for (std::size_t interval : {1, 5, 10, 20})
    methods.push_back({"brute force " + std::to_string(interval) + " nm", MethodFamily::BruteForce, interval, spectral,
                       static_cast<double>(interval)});
  // Point rules for r̄ḡb̄ as grids; built once here (their set-up is not per render).
  auto rule_method = [&](const TristimulusWeights& rule, MethodFamily family, std::size_t parameter) {
    RenderOptions o = spectral;
    o.path = SpectralPath{GridSampling{std::make_shared<const SpectralGrid>(rule)}};
    methods.push_back({rule.name, family, parameter, o});
  };
  const MultiSpectralDistributions& rgb = cmfs_CIE1931_RGB();
  const Eigen::RowVector3d l = CIE1931_RGB_luminance();
  for (std::size_t interval : {10, 20})
    rule_method(astm_e2022_rule(rgb, l, start, end, static_cast<double>(interval)), MethodFamily::ASTME2022, interval);
  for (std::size_t k : {3, 4, 6, 8, 12, 16})
    rule_method(gaussian_quadrature_rule(rgb, l, start, end, k, QuadratureWeight::AbsoluteLuminance),
                MethodFamily::GaussianQuadrature, k);
  for (int M : {1, 4, 16, 64}) {
    RenderOptions o = spectral;
    o.path = SpectralPath{HeroSampling{M, s.hero_seed}};
    methods.push_back({"hero x" + std::to_string(M), MethodFamily::HeroWavelength, static_cast<std::size_t>(M), o});
  }
  for (int m : {3, 4, 6, 8, 12}) {
    RenderOptions o = spectral;
    o.path = SpectralPath{BasisSampling{m}};
    methods.push_back({"Peercy m=" + std::to_string(m), MethodFamily::LinearBasis, static_cast<std::size_t>(m), o});
  }
  methods.push_back({"exact path", MethodFamily::ExactPath, 0, options(ExactPath{s.exact_tolerance}, s)});
  return methods;
}

Scene resized(Scene scene, int width, int height) {
  if (width > 0) scene.width = width;
  if (height > 0) scene.height = height;
  return scene;
}

}  // namespace

std::vector<MethodRow> evaluate_scene_methods(const Scene& scene_in, const SceneMethodSettings& settings) {
  const Scene scene = resized(scene_in, settings.width, settings.height);
  const Render reference = brute_force(scene, 1.0, settings);
  const std::vector<SceneMethod> methods = scene_methods(scene, settings);
  std::vector<std::function<Render(const Scene&)>> runs;
  for (const SceneMethod& m : methods) runs.emplace_back([&m](const Scene& sc) { return m.run(sc); });
  const std::vector<Timed> times = timed_interleaved(runs, scene, settings.timing_runs, settings.min_round_seconds);
  std::vector<MethodRow> rows;
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const SceneMethod& m = methods[i];
    const Timed& t = times[i];
    const ErrorStatistics e = delta_E00_statistics(reference, t.render);
    MethodRow row;
    row.name = m.name;
    row.family = m.family;
    row.parameter = m.parameter;
    row.ns_per_spectrum = t.shading_ns_per_pixel.median;
    row.ns_min = t.shading_ns_per_pixel.min;
    row.ns_max = t.shading_ns_per_pixel.max;
    row.setup_ns = t.setup_ns.median;
    row.cpu_ns_per_item = t.shading_cpu_ns_per_pixel.median;
    row.cpu_ns_min = t.shading_cpu_ns_per_pixel.min;
    row.cpu_ns_max = t.shading_cpu_ns_per_pixel.max;
    row.delta_E00_mean = e.mean;
    row.delta_E00_p95 = e.p95;
    row.delta_E00_max = e.max;
    rows.push_back(row);
  }
  return rows;
}

FigurePathRow evaluate_figure_paths(const PaperFigure& figure, const SceneMethodSettings& settings) {
  FigurePathRow row;
  row.figure = figure.id;
  double rgb_ns = 0, exact_ns = 0, brute_ns = 0;
  const std::size_t rounds = std::max<std::size_t>(settings.timing_runs, 1);
  std::vector<double> rgb_round_seconds(rounds, 0.0), exact_round_seconds(rounds, 0.0);
  std::vector<double> rgb_round_cpu(rounds, 0.0), exact_round_cpu(rounds, 0.0);
  for (const FigureTile& tile : figure.tiles) {
    const Scene& scene = tile.scene;
    const double pixels = static_cast<double>(scene.width) * scene.height;
    const std::vector<Timed> t = timed_interleaved(
        {[&](const Scene& sc) { return brute_force(sc, 1.0, settings); },
         [&](const Scene& sc) { return render(sc, options(RGBPath{}, settings)); },
         [&](const Scene& sc) { return render(sc, options(ExactPath{settings.exact_tolerance}, settings)); }},
        scene, rounds, settings.min_round_seconds);
    const Timed &reference = t[0], &rgb = t[1], &exact = t[2];
    row.pixels += static_cast<std::size_t>(pixels);
    brute_ns += reference.shading_ns_per_pixel.median * pixels;
    rgb_ns += rgb.shading_ns_per_pixel.median * pixels;
    exact_ns += exact.shading_ns_per_pixel.median * pixels;
    row.rgb_setup_ms += rgb.setup_ns.median * 1e-6;
    row.exact_setup_ms += exact.setup_ns.median * 1e-6;
    for (std::size_t r = 0; r < rounds; ++r) {
      rgb_round_seconds[r] += rgb.shading_seconds[r];
      exact_round_seconds[r] += exact.shading_seconds[r];
      rgb_round_cpu[r] += rgb.shading_cpu_seconds[r];
      exact_round_cpu[r] += exact.shading_cpu_seconds[r];
    }
    row.rgb_delta_E00_max = std::max(row.rgb_delta_E00_max, delta_E00_statistics(reference.render, rgb.render).max);
    row.exact_delta_E00_max = std::max(row.exact_delta_E00_max, delta_E00_statistics(reference.render, exact.render).max);
  }
  const double n = static_cast<double>(std::max<std::size_t>(row.pixels, 1));
  row.rgb_ns_per_pixel = rgb_ns / n;
  row.exact_ns_per_pixel = exact_ns / n;
  row.brute_force_1nm_ns_per_pixel = brute_ns / n;
  row.exact_over_rgb = row.exact_ns_per_pixel / row.rgb_ns_per_pixel;
  // The ratio within each round (the two paths measured back to back), and its spread.
  std::vector<double> ratios;
  std::vector<double> cpu_ratios;
  for (std::size_t r = 0; r < rounds; ++r) {
    ratios.push_back(exact_round_seconds[r] / rgb_round_seconds[r]);
    cpu_ratios.push_back(exact_round_cpu[r] / rgb_round_cpu[r]);
  }
  row.exact_over_rgb_per_round = timing_spread(std::move(ratios));
  row.exact_over_rgb_cpu_per_round = timing_spread(std::move(cpu_ratios));
  return row;
}

Scene conductor_scene(std::size_t lights, int width, int height) {
  static const std::array<const char*, 8> kSpectra = {"D65", "A", "F11", "LED-B1", "F2", "D50", "LED-V1", "FL3.1"};
  if (lights == 0 || lights > kSpectra.size())
    throw InvalidArgument("conductor_scene: 1 to 8 lights, got " + std::to_string(lights));
  Scene scene;
  scene.width = width;
  scene.height = height;
  scene.camera.view_width = 4.4;
  scene.background = SpectralDistribution::constant(0.0, scene.wavelengths, "black");
  for (std::size_t e = 0; e < lights; ++e) {
    // The main light at the upper right front, the others spread around the viewer.
    const double angle = std::numbers::pi / 4 + 2 * std::numbers::pi * static_cast<double>(e) / static_cast<double>(lights);
    const Eigen::Vector3d direction(std::cos(angle), std::sin(angle), 1.2);
    scene.lights.push_back({direction.normalized(), kSpectra[e], illuminant(kSpectra[e]), e == 0 ? 1.0 : 0.5});
  }
  Model model;
  model.kind = ModelKind::MetalMicrofacet;
  model.metal.d = 0.1;
  const auto lobes = lobes_from_constraint(0.1, 0.1, 0.4, 0.5);  // eq. (14)
  model.metal.lobes = {lobes.begin(), lobes.end()};
  model.metal.fresnel = FresnelModel::ExactConductor;
  model.metal.normalised = true;  // eq. (12)
  for (const auto& [name, x] : {std::pair{"Au", -1.1}, std::pair{"Cu", 1.1}}) {
    MultiSpectralDistributions nk = metal_ior(name);
    Material material{std::string("metal ") + name, normal_incidence_reflectance(nk), std::move(nk)};
    scene.objects.push_back({name, Sphere{{x, 0, 0}, 1.0}, model, std::move(material)});
  }
  return scene;
}

Scaling evaluate_scaling(const SceneMethodSettings& settings, int width, int height) {
  const auto paths = [&](const Scene& scene, int threads, std::vector<ScalingRow>& rows) {
    SceneMethodSettings at = settings;
    at.threads = threads;
    Scene five_nm = scene;
    five_nm.wavelengths.interval_nm = 5.0;
    const std::vector<Timed> t = timed_interleaved(
        {[&](const Scene& sc) { return render(sc, options(RGBPath{RGBLights::Actual}, at)); },
         [&](const Scene& sc) { return render(sc, options(ExactPath{settings.exact_tolerance}, at)); },
         [&](const Scene&) { return render(five_nm, options(SpectralPath{}, at)); }},
        scene, settings.timing_runs, settings.min_round_seconds);
    const std::array<const char*, 3> names = {"rgb (actual lights)", "exact", "spectral 5 nm"};
    std::vector<double> exact_over_rgb, cpu_exact_over_rgb;
    for (std::size_t r = 0; r < t[0].shading_seconds.size(); ++r) {
      exact_over_rgb.push_back(t[1].shading_seconds[r] / t[0].shading_seconds[r]);
      cpu_exact_over_rgb.push_back(t[1].shading_cpu_seconds[r] / t[0].shading_cpu_seconds[r]);
    }
    const TimingSpread ratio = timing_spread(std::move(exact_over_rgb)), cpu_ratio = timing_spread(std::move(cpu_exact_over_rgb));
    for (std::size_t i = 0; i < names.size(); ++i)
      rows.push_back({names[i], scene.lights.size(), scene.width, scene.height, threads, t[i].shading_ns_per_pixel,
                      t[i].shading_cpu_ns_per_pixel, t[i].setup_ns, ratio, cpu_ratio});
  };
  Scaling scaling;
  const int all_cores = settings.threads > 0 ? settings.threads : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  std::vector<int> thread_counts{1};
  if (all_cores > 1) thread_counts.push_back(all_cores);
  for (const int threads : thread_counts)
    for (const std::size_t lights : {1, 2, 4, 8}) paths(conductor_scene(lights, width, height), threads, scaling.light_rows);
  for (const double scale : {0.25, 0.5, 1.0, 2.0})
    paths(conductor_scene(2, std::max(8, static_cast<int>(std::lround(width * scale))),
                          std::max(8, static_cast<int>(std::lround(height * scale)))),
          all_cores, scaling.size_rows);
  return scaling;
}

}  // namespace specshade
