// Reading spectral text: bytes per second of the CSV reader (both layouts, decimal point and
// decimal comma) and of the CGATS reader, on 20,000 spectra of 81 bands (380-780 nm, 5 nm;
// ~14.7 MB, the file of issue 15), against a scan of the same bytes for newlines in the same
// run (the floor of any reader that looks at every byte).
//
//   build/bench/specshade_bench --benchmark_filter=Read --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <algorithm>
#include <random>
#include <string>

#include "spectral/io/cgats_reader.hpp"
#include "spectral/io/csv_reader.hpp"

namespace specshade {
namespace {

constexpr int kSamples = 20000;
constexpr int kFirstNm = 380, kLastNm = 780, kStepNm = 5;

std::string random_value(std::mt19937_64& rng) { return fmt::format("{:.6f}", std::uniform_real_distribution<double>(0, 1)(rng)); }

// Samples as columns: wavelength_nm,s0,s1,... then one row per wavelength.
std::string columns_csv(char separator, bool decimal_comma) {
  std::mt19937_64 rng(7);
  std::string text = "wavelength_nm";
  for (int s = 0; s < kSamples; ++s) text += fmt::format("{}s{}", separator, s);
  text += '\n';
  for (int nm = kFirstNm; nm <= kLastNm; nm += kStepNm) {
    text += std::to_string(nm);
    for (int s = 0; s < kSamples; ++s) {
      std::string value = random_value(rng);
      if (decimal_comma) std::replace(value.begin(), value.end(), '.', ',');
      text.append(1, separator).append(value);
    }
    text += '\n';
  }
  return text;
}

// Samples as rows: name,380,385,... then one row per sample.
std::string rows_csv() {
  std::mt19937_64 rng(7);
  std::string text = "name";
  for (int nm = kFirstNm; nm <= kLastNm; nm += kStepNm) text += fmt::format(",{}", nm);
  text += '\n';
  for (int s = 0; s < kSamples; ++s) {
    text += fmt::format("s{}", s);
    for (int nm = kFirstNm; nm <= kLastNm; nm += kStepNm) text.append(1, ',').append(random_value(rng));
    text += '\n';
  }
  return text;
}

// The same samples as an ArgyllCMS .sp-style CGATS table (SAMPLE_ID, SPEC_380 ...).
std::string cgats_table() {
  std::mt19937_64 rng(7);
  const int bands = (kLastNm - kFirstNm) / kStepNm + 1;
  std::string text = fmt::format(
      "CGATS.17\nSPECTRAL_BANDS \"{}\"\nSPECTRAL_START_NM \"{}\"\nSPECTRAL_END_NM \"{}\"\nNUMBER_OF_FIELDS {}\n"
      "BEGIN_DATA_FORMAT\nSAMPLE_ID",
      bands, kFirstNm, kLastNm, bands + 1);
  for (int nm = kFirstNm; nm <= kLastNm; nm += kStepNm) text += fmt::format(" SPEC_{}", nm);
  text += fmt::format("\nEND_DATA_FORMAT\nNUMBER_OF_SETS {}\nBEGIN_DATA\n", kSamples);
  for (int s = 0; s < kSamples; ++s) {
    text += fmt::format("s{}", s);
    for (int nm = kFirstNm; nm <= kLastNm; nm += kStepNm) text.append(1, ' ').append(random_value(rng));
    text += '\n';
  }
  return text + "END_DATA\n";
}

template <class Read>
void run_reader(benchmark::State& state, const std::string& text, Read read) {
  for (auto _ : state) benchmark::DoNotOptimize(read(text));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}

void BM_ReadNewlineScan(benchmark::State& state) {
  const std::string text = columns_csv(',', false);
  run_reader(state, text, [](const std::string& t) { return std::count(t.begin(), t.end(), '\n'); });
}
BENCHMARK(BM_ReadNewlineScan)->Unit(benchmark::kMillisecond);

void BM_ReadCsvSamplesAsColumns(benchmark::State& state) {
  const std::string text = columns_csv(',', false);
  run_reader(state, text, [](const std::string& t) { return read_spectral_csv_text(t, "bench.csv"); });
}
BENCHMARK(BM_ReadCsvSamplesAsColumns)->Unit(benchmark::kMillisecond);

void BM_ReadCsvSamplesAsRows(benchmark::State& state) {
  const std::string text = rows_csv();
  run_reader(state, text, [](const std::string& t) { return read_spectral_csv_text(t, "bench.csv"); });
}
BENCHMARK(BM_ReadCsvSamplesAsRows)->Unit(benchmark::kMillisecond);

void BM_ReadCsvSemicolonDecimalComma(benchmark::State& state) {
  const std::string text = columns_csv(';', true);
  run_reader(state, text, [](const std::string& t) { return read_spectral_csv_text(t, "bench.csv"); });
}
BENCHMARK(BM_ReadCsvSemicolonDecimalComma)->Unit(benchmark::kMillisecond);

void BM_ReadCgats(benchmark::State& state) {
  const std::string text = cgats_table();
  run_reader(state, text, [](const std::string& t) { return read_cgats_text(t, "bench.sp"); });
}
BENCHMARK(BM_ReadCgats)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace specshade
