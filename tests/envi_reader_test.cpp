// ENVI cubes (spectral/io/envi_reader.hpp). The cubes are written by the tests
// (envi_test_cube.hpp): the ColorChecker's BabelColor average spectra (data/reflectances/
// colorchecker_babelcolor_avg.csv, 380-730 nm at 10 nm, 36 bands) as a 6 × 4 chart, in every
// interleave, data type and byte order; read back, they equal what was written to the type's
// precision. One cube is cross-checked against Spectral Python (python3-spectral), the
// reference implementation of the format's rules in Python.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "envi_test_cube.hpp"
#include "spectral/errors.hpp"
#include "spectral/io/envi_reader.hpp"
#include "temporary_directory.hpp"

namespace specshade {
namespace {

using test_support::colorchecker_chart;
using test_support::CubeFormat;
using test_support::TestCube;
using test_support::write_envi_cube;

std::vector<double> read_all(EnviReader& reader) {
  std::vector<double> v(reader.width() * reader.height() * reader.band_count());
  reader.read_rows(0, reader.height(), v);
  return v;
}

// Largest error of storing a reflectance in [0, 1] in the format: half a step of the scaled
// integer, or float's rounding.
double tolerance(const CubeFormat& f) {
  switch (f.type) {
    case EnviDataType::Float32: return 6e-8;
    case EnviDataType::Float64: return 0;
    default: return 0.5 / f.scale + 1e-15;
  }
}

using EnviRoundTripCase = std::tuple<EnviInterleave, EnviDataType, bool>;

class EnviRoundTrip : public ::testing::TestWithParam<EnviRoundTripCase> {};

TEST_P(EnviRoundTrip, ChartReadsBackToTheTypesPrecision) {
  const auto [interleave, type, big_endian] = GetParam();
  test_support::TemporaryDirectory dir;
  const TestCube chart = colorchecker_chart();
  CubeFormat f;
  f.interleave = interleave;
  f.type = type;
  f.big_endian = big_endian;
  f.header_offset = 77;  // not a multiple of any value size
  // Integers need a scale: 255 for bytes, 10000 (ENVI's usual reflectance scale) otherwise.
  if (type == EnviDataType::UInt8) f.scale = 255;
  else if (type != EnviDataType::Float32 && type != EnviDataType::Float64) f.scale = 10000;
  const std::string hdr = write_envi_cube(dir.root(), "chart", chart, f);
  EnviReader reader(hdr);
  EXPECT_EQ(reader.width(), 6u);
  EXPECT_EQ(reader.height(), 4u);
  ASSERT_EQ(reader.band_count(), 36u);
  EXPECT_EQ(reader.header().interleave, interleave);
  EXPECT_EQ(reader.header().wavelength_nm, chart.wavelength_nm);
  EXPECT_EQ(reader.header().description, "specshade test cube chart");
  EXPECT_EQ(reader.data_path(), (dir.root() / "chart").string());
  const std::vector<double> values = read_all(reader);
  const double tol = tolerance(f);
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) worst = std::max(worst, std::abs(values[i] - chart.values[i]));
  EXPECT_LE(worst, tol);
  // Integers read back exactly as stored / scale.
  if (f.scale > 0) {
    for (std::size_t i = 0; i < values.size(); ++i)
      ASSERT_EQ(values[i], test_support::stored_value(chart.values[i], f) / f.scale) << i;
  }
  // Strips of 1 and 3 rows give the same values as one read; float is double rounded.
  for (std::size_t rows : {1u, 3u}) {
    for (std::size_t y0 = 0; y0 < 4; y0 += rows) {
      const std::size_t y1 = std::min<std::size_t>(4, y0 + rows);
      std::vector<float> strip((y1 - y0) * 6 * 36);
      reader.read_rows(y0, y1, strip);
      for (std::size_t i = 0; i < strip.size(); ++i)
        ASSERT_EQ(strip[i], static_cast<float>(values[y0 * 6 * 36 + i])) << "rows " << y0 << "-" << y1 << " value " << i;
    }
  }
}

std::string case_name(const ::testing::TestParamInfo<EnviRoundTripCase>& param_info) {
  const EnviInterleave il = std::get<0>(param_info.param);
  const EnviDataType type = std::get<1>(param_info.param);
  return to_string(il) + "_type" + std::to_string(static_cast<int>(type)) + (std::get<2>(param_info.param) ? "_big" : "_little");
}

INSTANTIATE_TEST_SUITE_P(
    AllLayouts, EnviRoundTrip,
    ::testing::Combine(::testing::Values(EnviInterleave::BSQ, EnviInterleave::BIL, EnviInterleave::BIP),
                       ::testing::Values(EnviDataType::UInt8, EnviDataType::Int16, EnviDataType::Int32, EnviDataType::Float32,
                                         EnviDataType::Float64, EnviDataType::UInt16, EnviDataType::UInt32,
                                         EnviDataType::Int64, EnviDataType::UInt64),
                       ::testing::Bool()),
    case_name);

TEST(EnviReader, MicrometresAreConvertedToNanometres) {
  test_support::TemporaryDirectory dir;
  const TestCube chart = colorchecker_chart();
  CubeFormat f;
  f.micrometres = true;
  const EnviHeader h = read_envi_header(write_envi_cube(dir.root(), "um", chart, f));
  EXPECT_TRUE(h.wavelengths_were_micrometres);
  EXPECT_EQ(h.wavelength_units, "Micrometers");
  ASSERT_EQ(h.wavelength_nm.size(), 36u);
  for (std::size_t b = 0; b < 36; ++b) EXPECT_NEAR(h.wavelength_nm[b], chart.wavelength_nm[b], 1e-9);
  // Without units, values below 100 are µm and others nm.
  f.write_units = false;
  EXPECT_NEAR(read_envi_header(write_envi_cube(dir.root(), "bare_um", chart, f)).wavelength_nm.back(), 730.0, 1e-9);
  f.micrometres = false;
  const EnviHeader nm = read_envi_header(write_envi_cube(dir.root(), "bare_nm", chart, f));
  EXPECT_FALSE(nm.wavelengths_were_micrometres);
  EXPECT_EQ(nm.wavelength_nm.front(), 380.0);
}

TEST(EnviReader, DataFileFoundLikeSpectralPython) {
  test_support::TemporaryDirectory dir;
  const TestCube chart = colorchecker_chart();
  for (const std::string ext : {"img", "raw", "dat", "bsq", "IMG"}) {
    CubeFormat f;
    f.data_extension = ext;
    const std::string hdr = write_envi_cube(dir.root(), "c_" + ext, chart, f);
    EXPECT_EQ(EnviReader(hdr).data_path(), (dir.root() / ("c_" + ext + "." + ext)).string());
  }
  // bil is searched only for a BIL cube: an .bil beside a BSQ header is not its data.
  CubeFormat f;
  f.data_extension = "bil";
  const std::string hdr = write_envi_cube(dir.root(), "wrong", chart, f);
  try {
    EnviReader reader(hdr);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), hdr);
    EXPECT_NE(e.message().find("no data file found beside the header; tried wrong, wrong.img, wrong.dat"), std::string::npos)
        << e.what();
  }
  // The data file may be named explicitly.
  EXPECT_EQ(EnviReader(hdr, (dir.root() / "wrong.bil").string()).band_count(), 36u);
}

