#include "analysis/comparison.hpp"

#include <chrono>
#include <cstdint>

#include "analysis/adopted_white.hpp"

namespace specshade {

namespace {

ErrorMeasure measure(const Scene& scene, const Render& a, const Eigen::Vector3d& white_a, const Render& b,
                     const Eigen::Vector3d& white_b) {
  ErrorMeasure m;
  m.reference_white_XYZ = white_a;
  m.test_white_XYZ = white_b;
  m.delta_E00 = delta_E00_image(a.cie_rgb, white_a, b.cie_rgb, white_b).delta_E;
  m.statistics = error_statistics(m.delta_E00, a.coverage);
  // One pass over the pixels, each value to the object in front.
  std::vector<std::vector<double>> by_object(scene.objects.size());
  for (std::size_t i = 0; i < m.delta_E00.size(); ++i)
    if (const std::int32_t object = a.front_object[i]; object >= 0)
      by_object[static_cast<std::size_t>(object)].push_back(m.delta_E00[i]);
  for (const std::vector<double>& values : by_object) m.per_object.push_back(error_statistics(values));
  return m;
}

// reference and test rendered on the paths named; their adapted whites follow from the paths.
ErrorSplit split(const Scene& scene, std::string name, std::string reference, std::string test, const Render& a,
                 const RenderPath& path_a, const Render& b, const RenderPath& path_b) {
  const Eigen::Vector3d display_white = cie_rgb_display_white_XYZ();
  return {std::move(name), std::move(reference), std::move(test), measure(scene, a, display_white, b, display_white),
          measure(scene, a, render_white_XYZ(scene, path_a), b, render_white_XYZ(scene, path_b))};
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
  const RenderPath spectral_path = SpectralPath{}, assumed_path = RGBPath{assumption}, actual_path = RGBPath{RGBLights::Actual};
  ErrorSplit total = split(scene, "spectral vs " + assumed, "spectral", assumed, spectral, spectral_path, rgb_assumed,
                           assumed_path);
  ErrorSplit lights = split(scene, "light assumption: rgb (actual lights) vs " + assumed, "rgb (actual lights)", assumed,
                            rgb_actual, actual_path, rgb_assumed, assumed_path);
  ErrorSplit products = split(scene, "spectral products: spectral vs rgb (actual lights)", "spectral",
                              "rgb (actual lights)", spectral, spectral_path, rgb_actual, actual_path);
  return {std::move(spectral), std::move(rgb_assumed), std::move(rgb_actual), assumption, std::move(total),
          std::move(lights), std::move(products), scene_approximations(scene, assumption), seconds_spectral, seconds_rgb};
}

}  // namespace specshade
