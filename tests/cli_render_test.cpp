// `specshade render` and `specshade figures` in-process: real EXR and PNG files, read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "cli_run.hpp"
#include "image/exr_io.hpp"
#include "image/png_io.hpp"
#include "spectral/colour/colour_space.hpp"
#include "temporary_directory.hpp"

namespace specshade::cli {
namespace {

// The exit status of the program run with args, its stderr in *err_text when given.
int run_cli_status(std::vector<std::string> args, std::string* err_text = nullptr) {
  const auto r = test_support::run_cli(std::move(args));
  if (err_text) *err_text = r.err;
  return r.status;
}

// A scene of tests/data/scenes/ (a path, not string concatenation: GCC 12 warns falsely about
// operator+ on strings here, PR 105329).
std::string test_scene(const char* name) {
  return (std::filesystem::path(SPECSHADE_TEST_DIR) / "data" / "scenes" / name).string();
}

class CliRender : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.file(name); }
  test_support::TemporaryDirectory dir_;
};

TEST_F(CliRender, RendersASceneToExrPngAndSpectralExr) {
  const std::string scene = test_scene("figure9_translucent.json");
  std::string err;
  ASSERT_EQ(run_cli_status({"render", scene, "--path", "spectral", "-o", path("a.exr"), "--png", path("a.png"), "--spectral-exr",
                     path("s.exr")}, &err), 0) << err;
  const auto exr = read_exr_rgb(path("a.exr"));
  EXPECT_EQ(exr.image.width(), 256);
  EXPECT_EQ(exr.image.height(), 160);
  ASSERT_TRUE(exr.has_chromaticities);
  // The chromaticities attribute holds the CIE 1931 RGB primaries and white E.
  EXPECT_NEAR(exr.chromaticities.red_xy.x(), rgb_colour_space("cie-rgb").primary_red_xy.x(), 1e-6);
  EXPECT_NEAR(exr.chromaticities.white_xy.x(), 1.0 / 3.0, 1e-6);
  const auto png = read_png_rgb8(path("a.png"));
  EXPECT_EQ(png.image.width(), 256);
  const auto spectral = read_spectral_exr(path("s.exr"));
  EXPECT_EQ(spectral.band_count(), 81u);
  EXPECT_NE(err.find("on the spectral path"), std::string::npos);
}

TEST_F(CliRender, BadSceneOrOutputFailsWithoutWriting) {
  std::string err;
  EXPECT_EQ(run_cli_status({"render", path("missing.json"), "-o", path("b.exr")}, &err), 1);
  EXPECT_NE(err.find("missing.json"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(path("b.exr")));
  const std::string scene = test_scene("minimal.json");
  EXPECT_EQ(run_cli_status({"render", scene, "-o", path("no/such/dir/b.exr")}, &err), 1);
  EXPECT_EQ(run_cli_status({"render", scene, "--path", "rgb", "--spectral-exr", path("s.exr"), "-o", path("b.exr")}, &err), 1);
  EXPECT_NE(err.find("--spectral-exr needs --path spectral"), std::string::npos) << err;
}

// -o OUT.png writes the displayed image (never an EXR under a .png name) and nothing else;
// it equals the --png of the same render.
TEST_F(CliRender, OutputNamedPngIsThePngOfTheDisplay) {
  const std::string scene = test_scene("minimal.json");
  std::string err;
  ASSERT_EQ(run_cli_status({"render", scene, "--path", "rgb", "-o", path("only.png")}, &err), 0) << err;
  ASSERT_EQ(run_cli_status({"render", scene, "--path", "rgb", "-o", path("b.exr"), "--png", path("b.png")}, &err), 0) << err;
  const auto only = read_png_rgb8(path("only.png"));
  const auto both = read_png_rgb8(path("b.png"));
  ASSERT_EQ(only.image.width(), both.image.width());
  EXPECT_TRUE(std::equal(only.image.data(), only.image.data() + 3 * only.image.pixel_count(), both.image.data()));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_.root()), std::filesystem::directory_iterator{}), 3);
  // --display paper gives other bytes than the default colorimetric display.
  ASSERT_EQ(run_cli_status({"render", scene, "--path", "rgb", "-o", path("paper.png"), "--display", "paper"}, &err), 0) << err;
  const auto paper = read_png_rgb8(path("paper.png"));
  EXPECT_FALSE(std::equal(paper.image.data(), paper.image.data() + 3 * paper.image.pixel_count(), only.image.data()));
  EXPECT_EQ(run_cli_status({"render", scene, "-o", path("x.png"), "--adopted-white", "D99"}, &err), 1);
  EXPECT_NE(err.find("--adopted-white"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(path("x.png")));
}

// compare --exr: the two renders and the six ΔE00 maps as float OpenEXR; the JSON carries
// the absolute statistics as before, and `adapted` and `per_object` beside them.
TEST_F(CliRender, CompareWritesExrsAndAdaptedMetrics) {
  const std::string scene = test_scene("minimal.json");
  std::string err;
  ASSERT_EQ(run_cli_status({"compare", scene, "--report", path("report"), "--exr", path("exr"), "--json", path("m.json")}, &err), 0)
      << err;
  for (const char* name : {"spectral.exr", "rgb.exr", "dE00_spectral_vs_rgb_absolute.exr", "dE00_spectral_vs_rgb_adapted.exr",
                           "dE00_light_assumption_absolute.exr", "dE00_light_assumption_adapted.exr",
                           "dE00_spectral_products_absolute.exr", "dE00_spectral_products_adapted.exr"})
    EXPECT_TRUE(std::filesystem::exists(path(std::string("exr/") + name))) << name;
  EXPECT_EQ(read_exr_rgb(path("exr/spectral.exr")).image.width(), read_exr_rgb(path("exr/rgb.exr")).image.width());
  std::ifstream in(path("m.json"));
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key : {"\"spectral_vs_rgb\"", "\"adapted\"", "\"per_object\"", "\"reference_white_XYZ\"", "\"p95\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_NE(err.find("adapted mean"), std::string::npos) << err;
}

TEST_F(CliRender, FiguresWritesEverySheet) {
  std::string err;
  ASSERT_EQ(run_cli_status({"figures", "--out", path("figs"), "--tile", "40"}, &err), 0) << err;
  for (int n = 5; n <= 13; ++n) {
    const std::string id = (n < 10 ? "fig0" : "fig") + std::to_string(n);
    const auto png = read_png_rgb8(path("figs/" + id + ".png"));
    EXPECT_GT(png.image.width(), 40) << id;
    const auto exr = read_exr_rgb(path("figs/" + id + ".exr"));
    EXPECT_EQ(exr.image.width(), png.image.width()) << id;
  }
  EXPECT_EQ(run_cli_status({"figures", "--out", path("figs"), "--only", "fig99"}, &err), 1);
}

}  // namespace
}  // namespace specshade::cli