TEST(EnviReader, ShortDataFileNamesTheSizes) {
  test_support::TemporaryDirectory dir;
  CubeFormat f;
  f.header_offset = 10;
  const std::string hdr = write_envi_cube(dir.root(), "short", colorchecker_chart(), f);
  std::filesystem::resize_file(dir.root() / "short", 10 + 6 * 4 * 36 * 4 - 1);
  try {
    EnviReader reader(hdr);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), (dir.root() / "short").string());
    EXPECT_EQ(e.line(), 0u);
    // 10 + 6 × 4 × 36 × 4 = 3466 bytes needed.
    EXPECT_EQ(e.message(), "the data file has 3465 bytes; expected at least 3466 (header offset 10 + samples 6 × lines 4 × "
                           "bands 36 × 4 bytes of data type 4)");
  }
}

TEST(EnviReader, NanPixelIsRefusedWithItsPosition) {
  test_support::TemporaryDirectory dir;
  TestCube chart = colorchecker_chart();
  chart.values[(2 * 6 + 5) * 36 + 7] = std::numeric_limits<double>::quiet_NaN();  // x 5, y 2, band 7 (450 nm)
  for (const auto il : {EnviInterleave::BSQ, EnviInterleave::BIL, EnviInterleave::BIP}) {
    CubeFormat f;
    f.interleave = il;
    EnviReader reader(write_envi_cube(dir.root(), "nan" + to_string(il), chart, f));
    std::vector<float> rows01(2 * 6 * 36);
    reader.read_rows(0, 2, rows01);  // the strips before it read
    std::vector<float> row2(6 * 36);
    try {
      reader.read_rows(2, 3, row2);
      FAIL() << "no error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.message(), "pixel x = 5, y = 2, band 7 (450 nm): nan is not a finite value; a cube with NaN or infinite "
                             "values is refused")
          << to_string(il);
    }
  }
}

