// `specshade image` in-process: ENVI cubes and spectral OpenEXR written by the test (the
// ColorChecker chart of envi_test_cube.hpp), converted, read back, and compared with
// `specshade colour` on the same spectra (data/reflectances/colorchecker_babelcolor_avg.csv)
// with the same options.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "envi_test_cube.hpp"
#include "image/exr_io.hpp"
#include "image/png_io.hpp"
#include "spectral/colour/colour_space.hpp"
#include "temporary_directory.hpp"

namespace specshade::cli {
namespace {

using test_support::colorchecker_chart;
using test_support::CubeFormat;
using test_support::write_envi_cube;

const std::string kChartCsv =
    (std::filesystem::path(SPECSHADE_SOURCE_DIR) / "data" / "reflectances" / "colorchecker_babelcolor_avg.csv").string();

// `specshade colour FILE --format json OPTIONS`: the XYZ and RGB of the 24 patches.
struct Colours {
  std::vector<Eigen::Vector3d> XYZ, RGB;
};
Colours colour_of_chart(const std::vector<std::string>& options) {
  std::vector<std::string> args{"colour", kChartCsv, "--format", "json"};
  args.insert(args.end(), options.begin(), options.end());
  const auto r = test_support::run_cli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  Colours c;
  for (const auto& s : json.at("samples")) {
    c.XYZ.emplace_back(s.at("XYZ")[0].get<double>(), s.at("XYZ")[1].get<double>(), s.at("XYZ")[2].get<double>());
    c.RGB.emplace_back(s.at("RGB")[0].get<double>(), s.at("RGB")[1].get<double>(), s.at("RGB")[2].get<double>());
  }
  EXPECT_EQ(c.XYZ.size(), 24u);
  return c;
}

class CliImage : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.file(name); }
  std::string chart(const CubeFormat& f = {}, const std::string& name = "chart") const {
    return write_envi_cube(dir_.root(), name, colorchecker_chart(), f);
  }
  test_support::TemporaryDirectory dir_;
};

// The EXR of `image` equals `colour`'s values (XYZ / 100 for --space xyz, RGB otherwise), to
// float precision: 1e-5 relative (float storage 6e-8, float products ~1e-7), 1e-7 absolute
// for RGB components near 0.
void expect_matches_colour(const std::string& exr, const std::vector<Eigen::Vector3d>& expected) {
  const ExrRgbImage image = read_exr_rgb(exr);
  ASSERT_EQ(image.image.width(), 6);
  ASSERT_EQ(image.image.height(), 4);
  for (int patch = 0; patch < 24; ++patch) {
    const Eigen::Vector3d got = image.image.at(patch % 6, patch / 6).cast<double>();
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(got[k], expected[static_cast<std::size_t>(patch)][k], 1e-5 * std::abs(expected[static_cast<std::size_t>(patch)][k]) + 1e-7)
          << "patch " << patch + 1 << " channel " << k;
  }
}

TEST_F(CliImage, XyzEqualsColourUnderEachSetting) {
  const std::string cube = chart();
  const std::vector<std::vector<std::string>> settings{
      {},                                                                      // D65, CIE 1931 2°, ASTM E308 5 nm
      {"--illuminant", "A", "--observer", "cie1964-10", "--interval", "10"},  // E2022 10 nm weights
      {"--illuminant", "F11", "--method", "integration", "--interval", "1", "--range", "380-780"},
  };
  for (const auto& s : settings) {
    std::vector<std::string> args{"image", cube, "-o", path("xyz.exr"), "--space", "xyz"};
    args.insert(args.end(), s.begin(), s.end());
    const auto r = test_support::run_cli(args);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, path("xyz.exr") + "\n");
    auto xyz = colour_of_chart(s);
    for (auto& v : xyz.XYZ) v /= 100.0;
    expect_matches_colour(path("xyz.exr"), xyz.XYZ);
    // The chromaticities attribute of the XYZ "space": primaries (1, 0), (0, 1), (0, 0).
    const ExrRgbImage image = read_exr_rgb(path("xyz.exr"));
    ASSERT_TRUE(image.has_chromaticities);
    EXPECT_NEAR(image.chromaticities.red_xy.x(), 1.0, 1e-7);
    EXPECT_NEAR(image.chromaticities.blue_xy.y(), 0.0, 1e-7);
  }
}

