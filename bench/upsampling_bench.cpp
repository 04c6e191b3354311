// Spectral upsampling (spectral/upsampling/): the costs a renderer pays per RGB material and
// per shading sample.
//
//   build/bench/specshade_bench --benchmark_filter=Upsampling --benchmark_counters_tabular=true
//
// - BM_Upsampling_Jakob2019Lookup: RGB -> coefficients, table lookup + trilinear interpolation.
// - BM_Upsampling_Jakob2019Evaluate81: one spectrum on the scene grid, 81 bands 380-780 nm at 5 nm.
// - BM_Upsampling_Jakob2019Refine: the Newton (damped Gauss-Newton) refinement from the
//   interpolated coefficients to ΔE76 <= 1e-6, on the 1 nm convention of upsampling_space.hpp.
// - BM_Upsampling_Jakob2019TableGeneration: one whole table (3 res³ fits), uncached.
// - BM_Upsampling_Mallett2019 / Smits1999: a whole 1 nm spectrum, for comparison.
// Per-item times are ns per RGB triple (items_per_second inverted); inputs are 4096 random
// triples in the sRGB cube.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "spectral/upsampling/jakob2019.hpp"
#include "spectral/upsampling/mallett2019.hpp"
#include "spectral/upsampling/smits1999.hpp"

namespace specshade {
namespace {

std::vector<Eigen::Vector3d> random_rgb(std::size_t count) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> out(count);
  for (auto& rgb : out) rgb = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return out;
}

void BM_Upsampling_Jakob2019Lookup(benchmark::State& state) {
  const Jakob2019Table& table = jakob2019_table("srgb");
  const std::vector<Eigen::Vector3d> rgb = random_rgb(4096);
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::Vector3d c = table.coefficients_unchecked(rgb[i++ & 4095]);
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Upsampling_Jakob2019Lookup);

void BM_Upsampling_Jakob2019Evaluate81(benchmark::State& state) {
  const Jakob2019Table& table = jakob2019_table("srgb");
  std::vector<Eigen::Vector3d> coefficients;
  for (const auto& rgb : random_rgb(4096)) coefficients.push_back(table.coefficients_unchecked(rgb));
  std::vector<double> wavelengths_nm(81), values(81);
  for (std::size_t k = 0; k < 81; ++k) wavelengths_nm[k] = 380.0 + 5.0 * static_cast<double>(k);
  std::size_t i = 0;
  for (auto _ : state) {
    jakob2019_evaluate(coefficients[i++ & 4095], wavelengths_nm, values);
    benchmark::DoNotOptimize(values.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Upsampling_Jakob2019Evaluate81);

void BM_Upsampling_Jakob2019Refine(benchmark::State& state) {
  const Jakob2019Table& table = jakob2019_table("srgb");
  const std::vector<Eigen::Vector3d> rgb = random_rgb(4096);
  std::vector<Eigen::Vector3d> start;
  for (const auto& v : rgb) start.push_back(table.coefficients_unchecked(v));
  std::size_t i = 0;
  std::int64_t iterations = 0;
  for (auto _ : state) {
    const std::size_t at = i++ & 4095;
    const Jakob2019Fit fit = jakob2019_refine(table.space(), rgb[at], start[at]);
    iterations += fit.iterations;
    benchmark::DoNotOptimize(fit.coefficients.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["steps_per_refine"] = static_cast<double>(iterations) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Upsampling_Jakob2019Refine);

void BM_Upsampling_Jakob2019TableGeneration(benchmark::State& state) {
  const UpsamplingSpace& space = upsampling_space("srgb");
  Jakob2019Options options;
  options.resolution = static_cast<int>(state.range(0));
  for (auto _ : state) {
    Jakob2019Table table(space, options);
    benchmark::DoNotOptimize(&table);
  }
  state.counters["resolution"] = static_cast<double>(options.resolution);
}
// Wall time: the three blocks are fitted on three threads.
BENCHMARK(BM_Upsampling_Jakob2019TableGeneration)->Arg(16)->Arg(24)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_Upsampling_Mallett2019(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> rgb = random_rgb(4096);
  std::size_t i = 0;
  for (auto _ : state) {
    SpectralDistribution sd = mallett2019_spectrum(rgb[i++ & 4095]);
    benchmark::DoNotOptimize(sd.values().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Upsampling_Mallett2019);

void BM_Upsampling_Smits1999(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> rgb = random_rgb(4096);
  std::size_t i = 0;
  for (auto _ : state) {
    SpectralDistribution sd = smits1999_spectrum(rgb[i++ & 4095]);
    benchmark::DoNotOptimize(sd.values().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Upsampling_Smits1999);

}  // namespace
}  // namespace specshade