TEST(EnviReader, ReadRowsChecksItsArguments) {
  test_support::TemporaryDirectory dir;
  EnviReader reader(write_envi_cube(dir.root(), "args", colorchecker_chart(), {}));
  std::vector<float> v(6 * 36);
  EXPECT_THROW(reader.read_rows(0, 2, v), InvalidArgument);  // buffer of one row for two
  EXPECT_THROW(reader.read_rows(3, 5, v), InvalidArgument);  // beyond the 4 lines
  EXPECT_THROW(reader.read_rows(1, 1, v), InvalidArgument);  // empty range
}

// ---- Malformed headers: line and message ----

const char* const kGood =
    "ENVI\n"                                 // 1
    "samples = 2\n"                          // 2
    "lines = 1\n"                            // 3
    "bands = 3\n"                            // 4
    "data type = 4\n"                        // 5
    "interleave = bsq\n"                     // 6
    "byte order = 0\n"                       // 7
    "wavelength = {400, 500,\n 600}\n";      // 8-9

ParseError header_error(const std::string& text) {
  try {
    parse_envi_header(text, "bad.hdr");
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "bad.hdr");
    return e;
  }
  ADD_FAILURE() << "no ParseError for\n" << text;
  return ParseError("bad.hdr", 0, "no error");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(EnviHeaderErrors, GoodHeaderParses) {
  const EnviHeader h = parse_envi_header(kGood, "good.hdr");
  EXPECT_EQ(h.samples, 2u);
  EXPECT_EQ(h.wavelength_nm, (std::vector<double>{400, 500, 600}));
  EXPECT_EQ(h.key_lines.at("wavelength"), 8u);
  // Keys in any case, comments, CRLF and the spaces of `header offset` are all accepted.
  const EnviHeader h2 = parse_envi_header(
      replaced(replaced(kGood, "lines = 1\n", "; a comment = 3\r\nLINES = 1\r\nHeader  Offset = 12\n"), "\n 600}", "\n; c\n 600 }"),
      "good.hdr");
  EXPECT_EQ(h2.lines, 1u);
  EXPECT_EQ(h2.header_offset, 12u);
  EXPECT_EQ(h2.wavelength_nm.back(), 600.0);
}

TEST(EnviHeaderErrors, EachNamesTheLineAndWhatWasExpected) {
  struct Bad {
    std::string text;
    std::size_t line;
    std::string message;
  };
  const std::vector<Bad> cases{
      {replaced(kGood, "ENVI\n", "ENVY\n"), 1,
       "expected 'ENVI' at the start of the first line of an ENVI header, found 'ENVY'"},
      {replaced(kGood, "bands = 3\n", ""), 0,
       "missing 'bands' (the number of bands); an ENVI header needs samples, lines, bands, data type, interleave and byte "
       "order"},
      {replaced(kGood, "byte order = 0\n", ""), 0,
       "missing 'byte order' (0 little-endian, 1 big-endian); an ENVI header needs samples, lines, bands, data type, "
       "interleave and byte order"},
      {replaced(kGood, "samples = 2", "samples = two"), 2, "samples: expected a positive integer (the image width), found 'two'"},
      {replaced(kGood, "lines = 1", "lines = 0"), 3, "lines: expected a positive integer (the image height), found '0'"},
      {replaced(kGood, "bands = 3", "bands = 2.5"), 4, "bands: expected a positive integer (the number of bands), found '2.5'"},
      {replaced(kGood, "data type = 4", "data type = 7"), 5, "data type: expected 1, 2, 3, 4, 5, 12, 13, 14 or 15, found '7'"},
      {replaced(kGood, "data type = 4", "data type = 6"), 5,
       "data type: expected 1, 2, 3, 4, 5, 12, 13, 14 or 15, found '6' (complex values are not spectra)"},
      {replaced(kGood, "interleave = bsq", "interleave = bsx"), 6, "interleave: expected bsq, bil or bip, found 'bsx'"},
      {replaced(kGood, "byte order = 0", "byte order = 2"), 7, "byte order: expected 0 (little-endian) or 1 (big-endian), found '2'"},
      {replaced(kGood, " 600}", " 600, 700}"), 8, "wavelength: 4 values for 3 bands; expected one per band"},
      {replaced(kGood, " 600}", " nan}"), 9, "wavelength: 'nan' is not a finite number"},
      {replaced(kGood, " 600}", " 6OO}"), 9, "wavelength: expected a number, found '6OO'"},
      {replaced(kGood, "{400,", "{-400,"), 8, "wavelength: expected a positive wavelength, found '-400'"},
      {replaced(kGood, " 600}", " 600"), 8, "'wavelength = {' is not closed: expected '}' at the end of a line"},
      {std::string(kGood) + "wavelength units = GHz\n", 10, "wavelength units: expected Nanometers or Micrometers, found 'GHz'"},
      {std::string(kGood) + "reflectance scale factor = 0\n", 10,
       "reflectance scale factor: expected a number > 0 (values are divided by it), found '0'"},
      {std::string(kGood) + "file type = ENVI Spectral Library\n", 10,
       "file type: expected 'ENVI Standard' (an image cube), found 'ENVI Spectral Library'"},
      {std::string(kGood) + "band names = {a, b}\n", 10, "band names: 2 names for 3 bands; expected one per band"},
      {std::string(kGood) + "header offset = -4\n", 10, "header offset: expected a byte count >= 0, found '-4'"},
      {std::string(kGood) + "major frame offsets = {0, 8}\n", 10,
       "major frame offsets: frame offsets are not supported; expected 0, found '8'"},
      {replaced(replaced(kGood, "samples = 2", "samples = 2000000000"), "lines = 1", "lines = 2000000000"), 0,
       "samples 2000000000 × lines 2000000000 × bands 3 is beyond any data file"},
  };
  for (const Bad& bad : cases) {
    const ParseError e = header_error(bad.text);
    EXPECT_EQ(e.line(), bad.line) << bad.message;
    EXPECT_EQ(e.message(), bad.message);
  }
}

