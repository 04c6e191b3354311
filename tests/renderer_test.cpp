// The renderer: the spectral and RGB paths agree where the paper's derivation is exact, and
// differ where an approximation is made; geometry and coverage of a sphere.
#include <gtest/gtest.h>

#include "shading/models/metal_ior.hpp"
#include "analysis/paper_figures.hpp"
#include "shading/render/renderer.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {
namespace {

const FigureTile& tile_of(const std::vector<PaperFigure>& figures, const std::string& id, std::size_t tile) {
  for (const auto& f : figures)
    if (f.id == id) return f.tiles.at(tile);
  throw std::out_of_range("no figure " + id);
}

double max_difference(const ImageRGB& a, const ImageRGB& b) {
  double worst = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) worst = std::max(worst, double((a.at(x, y) - b.at(x, y)).abs().maxCoeff()));
  return worst;
}

// Every figure scene uses one light spectrum (E) and, for metals, F(λ, 0): the spectral and RGB
// paths must agree to rounding (the images are stored as float: 6e-8 relative).
TEST(Renderer, SpectralAndRGBPathsAgreeOnThePaperFigures) {
  for (const auto& figure : paper_figures(48)) {
    for (const auto& tile : figure.tiles) {
      const Render spectral = render(tile.scene, {SpectralPath{}});
      const Render rgb = render(tile.scene, {RGBPath{}});
      EXPECT_LE(max_difference(spectral.cie_rgb, rgb.cie_rgb), 1e-6) << figure.id << " " << tile.label;
    }
  }
}

TEST(Renderer, SphereCoverageAndHighlight) {
  Scene scene = tile_of(paper_figures(101), "fig05", 4).scene;  // n = 10
  const Render r = render(scene, {RGBPath{}});
  // The sphere of radius 1 in a view 2.3 wide covers π/2.3² of the tile.
  std::size_t covered = 0;
  for (auto c : r.coverage) covered += c;
  EXPECT_NEAR(static_cast<double>(covered) / static_cast<double>(r.coverage.size()), 3.14159265 / (2.3 * 2.3), 0.01);
  // Corners are background (black); the brightest pixel is white (W = 1 at the highlight centre).
  EXPECT_EQ(r.cie_rgb.at(0, 0).maxCoeff(), 0.0f);
  float brightest = 0;
  for (int y = 0; y < r.cie_rgb.height(); ++y)
    for (int x = 0; x < r.cie_rgb.width(); ++x) brightest = std::max(brightest, r.cie_rgb.at(x, y).minCoeff());
  EXPECT_GT(brightest, 0.97f);
}

// Under a light that is not E the metal with the exact conductor Fresnel term differs from
// F(λ, 0) — the approximation is visible where V·H is small (a light from behind: V·H = 0.33
// at the highlight) — while with F(λ, 0) the two paths still agree.
TEST(Renderer, ConductorFresnelDiffersFromNormalIncidence) {
  Scene scene = tile_of(paper_figures(64), "fig10", 2).scene;  // gold
  scene.lights.front().spectrum = illuminant("A");
  scene.lights.front().direction = Eigen::Vector3d(1, 0, -0.8).normalized();
  const Render normal_spectral = render(scene, {SpectralPath{}});
  const Render normal_rgb = render(scene, {RGBPath{}});
  EXPECT_LE(max_difference(normal_spectral.cie_rgb, normal_rgb.cie_rgb), 1e-6);
  scene.objects.front().model.metal.fresnel = FresnelModel::ExactConductor;
  const Render exact = render(scene, {SpectralPath{}});
  EXPECT_GT(max_difference(exact.cie_rgb, normal_rgb.cie_rgb), 1e-3);
}

TEST(Renderer, KeepsTheSpectrumAndIntegratesItToThePixel) {
  RenderOptions options{SpectralPath{GridSampling{}, true}};
  const Render r = render(tile_of(paper_figures(32), "fig05", 0).scene, options);
  ASSERT_TRUE(r.spectrum.has_value());
  EXPECT_EQ(r.spectrum->band_count(), 81u);
  EXPECT_EQ(r.spectrum->width(), 32);
}

// The RGB light assumptions: under E every assumption is the truth; under A the white-light
// assumption shifts every pixel, while "main" equals "actual" for a one-light scene.
TEST(Renderer, RGBLightAssumptions) {
  Scene scene = tile_of(paper_figures(48), "fig05", 4).scene;
  auto rgb = [&](RGBLights lights) {
    return render(scene, {RGBPath{lights}}).cie_rgb;
  };
  EXPECT_LE(max_difference(rgb(RGBLights::White), rgb(RGBLights::Actual)), 1e-7);
  scene.lights.front().spectrum = illuminant("A");
  EXPECT_LE(max_difference(rgb(RGBLights::Main), rgb(RGBLights::Actual)), 1e-7);
  EXPECT_GT(max_difference(rgb(RGBLights::White), rgb(RGBLights::Actual)), 0.02);
}

TEST(Renderer, SceneWithoutLuminousLightIsRejected) {
  Scene scene = tile_of(paper_figures(16), "fig05", 0).scene;
  scene.lights.front().spectrum = SpectralDistribution::constant(0.0, {380, 780, 5});
  EXPECT_THROW(render(scene, {RGBPath{}}), InvalidArgument);
}

}  // namespace
}  // namespace specshade

namespace specshade {
namespace {

// A filtering translucent object: the spectral path multiplies spectra, the RGB path colours;
// they differ (the product of integrals is not the integral of the product), and with the
// filter off the two paths agree again.
TEST(Renderer, FilteringTranslucencyIsAProductOfSpectra) {
  Scene scene = tile_of(paper_figures(48), "fig07", 3).scene;  // t_h = 0.8, t_p = 0, yellow wall
  scene.lights.front().spectrum = illuminant("D65");
  const RenderOptions rgb{RGBPath{}};
  EXPECT_LE(max_difference(render(scene, {}).cie_rgb, render(scene, rgb).cie_rgb), 1e-6);
  scene.objects.front().model.translucency.filter = true;
  const double difference = max_difference(render(scene, {}).cie_rgb, render(scene, rgb).cie_rgb);
  EXPECT_GT(difference, 1e-3);
  std::printf("[ measured ] filtering translucency (blue before yellow, D65): max |dRGB| spectral vs RGB %.3g\n", difference);
}

}  // namespace
}  // namespace specshade
