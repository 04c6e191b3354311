// Light-source quality metrics: time per SPD of the CIE 13.3 colour rendering index (Ra,
// R1-R14) and of the CIE 224:2017 fidelity index with the TM-30-20 gamut index (Rf, Rg and
// the hue bins), each from the SPD to the finished result (CCT search, reference illuminant,
// all samples). The observer and sample tables on the computation grid are cached by the
// first call, which runs before timing starts.
//
//   build/bench/specshade_bench --benchmark_filter=LightQuality --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "spectral/illuminants.hpp"
#include "spectral/quality/colour_fidelity_index.hpp"
#include "spectral/quality/colour_rendering_index.hpp"

namespace specshade {
namespace {

// F2 (5 nm, halophosphate, 4225 K: the CIE 224 mixture reference) and LED-B3 (1 nm).
const char* lamp_for(std::int64_t index) { return index == 0 ? "F2" : "LED-B3"; }

void BM_LightQuality_Ra(benchmark::State& state) {
  const SpectralDistribution sd = illuminant(lamp_for(state.range(0)));
  const ColourRenderingSettings settings{.interval_nm = static_cast<double>(state.range(1))};
  benchmark::DoNotOptimize(colour_rendering_index(sd, settings));
  for (auto _ : state) benchmark::DoNotOptimize(colour_rendering_index(sd, settings).Ra);
  state.SetLabel(std::string(lamp_for(state.range(0))) + ", " + std::to_string(state.range(1)) + " nm");
  state.SetItemsProcessed(state.iterations());
}

void BM_LightQuality_RfRg(benchmark::State& state) {
  const SpectralDistribution sd = illuminant(lamp_for(state.range(0)));
  const ColourFidelitySettings settings{.interval_nm = static_cast<double>(state.range(1))};
  benchmark::DoNotOptimize(colour_fidelity_index(sd, settings));
  for (auto _ : state) benchmark::DoNotOptimize(colour_fidelity_index(sd, settings).R_g);
  state.SetLabel(std::string(lamp_for(state.range(0))) + ", " + std::to_string(state.range(1)) + " nm");
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_LightQuality_Ra)->Args({0, 5})->Args({1, 5})->Args({1, 1})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LightQuality_RfRg)->Args({0, 1})->Args({1, 1})->Args({1, 5})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace specshade