// ---- Spectral Python ----

// Debian's python3-spectral is in /usr/lib/python3/dist-packages, seen by /usr/bin/python3;
// -I keeps the working directory (the source tree has a `spectral/` folder) off sys.path.
std::string spectral_python() {
  for (const char* python : {"/usr/bin/python3", "python3"}) {
    const std::string command = std::string(python) + " -I -c 'import spectral.io.envi' > /dev/null 2>&1";
    if (std::system(command.c_str()) == 0) return python;
  }
  return {};
}

TEST(EnviReader, AgreesWithSpectralPython) {
  const std::string python = spectral_python();
  if (python.empty()) GTEST_SKIP() << "Spectral Python (python3-spectral) is not installed";
  test_support::TemporaryDirectory dir;
  const TestCube chart = colorchecker_chart();
  CubeFormat f;  // the least trivial layout: BIL, big-endian int16 with a scale, offset, µm
  f.interleave = EnviInterleave::BIL;
  f.type = EnviDataType::Int16;
  f.big_endian = true;
  f.scale = 10000;
  f.header_offset = 128;
  f.micrometres = true;
  f.data_extension = "img";
  const std::string hdr = write_envi_cube(dir.root(), "spy", chart, f);
  const std::string out = (dir.root() / "spy.f8").string();
  const std::string script = "import numpy as np, spectral.io.envi as envi; img = envi.open('" + hdr +
                             "'); a = np.asarray(img.load(dtype='float64', scale=True), dtype='<f8'); a.tofile('" + out +
                             "'); np.asarray(img.bands.centers, dtype='<f8').tofile('" + out + ".wl')";
  ASSERT_EQ(std::system((python + " -I -c \"" + script + "\"").c_str()), 0);
  std::ifstream in(out, std::ios::binary);
  std::vector<double> spy(6 * 4 * 36);
  in.read(reinterpret_cast<char*>(spy.data()), static_cast<std::streamsize>(spy.size() * 8));
  ASSERT_TRUE(in) << "Spectral Python wrote fewer values";
  EnviReader reader(hdr);
  const std::vector<double> ours = read_all(reader);
  // Spectral Python's load() has shape (lines, samples, bands): our pixel-major order. Both
  // divide the int16 by the scale in double.
  for (std::size_t i = 0; i < ours.size(); ++i) ASSERT_EQ(ours[i], spy[i]) << i;
  std::ifstream wl_in(out + ".wl", std::ios::binary);
  std::vector<double> wl_um(36);
  wl_in.read(reinterpret_cast<char*>(wl_um.data()), 36 * 8);
  ASSERT_TRUE(wl_in);
  for (std::size_t b = 0; b < 36; ++b) EXPECT_NEAR(reader.header().wavelength_nm[b], wl_um[b] * 1000.0, 1e-9);
}

}  // namespace
}  // namespace specshade
