#pragma once
// Test support: ENVI cubes written by the tests themselves (never downloaded), in particular the
// ColorChecker's measured spectra (BabelColor average, data/reflectances/
// colorchecker_babelcolor_avg.csv) laid out as the chart's 6 × 4 grid, patch 1 (dark skin) top
// left, row by row as on the chart.

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "spectral/datasets.hpp"
#include "spectral/io/envi_reader.hpp"

namespace specshade::test_support {

struct TestCube {
  std::size_t width = 0, height = 0;
  std::vector<double> wavelength_nm;
  std::vector<double> values;  // pixel-major, bands last: ((y · width) + x) · bands + b
  std::size_t bands() const { return wavelength_nm.size(); }
};

inline TestCube colorchecker_chart() {
  const auto& d = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  TestCube c;
  c.width = 6;
  c.height = 4;
  c.wavelength_nm = d.wavelengths_nm();
  for (Eigen::Index patch = 0; patch < 24; ++patch)
    for (Eigen::Index b = 0; b < d.values().rows(); ++b) c.values.push_back(d.values()(b, patch));
  return c;
}

struct CubeFormat {
  EnviDataType type = EnviDataType::Float32;
  EnviInterleave interleave = EnviInterleave::BSQ;
  bool big_endian = false;
  std::uint64_t header_offset = 0;
  double scale = 0;                // > 0: written as `reflectance scale factor`, stored value · scale
  bool micrometres = false;        // wavelengths written in µm
  bool write_units = true;         // a `wavelength units` line
  std::string data_extension;      // "" : the header's name without .hdr
  std::string extra_header_lines;  // appended to the header
};

// The value as stored: the type's rounding of value · scale (or value).
inline double stored_value(double value, const CubeFormat& f) {
  const double v = f.scale > 0 ? value * f.scale : value;
  switch (f.type) {
    case EnviDataType::Float32: return static_cast<float>(v);
    case EnviDataType::Float64: return v;
    default: return std::round(v);
  }
}

template <class T>
void append_value(std::string& bytes, double v, bool big_endian) {
  const T t = static_cast<T>(v);
  unsigned char b[sizeof(T)];
  std::memcpy(b, &t, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big))
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  bytes.append(reinterpret_cast<const char*>(b), sizeof(T));
}

// Writes dir/name.hdr and its data file; returns the header's path.
inline std::string write_envi_cube(const std::filesystem::path& dir, const std::string& name, const TestCube& c,
                                   const CubeFormat& f) {
  const std::size_t W = c.width, H = c.height, B = c.bands();
  std::string header = "ENVI\ndescription = {\n  specshade test cube " + name + "}\n";
  header += "samples = " + std::to_string(W) + "\nlines   = " + std::to_string(H) + "\nbands   = " + std::to_string(B) + "\n";
  header += "header offset = " + std::to_string(f.header_offset) + "\nfile type = ENVI Standard\n";
  header += "data type = " + std::to_string(static_cast<int>(f.type)) + "\ninterleave = " + to_string(f.interleave) + "\n";
  header += "byte order = " + std::string(f.big_endian ? "1" : "0") + "\n";
  if (f.scale > 0) {
    std::ostringstream s;
    s.precision(17);
    s << f.scale;
    header += "reflectance scale factor = " + s.str() + "\n";
  }
  if (f.write_units) header += std::string("wavelength units = ") + (f.micrometres ? "Micrometers" : "Nanometers") + "\n";
  header += "wavelength = {";
  for (std::size_t b = 0; b < B; ++b) {
    std::ostringstream s;
    s.precision(17);
    s << (f.micrometres ? c.wavelength_nm[b] / 1000.0 : c.wavelength_nm[b]);
    header += (b ? "," : "") + std::string(b % 8 == 0 ? "\n  " : " ") + s.str();
  }
  header += "}\n" + f.extra_header_lines;
  std::string bytes(f.header_offset, '\x5a');
  const auto value_at = [&](std::size_t x, std::size_t y, std::size_t b) { return stored_value(c.values[(y * W + x) * B + b], f); };
  const auto put = [&](double v) {
    switch (f.type) {
      case EnviDataType::UInt8: append_value<std::uint8_t>(bytes, v, f.big_endian); break;
      case EnviDataType::Int16: append_value<std::int16_t>(bytes, v, f.big_endian); break;
      case EnviDataType::Int32: append_value<std::int32_t>(bytes, v, f.big_endian); break;
      case EnviDataType::Float32: append_value<float>(bytes, v, f.big_endian); break;
      case EnviDataType::Float64: append_value<double>(bytes, v, f.big_endian); break;
      case EnviDataType::UInt16: append_value<std::uint16_t>(bytes, v, f.big_endian); break;
      case EnviDataType::UInt32: append_value<std::uint32_t>(bytes, v, f.big_endian); break;
      case EnviDataType::Int64: append_value<std::int64_t>(bytes, v, f.big_endian); break;
      case EnviDataType::UInt64: append_value<std::uint64_t>(bytes, v, f.big_endian); break;
    }
  };
  switch (f.interleave) {
    case EnviInterleave::BSQ:
      for (std::size_t b = 0; b < B; ++b)
        for (std::size_t y = 0; y < H; ++y)
          for (std::size_t x = 0; x < W; ++x) put(value_at(x, y, b));
      break;
    case EnviInterleave::BIL:
      for (std::size_t y = 0; y < H; ++y)
        for (std::size_t b = 0; b < B; ++b)
          for (std::size_t x = 0; x < W; ++x) put(value_at(x, y, b));
      break;
    case EnviInterleave::BIP:
      for (std::size_t y = 0; y < H; ++y)
        for (std::size_t x = 0; x < W; ++x)
          for (std::size_t b = 0; b < B; ++b) put(value_at(x, y, b));
      break;
  }
  const std::string header_path = (dir / (name + ".hdr")).string();
  std::ofstream(header_path, std::ios::binary) << header;
  const std::string data = (dir / (f.data_extension.empty() ? name : name + "." + f.data_extension)).string();
  std::ofstream(data, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return header_path;
}

}  // namespace specshade::test_support
