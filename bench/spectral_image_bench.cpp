// Spectral images: a 1024 × 1024 × 31 float32 BSQ ENVI cube (400-700 nm at 10 nm, 124 MiB,
// written to a temporary folder by the first benchmark that needs it, removed at exit)
// converted strip by strip as `specshade image` does (16 MB strips; cli/image_command.cpp), in
// bytes of the cube per second:
//   EnviPread       the floor: pread of every byte of the data file, no conversion
//   EnviReadStrips  EnviReader::read_rows into float, pixel-major (BSQ → BIP transpose)
//   EnviStripsToXYZ the same, then the 3 × 31 colour matrix times each strip (Eigen, float)
// The file is in the page cache after the first pass, so these measure memory and CPU, not
// the disk.
//
//   build/bench/specshade_bench --benchmark_filter=Envi --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "spectral/illuminants.hpp"
#include "spectral/io/envi_reader.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade {
namespace {

constexpr std::size_t kCubeSide = 1024, kCubeBands = 31;
constexpr std::size_t kCubeBytes = kCubeSide * kCubeSide * kCubeBands * sizeof(float);

const std::string& cube_header() {
  static const std::string header = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("specshade_image_bench_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    static const std::filesystem::path removed_at_exit = dir;
    std::atexit([] { std::filesystem::remove_all(removed_at_exit); });
    std::ofstream hdr(dir / "cube.hdr");
    hdr << "ENVI\nsamples = " << kCubeSide << "\nlines = " << kCubeSide << "\nbands = " << kCubeBands
        << "\nheader offset = 0\ndata type = 4\ninterleave = bsq\nbyte order = 0\nwavelength units = Nanometers\nwavelength = {";
    for (std::size_t b = 0; b < kCubeBands; ++b) hdr << (b ? ", " : "") << 400 + 10 * b;
    hdr << "}\n";
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<float> band(kCubeSide * kCubeSide);
    std::ofstream data(dir / "cube", std::ios::binary);
    for (std::size_t b = 0; b < kCubeBands; ++b) {
      for (float& v : band) v = u(rng);
      data.write(reinterpret_cast<const char*>(band.data()), static_cast<std::streamsize>(band.size() * sizeof(float)));
    }
    return (dir / "cube.hdr").string();
  }();
  return header;
}

constexpr std::size_t kRowsPerStrip = (std::size_t{4} << 20) / (kCubeSide * kCubeBands);  // 16 MB of float

void BM_EnviPread(benchmark::State& state) {
  const std::string data = cube_header().substr(0, cube_header().size() - 4);
  std::vector<unsigned char> buffer(kRowsPerStrip * kCubeSide * kCubeBands * sizeof(float));
  for (auto _ : state) {
    const int fd = ::open(data.c_str(), O_RDONLY);
    std::size_t total = 0;
    for (;;) {
      const ssize_t n = ::pread(fd, buffer.data(), buffer.size(), static_cast<off_t>(total));
      if (n <= 0) break;
      total += static_cast<std::size_t>(n);
    }
    ::close(fd);
    benchmark::DoNotOptimize(buffer.data());
    if (total != kCubeBytes) state.SkipWithError("short read");
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * kCubeBytes));
}
BENCHMARK(BM_EnviPread)->Unit(benchmark::kMillisecond);

void BM_EnviReadStrips(benchmark::State& state) {
  EnviReader reader(cube_header());
  std::vector<float> strip(kRowsPerStrip * kCubeSide * kCubeBands);
  for (auto _ : state)
    for (std::size_t y0 = 0; y0 < kCubeSide; y0 += kRowsPerStrip) {
      const std::size_t y1 = std::min(kCubeSide, y0 + kRowsPerStrip);
      reader.read_rows(y0, y1, std::span<float>(strip.data(), (y1 - y0) * kCubeSide * kCubeBands));
      benchmark::DoNotOptimize(strip.data());
    }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * kCubeBytes));
}
BENCHMARK(BM_EnviReadStrips)->Unit(benchmark::kMillisecond);

void BM_EnviStripsToXYZ(benchmark::State& state) {
  EnviReader reader(cube_header());
  // The colour of each band's unit spectrum (D65, CIE 1931 2°, ASTM E308 5 nm), as the command.
  const std::vector<double>& wl = reader.header().wavelength_nm;
  const auto B = static_cast<Eigen::Index>(wl.size());
  std::vector<std::string> labels(wl.size(), "band");
  const ColourCalculator calculator(illuminant("D65"), ColourSettings{});
  const auto colours = calculator.colours(MultiSpectralDistributions(wl, Eigen::MatrixXd::Identity(B, B), labels));
  Eigen::Matrix3Xf M(3, B);
  for (Eigen::Index b = 0; b < B; ++b) M.col(b) = (colours[static_cast<std::size_t>(b)].XYZ / 100.0).cast<float>();
  std::vector<float> strip(kRowsPerStrip * kCubeSide * kCubeBands);
  Eigen::Matrix3Xf out(3, static_cast<Eigen::Index>(kCubeSide * kCubeSide));
  for (auto _ : state)
    for (std::size_t y0 = 0; y0 < kCubeSide; y0 += kRowsPerStrip) {
      const std::size_t y1 = std::min(kCubeSide, y0 + kRowsPerStrip), n = (y1 - y0) * kCubeSide;
      reader.read_rows(y0, y1, std::span<float>(strip.data(), n * kCubeBands));
      const Eigen::Map<const Eigen::MatrixXf> S(strip.data(), B, static_cast<Eigen::Index>(n));
      auto O = out.middleCols(static_cast<Eigen::Index>(y0 * kCubeSide), static_cast<Eigen::Index>(n));
      O.noalias() = M * S;  // Eigen's GEMM: measured 1.4× faster here than M.lazyProduct(S)
      benchmark::DoNotOptimize(out.data());
    }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * kCubeBytes));
  state.counters["Mpx/s"] = benchmark::Counter(static_cast<double>(state.iterations() * kCubeSide * kCubeSide) / 1e6,
                                               benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EnviStripsToXYZ)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace specshade
