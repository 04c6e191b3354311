// The renderer's paths on the paper scenes of data/scenes/ at their own size (512 × 320):
// the RGB shortcut, the exact path and the spectral brute force at 5 and 1 nm. Time per
// pixel is in the `ns_per_pixel` counter; their ratio is what `specshade bench` reports as
// exact ÷ RGB. BM_Plan times the plan pass alone on 1 and 2 threads.
//
//   build/bench/specshade_bench --benchmark_filter='Render|Plan' --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "analysis/scene_methods.hpp"
#include "shading/render/render_plan.hpp"
#include "shading/render/renderer.hpp"
#include "shading/scene/scene_json.hpp"

namespace specshade {
namespace {

const char* const kScenes[] = {"paper_metals_under_D65_and_A.json", "paper_translucency_under_F11.json",
                               "paper_colours_under_A.json"};

void BM_Render(benchmark::State& state, const RenderPath& path, double interval_nm) {
  Scene scene = read_scene_file(std::string(SPECSHADE_SOURCE_DIR) + "/data/scenes/" + kScenes[state.range(0)]);
  if (interval_nm > 0) scene.wavelengths.interval_nm = interval_nm;
  RenderOptions options;
  options.path = path;
  double seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    Render r = render(scene, options);
    benchmark::DoNotOptimize(r.cie_rgb.data());
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.SetLabel(kScenes[state.range(0)]);
  const double pixels = static_cast<double>(scene.width) * scene.height;
  state.counters["ns_per_pixel"] = seconds * 1e9 / (static_cast<double>(state.iterations()) * pixels);
}

// The plan pass alone (render_plan.hpp), on 1 and 2 threads: part of every path's set-up.
void BM_Plan(benchmark::State& state) {
  const Scene scene = read_scene_file(std::string(SPECSHADE_SOURCE_DIR) + "/data/scenes/" + kScenes[state.range(0)]);
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    RenderPlan plan = plan_render(scene, threads);
    benchmark::DoNotOptimize(plan.covered_pixels);
  }
  state.SetLabel(kScenes[state.range(0)]);
}

// The conductor scenes of `specshade bench --sections scaling` (Au and Cu spheres, eq. (12),
// conductor Fresnel, 1 to 8 lights of different spectra; analysis/scene_methods.hpp) at
// 256 × 160 on one thread, set-up and shading apart: setup_ms is planning, sampling and
// tabulating; ns_per_pixel the shading alone.
void BM_ConductorScene(benchmark::State& state, const RenderPath& path) {
  const Scene scene = conductor_scene(static_cast<std::size_t>(state.range(0)), 256, 160);
  RenderOptions options;
  options.path = path;
  options.threads = 1;
  double setup = 0, shading = 0;
  for (auto _ : state) {
    Render r = render(scene, options);
    benchmark::DoNotOptimize(r.cie_rgb.data());
    setup += r.setup_seconds;
    shading += r.pixel_seconds;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["setup_ms"] = setup * 1e3 / n;
  state.counters["ns_per_pixel"] = shading * 1e9 / (n * scene.width * scene.height);
}

BENCHMARK_CAPTURE(BM_ConductorScene, rgb, RGBPath{RGBLights::Actual})->RangeMultiplier(2)->Range(1, 8)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConductorScene, exact, ExactPath{})->RangeMultiplier(2)->Range(1, 8)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Plan)->ArgsProduct({{0, 1, 2}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Render, rgb, RGBPath{}, 0.0)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Render, exact, ExactPath{}, 0.0)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Render, spectral_5nm, SpectralPath{}, 5.0)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Render, spectral_1nm, SpectralPath{}, 1.0)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace specshade
