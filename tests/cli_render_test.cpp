// `specshade render` and `specshade figures` in-process: real EXR and PNG files, read back.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.hpp"
#include "image/exr_io.hpp"
#include "image/png_io.hpp"
#include "spectral/colour/colour_space.hpp"
#include "temporary_directory.hpp"

namespace specshade::cli {
namespace {

int run_cli(std::vector<std::string> args, std::string* err_text = nullptr) {
  const auto r = test_support::run_cli(std::move(args));
  if (err_text) *err_text = r.err;
  return r.status;
}

class CliRender : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.file(name); }
  test_support::TemporaryDirectory dir_;
};

TEST_F(CliRender, RendersASceneToExrPngAndSpectralExr) {
  const std::string scene = std::string(SPECSHADE_TEST_DIR) + "/data/scenes/figure9_translucent.json";
  std::string err;
  ASSERT_EQ(run_cli({"render", scene, "--path", "spectral", "-o", path("a.exr"), "--png", path("a.png"), "--spectral-exr",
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
  EXPECT_EQ(run_cli({"render", path("missing.json"), "-o", path("b.exr")}, &err), 1);
  EXPECT_NE(err.find("missing.json"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(path("b.exr")));
  const std::string scene = std::string(SPECSHADE_TEST_DIR) + "/data/scenes/minimal.json";
  EXPECT_EQ(run_cli({"render", scene, "-o", path("no/such/dir/b.exr")}, &err), 1);
  EXPECT_EQ(run_cli({"render", scene, "--path", "rgb", "--spectral-exr", path("s.exr"), "-o", path("b.exr")}, &err), 1);
  EXPECT_NE(err.find("--spectral-exr needs --path spectral"), std::string::npos) << err;
}

TEST_F(CliRender, FiguresWritesEverySheet) {
  std::string err;
  ASSERT_EQ(run_cli({"figures", "--out", path("figs"), "--tile", "40"}, &err), 0) << err;
  for (int n = 5; n <= 13; ++n) {
    const std::string id = (n < 10 ? "fig0" : "fig") + std::to_string(n);
    const auto png = read_png_rgb8(path("figs/" + id + ".png"));
    EXPECT_GT(png.image.width(), 40) << id;
    const auto exr = read_exr_rgb(path("figs/" + id + ".exr"));
    EXPECT_EQ(exr.image.width(), png.image.width()) << id;
  }
  EXPECT_EQ(run_cli({"figures", "--out", path("figs"), "--only", "fig99"}, &err), 1);
}

}  // namespace
}  // namespace specshade::cli