// --compression: the same pixels, bit for bit, whatever the (lossless) compression; a name not
// offered is refused before anything is written.
TEST_F(CliImage, EveryCompressionHoldsTheSamePixels) {
  const std::string cube = chart();
  ASSERT_EQ(test_support::run_cli({"image", cube, "-o", path("zip.exr")}).status, 0);
  const ExrRgbImage zip = read_exr_rgb(path("zip.exr"));
  for (const std::string compression : {"piz", "none", "zip"}) {
    const auto r = test_support::run_cli({"image", cube, "-o", path(compression + ".exr"), "--compression", compression});
    ASSERT_EQ(r.status, 0) << r.err;
    const ExrRgbImage other = read_exr_rgb(path(compression + ".exr"));
    EXPECT_TRUE(other.image == zip.image) << compression;
  }
  const auto bad = test_support::run_cli({"image", cube, "-o", path("bad.exr"), "--compression", "lzw"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("lzw not in {zip,piz,none}"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(path("bad.exr")));
}

TEST_F(CliImage, RgbEqualsColourInEveryLayoutAndType) {
  // The same chart in several layouts gives the same colours, each equal to `colour`'s RGB to
  // the precision of its storage (10000-step int16: 5e-5 in reflectance, so 1e-4 in RGB).
  const Colours expected = colour_of_chart({"--space", "display-p3", "--adaptation", "bradford"});
  CubeFormat bip_float64;
  bip_float64.type = EnviDataType::Float64;
  bip_float64.interleave = EnviInterleave::BIP;
  bip_float64.big_endian = true;
  CubeFormat bil_um;
  bil_um.interleave = EnviInterleave::BIL;
  bil_um.micrometres = true;
  bil_um.header_offset = 512;
  for (const CubeFormat& f : {CubeFormat{}, bip_float64, bil_um}) {
    const auto r = test_support::run_cli(
        {"image", chart(f, "c" + to_string(f.interleave)), "-o", path("rgb.exr"), "--space", "display-p3", "--adaptation", "bradford"});
    ASSERT_EQ(r.status, 0) << r.err;
    expect_matches_colour(path("rgb.exr"), expected.RGB);
    const ExrRgbImage image = read_exr_rgb(path("rgb.exr"));
    EXPECT_NEAR(image.chromaticities.red_xy.x(), rgb_colour_space("display-p3").primary_red_xy.x(), 1e-7);
  }
  CubeFormat int16;
  int16.type = EnviDataType::Int16;
  int16.scale = 10000;
  ASSERT_EQ(test_support::run_cli({"image", chart(int16, "int16"), "-o", path("i.exr"), "--space", "display-p3", "--adaptation",
                                   "bradford"}).status, 0);
  const ExrRgbImage image = read_exr_rgb(path("i.exr"));
  for (int patch = 0; patch < 24; ++patch)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(image.image.at(patch % 6, patch / 6)[k], expected.RGB[static_cast<std::size_t>(patch)][k], 1e-4);
}

TEST_F(CliImage, EmissiveIsColourBeforeItsNormalisation) {
  // `colour --emissive` normalises each spectrum to Y = 100; `image --emissive` keeps the
  // radiance scale, so its XYZ is colour's times Y / 100 — the same chromaticity.
  const std::string cube = chart();
  ASSERT_EQ(test_support::run_cli({"image", cube, "-o", path("e.exr"), "--space", "xyz", "--emissive"}).status, 0);
  const Colours c = colour_of_chart({"--emissive"});
  const ExrRgbImage image = read_exr_rgb(path("e.exr"));
  for (int patch = 0; patch < 24; ++patch) {
    const Eigen::Vector3d got = image.image.at(patch % 6, patch / 6).cast<double>();
    const Eigen::Vector3d want = c.XYZ[static_cast<std::size_t>(patch)] * (got.y() / 100.0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-5 * want[k]) << patch;
    // A reflectance under E integrates to Y < 1 on this scale (reflectances < 1).
    EXPECT_LT(got.y(), 1.0);
    EXPECT_GT(got.y(), 0.01);
  }
}

TEST_F(CliImage, EmissiveRgbIsAdaptedFromTheIlluminantsWhite) {
  // With --adaptation, `colour --emissive` adapts from the illuminant's white (here A) to the
  // space's; `image --emissive` does the same to the unnormalised XYZ: RGB = colour's · Y / 100.
  const std::string cube = chart();
  const std::vector<std::string> options{"--emissive", "--illuminant", "A", "--adaptation", "bradford"};
  std::vector<std::string> xyz_args{"image", cube, "-o", path("y.exr"), "--space", "xyz", "--illuminant", "A", "--emissive"};
  ASSERT_EQ(test_support::run_cli(xyz_args).status, 0);
  std::vector<std::string> rgb_args{"image", cube, "-o", path("rgb.exr")};
  rgb_args.insert(rgb_args.end(), options.begin(), options.end());
  ASSERT_EQ(test_support::run_cli(rgb_args).status, 0);
  const Colours c = colour_of_chart(options);
  const ExrRgbImage Y = read_exr_rgb(path("y.exr")), rgb = read_exr_rgb(path("rgb.exr"));
  for (int patch = 0; patch < 24; ++patch) {
    const double scale = Y.image.at(patch % 6, patch / 6).y();  // Y / 100 of the raw radiance
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(rgb.image.at(patch % 6, patch / 6)[k], c.RGB[static_cast<std::size_t>(patch)][k] * scale, 1e-5 * scale)
          << patch;
  }
}

TEST_F(CliImage, ScaleMultipliesEveryPixel) {
  const std::string cube = chart();
  ASSERT_EQ(test_support::run_cli({"image", cube, "-o", path("s1.exr")}).status, 0);
  ASSERT_EQ(test_support::run_cli({"image", cube, "-o", path("s2.exr"), "--scale", "0.5"}).status, 0);
  const ExrRgbImage a = read_exr_rgb(path("s1.exr")), b = read_exr_rgb(path("s2.exr"));
  for (int patch = 0; patch < 24; ++patch)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(b.image.at(patch % 6, patch / 6)[k], 0.5 * a.image.at(patch % 6, patch / 6)[k], 1e-7) << patch;
}

TEST_F(CliImage, SpectralExrInputGivesTheSameColours) {
  const auto chart_values = colorchecker_chart();
  SpectralImage spectral(6, 4, chart_values.wavelength_nm);
  for (std::size_t i = 0; i < chart_values.values.size(); ++i) spectral.data()[i] = static_cast<float>(chart_values.values[i]);
  write_spectral_exr(path("chart.exr"), spectral);
  ASSERT_EQ(test_support::run_cli({"image", path("chart.exr"), "-o", path("from_exr.exr")}).status, 0);
  ASSERT_EQ(test_support::run_cli({"image", chart(), "-o", path("from_envi.exr")}).status, 0);
  EXPECT_EQ(read_exr_rgb(path("from_exr.exr")).image, read_exr_rgb(path("from_envi.exr")).image);
  expect_matches_colour(path("from_exr.exr"), colour_of_chart({}).RGB);  // default --space srgb
}

TEST_F(CliImage, PngShowsTheChart) {
  const std::string cube = chart();
  const auto r = test_support::run_cli({"image", cube, "-o", path("a.exr"), "--png", path("a.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, path("a.exr") + "\n" + path("a.png") + "\n");
  const PngImage png = read_png_rgb8(path("a.png"));
  ASSERT_EQ(png.image.width(), 6);
  ASSERT_EQ(png.image.height(), 4);
  // Patch 19 (white 9.5, x 0, y 3) is near the display's white, patch 24 (black 2) dark;
  // patch 15 (red, x 2, y 2) has R far above G and B.
  const auto px = [&](int x, int y, int k) { return png.image.data()[(y * 6 + x) * 3 + k]; };
  EXPECT_GT(px(0, 3, 1), 225);
  EXPECT_LT(px(5, 3, 1), 70);
  EXPECT_GT(px(2, 2, 0), px(2, 2, 1) + 80);
}

TEST_F(CliImage, ProgressForLargeCubes) {
  // 2048 × 256 × 33 = 17.3 M values (above 16 M), stored as bytes (17 MB).
  test_support::TestCube big;
  big.width = 2048;
  big.height = 256;
  for (int b = 0; b < 33; ++b) big.wavelength_nm.push_back(400 + 10 * b);
  big.values.assign(big.width * big.height * 33, 0.5);
  CubeFormat f;
  f.type = EnviDataType::UInt8;
  f.scale = 254;
  const std::string cube = write_envi_cube(dir_.root(), "big", big, f);
  const auto r = test_support::run_cli({"image", cube, "-o", path("big.exr"), "--space", "xyz"});
  ASSERT_EQ(r.status, 0) << r.err;
  // 16 MB strips of 62 lines: a report at each strip that crosses a tenth (20, 40, 70, 90 %).
  std::size_t reports = 0;
  for (std::size_t at = r.err.find(" % ("); at != std::string::npos; at = r.err.find(" % (", at + 1)) ++reports;
  EXPECT_GE(reports, 3u) << r.err;
  EXPECT_NE(r.err.find("specshade image: 90 % (248 of 256 lines)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2048 × 256 × 33 bands (400-720 nm, ENVI bsq uint8, reflectance scale factor 254)"), std::string::npos)
      << r.err;
  const auto quiet = test_support::run_cli({"image", cube, "-o", path("big.exr"), "--space", "xyz", "-q"});
  EXPECT_EQ(quiet.err, "");
  // A flat 50 % grey (127 / 254 exactly): Y = 0.5 of the perfect diffuser's 1.
  EXPECT_NEAR(read_exr_rgb(path("big.exr")).image.at(1000, 100).y(), 0.5, 1e-5);
}

TEST_F(CliImage, ErrorsBeforeAnythingIsWritten) {
  const std::string cube = chart();
  // The output directory is checked first.
  auto r = test_support::run_cli({"image", cube, "-o", path("missing/out.exr")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("-o: " + path("missing/out.exr")), std::string::npos) << r.err;
  // Wrong extension.
  r = test_support::run_cli({"image", cube, "-o", path("out.png")});
  EXPECT_EQ(r.status, 2);
  // A cube without wavelengths.
  std::string text;
  {
    std::ifstream in(cube);
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  text = text.substr(0, text.find("wavelength units"));
  std::ofstream(path("nowl.hdr")) << text;
  std::filesystem::copy_file(dir_.root() / "chart", dir_.root() / "nowl");
  r = test_support::run_cli({"image", path("nowl.hdr"), "-o", path("out.exr")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(path("nowl.hdr") + ": no 'wavelength = { ... }' list"), std::string::npos) << r.err;
  // A NaN pixel names its position; no output is left.
  auto values = colorchecker_chart();
  values.values[(1 * 6 + 2) * 36 + 35] = std::numeric_limits<double>::infinity();
  r = test_support::run_cli({"image", write_envi_cube(dir_.root(), "inf", values, {}), "-o", path("out.exr")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("pixel x = 2, y = 1, band 35 (730 nm): inf is not a finite value"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("out.exr")));
  // Several illuminants: one image has one.
  r = test_support::run_cli({"image", cube, "-o", path("out.exr"), "--illuminant", "D65,A"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("one illuminant for an image"), std::string::npos) << r.err;
}

TEST_F(CliImage, DataFileAsCube) {
  CubeFormat f;
  f.data_extension = "img";
  chart(f, "named");
  const auto r = test_support::run_cli({"image", path("named.img"), "-o", path("n.exr")});
  ASSERT_EQ(r.status, 0) << r.err;
  expect_matches_colour(path("n.exr"), colour_of_chart({}).RGB);
}

}  // namespace
}  // namespace specshade::cli
