// Batch tristimulus conversion: spectra per second for 81-band (380-780 nm, 5 nm) and
// 471-band (360-830 nm, 1 nm) spectra, against a plain Eigen matrix product over the same
// data in the same run (the memory-bound floor: every method here is a 3 x bands matrix).
//
//   build/bench/specshade_bench --benchmark_filter=Batch --benchmark_counters_tabular=true
//
// The ratio to compare is items_per_second of BM_Batch_* / BM_PlainEigenProduct at equal
// bands and spectra.
//
// BM_PackedFloat32Image is the C++ side of bench/python_bench.py (Python against C++).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <span>
#include <vector>

#include "spectral/illuminants.hpp"
#include "spectral/tristimulus.hpp"
#include "spectral/tristimulus_cache.hpp"

namespace specshade {
namespace {

constexpr Eigen::Index kSpectra = 20000;  // the size of colour-science's published timing of this conversion

SpectralShape shape_for(std::int64_t bands) {
  return bands == 81 ? SpectralShape{380, 780, 5} : SpectralShape{360, 830, 1};
}

Eigen::MatrixXd random_reflectances(Eigen::Index bands) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd r(bands, kSpectra);
  for (Eigen::Index j = 0; j < r.cols(); ++j)
    for (Eigen::Index i = 0; i < r.rows(); ++i) r(i, j) = u(rng);
  return r;
}

void BM_PlainEigenProduct(benchmark::State& state) {
  const Eigen::Index bands = state.range(0);
  const Eigen::MatrixXd r = random_reflectances(bands);
  const Eigen::Matrix<double, 3, Eigen::Dynamic> w = Eigen::Matrix<double, 3, Eigen::Dynamic>::Random(3, bands);
  Eigen::Matrix3Xd out(3, kSpectra);
  for (auto _ : state) {
    out.noalias() = w * r;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kSpectra);
  state.SetBytesProcessed(state.iterations() * kSpectra * bands * static_cast<std::int64_t>(sizeof(double)));
}

// Seconds per plain product w * r, the median of 15 runs.
double plain_product_seconds(const Eigen::Matrix<double, 3, Eigen::Dynamic>& w, const Eigen::MatrixXd& r) {
  Eigen::Matrix3Xd out(3, r.cols());
  std::vector<double> seconds;
  for (int i = 0; i < 15; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    out.noalias() = w * r;
    benchmark::DoNotOptimize(out.data());
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(seconds.begin(), seconds.begin() + 7, seconds.end());
  return seconds[7];
}

template <TristimulusMethod Method>
void BM_Batch(benchmark::State& state) {
  const Eigen::Index bands = state.range(0);
  const SpectralShape shape = shape_for(bands);
  const auto d65 = illuminant("D65");
  const auto weights = tristimulus_weights(Observer::CIE1931_2deg, &d65, Method, shape);
  const Eigen::MatrixXd r = random_reflectances(bands);
  double total_seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    Eigen::Matrix3Xd xyz = XYZ_from_sampled(r, weights);
    benchmark::DoNotOptimize(xyz.data());
    benchmark::ClobberMemory();
    total_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.SetItemsProcessed(state.iterations() * kSpectra);
  // Time of this conversion over the plain Eigen product on the same data, same process.
  state.counters["x_plain_product"] =
      total_seconds / static_cast<double>(state.iterations()) / plain_product_seconds(weights.matrix, r);
  state.SetBytesProcessed(state.iterations() * kSpectra * bands * static_cast<std::int64_t>(sizeof(double)));
}

// The whole batch path for samples on another grid: resampling folded into the weights.
void BM_Batch_MsdsFromNative10nm(benchmark::State& state) {
  const auto d65 = illuminant("D65");
  const auto weights = tristimulus_weights(Observer::CIE1931_2deg, &d65, TristimulusMethod::ASTME308, {360, 780, 5});
  std::vector<double> wavelengths;
  for (double w = 380; w <= 730; w += 10) wavelengths.push_back(w);
  std::vector<std::string> labels(static_cast<std::size_t>(kSpectra), "s");
  const MultiSpectralDistributions samples(wavelengths, random_reflectances(static_cast<Eigen::Index>(wavelengths.size())),
                                           labels);
  for (auto _ : state) {
    Eigen::Matrix3Xd xyz = msds_to_XYZ(samples, weights);
    benchmark::DoNotOptimize(xyz.data());
  }
  state.SetItemsProcessed(state.iterations() * kSpectra);
}

// Building the weights themselves (once per illuminant, observer, method and shape).
void BM_Weights_ASTME308_10nm(benchmark::State& state) {
  const auto d65 = illuminant("D65");
  for (auto _ : state) {
    auto weights = tristimulus_weights(Observer::CIE1931_2deg, &d65, TristimulusMethod::ASTME308, {360, 780, 10});
    benchmark::DoNotOptimize(weights.matrix.data());
  }
}

// What the Python module's spectra_to_XYZ does with an image: 1024 x 1024 float32 spectra of
// 81 bands (380-780 nm at 5 nm, C order as numpy holds them) with its defaults (D65, CIE 1931
// 2°, ASTM E308 on 360-780 nm at 5 nm: the weights moved onto the 81 bands, from the same
// cache), through the same library call (XYZ_from_packed), on one thread. bench/python_bench.py
// runs this beside the Python call and prints the ratio of their throughputs.
void BM_PackedFloat32Image(benchmark::State& state) {
  constexpr std::size_t kPixels = std::size_t{1024} * 1024, kBands = 81;
  TristimulusWeightsKey key;
  key.illuminant_name = "D65";
  for (std::size_t i = 0; i < kBands; ++i) key.sample_wavelengths_nm.push_back(380.0 + 5.0 * static_cast<double>(i));
  const auto weights = tristimulus_weights_cache().get(key);
  std::vector<float> values(kPixels * kBands);
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float& v : values) v = u(rng);
  std::vector<double> XYZ(3 * kPixels);
  for (auto _ : state) {
    XYZ_from_packed(std::span<const float>(values), *weights, XYZ);
    benchmark::DoNotOptimize(XYZ.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kPixels));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(kPixels * kBands * sizeof(float)));
}

BENCHMARK(BM_PlainEigenProduct)->Arg(81)->Arg(471)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Batch<TristimulusMethod::Integration>)->Name("BM_Batch_Integration")->Arg(81)->Arg(471)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Batch<TristimulusMethod::ASTME308>)->Name("BM_Batch_ASTME308")->Arg(81)->Arg(471)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Batch_MsdsFromNative10nm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Weights_ASTME308_10nm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PackedFloat32Image)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace specshade
