#include "analysis/comparison.hpp"

#include <chrono>

namespace specshade {

namespace {

ErrorSplit split(std::string name, std::string reference, std::string test, const Render& a, const Render& b) {
  ErrorSplit s{std::move(name), std::move(reference), std::move(test), {}, {}};
  s.delta_E00 = delta_E00_image(a.cie_rgb, b.cie_rgb, cie_rgb_display_white_XYZ()).delta_E;
  s.statistics = error_statistics(s.delta_E00, a.coverage);
  return s;
}

Render timed_render(const Scene& scene, const RenderOptions& options, double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  Render r = render(scene, options);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace

SceneComparison compare_scene(const Scene& scene, RGBLights assumption) {
  RenderOptions spectral_options;
  spectral_options.path = SpectralPath{};
  RenderOptions rgb_options;
  rgb_options.path = RGBPath{assumption};
  double seconds_spectral = 0, seconds_rgb = 0;
  Render spectral = timed_render(scene, spectral_options, seconds_spectral);
  Render rgb_assumed = timed_render(scene, rgb_options, seconds_rgb);
  rgb_options.path = RGBPath{RGBLights::Actual};
  Render rgb_actual = assumption == RGBLights::Actual ? rgb_assumed : render(scene, rgb_options);
  const std::string assumed = "rgb (" + to_string(assumption) + " lights)";
  ErrorSplit total = split("spectral vs " + assumed, "spectral", assumed, spectral, rgb_assumed);
  ErrorSplit lights = split("light assumption: rgb (actual lights) vs " + assumed, "rgb (actual lights)", assumed,
                            rgb_actual, rgb_assumed);
  ErrorSplit products = split("spectral products: spectral vs rgb (actual lights)", "spectral", "rgb (actual lights)",
                              spectral, rgb_actual);
  return {std::move(spectral), std::move(rgb_assumed), std::move(rgb_actual), assumption, std::move(total),
          std::move(lights), std::move(products), scene_approximations(scene, assumption), seconds_spectral, seconds_rgb};
}

}  // namespace specshade
