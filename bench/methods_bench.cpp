// Per-spectrum throughput of the tristimulus integration methods of the study on the 24
// ColorChecker patches under F11 (analysis/colorchecker_methods.hpp): one iteration is the
// per-spectrum work for all 24 patches, the set-up (weights, nodes, tables, bases) is done
// before the loop. Items are spectra; each benchmark also reports the method's max ΔE00
// against 1 nm brute force as a counter.
//
//   build/bench/specshade_bench --benchmark_filter=BM_Method --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "analysis/colorchecker_methods.hpp"
#include "spectral/datasets.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {
namespace {

const MultiSpectralDistributions& colorchecker() {
  return dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
}

void BM_Method(benchmark::State& state, IntegrationMethod method) {
  const auto light = illuminant("F11");
  const auto prepared = prepare_method(method, light, colorchecker());
  std::vector<Eigen::Vector3d> XYZ(prepared->spectrum_count());
  for (auto _ : state) {
    prepared->compute(XYZ);
    benchmark::DoNotOptimize(XYZ.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(XYZ.size()));
  MethodSettings untimed;
  untimed.timing_runs = 0;
  untimed.setup_runs = 1;
  const std::vector<IntegrationMethod> one{method};
  state.counters["dE00_max"] = evaluate_methods(light, colorchecker(), one, untimed).front().delta_E00_max;
  state.counters["wavelengths"] = static_cast<double>(prepared->wavelength_count());
}

// The set-up alone: prepare_method for the 24 patches.
void BM_MethodSetup(benchmark::State& state, IntegrationMethod method) {
  const auto light = illuminant("F11");
  for (auto _ : state) {
    auto prepared = prepare_method(method, light, colorchecker());
    benchmark::DoNotOptimize(prepared.get());
  }
}

// "brute force 5 nm" -> "brute_force_5_nm": benchmark names without spaces.
std::string identifier(std::string name) {
  for (char& c : name)
    if (c == ' ' || c == '=' || c == '(' || c == ')') c = '_';
  return name;
}

const bool registered = [] {
  for (const IntegrationMethod& method : studied_integration_methods()) {
    const std::string name = identifier(method_name(method));
    benchmark::RegisterBenchmark(("BM_Method/" + name).c_str(), BM_Method, method);
    benchmark::RegisterBenchmark(("BM_MethodSetup/" + name).c_str(), BM_MethodSetup, method)
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace
}  // namespace specshade
