// The comparison of the RGB shortcut with the spectral computation: exact where eq. (1) → (2)
// holds, and the error split between the light assumption and the spectral products.
#include <gtest/gtest.h>

#include "analysis/comparison.hpp"
#include "analysis/paper_figures.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {
namespace {

Scene figure_tile(const std::string& id, std::size_t tile) {
  for (const auto& f : paper_figures(64))
    if (f.id == id) return f.tiles.at(tile).scene;
  throw std::out_of_range(id);
}

// One light spectrum times one material spectrum everywhere: the RGB path is exact. The
// renders are stored as float, so "exact" means ΔE00 at float rounding.
TEST(Comparison, ExactCaseIsAtRoundingLevel) {
  Scene scene = figure_tile("fig05", 4);
  scene.lights.front().spectrum = illuminant("F11");
  const SceneComparison c = compare_scene(scene, RGBLights::Actual);
  EXPECT_TRUE(c.approximations.empty());
  EXPECT_LT(c.total.absolute.statistics.max, 1e-3);
  EXPECT_GT(c.total.absolute.statistics.count, 1000u);
  std::printf("[ measured ] eq. (1)->(2) exact case (F11, eq. 4): max dE00 %.3g over %zu pixels\n",
              c.total.absolute.statistics.max, c.total.absolute.statistics.count);
}

// Under illuminant A the white-light assumption is the whole error; the spectral products
// (none here) contribute nothing.
TEST(Comparison, WhiteLightAssumptionUnderA) {
  Scene scene = figure_tile("fig05", 4);
  scene.lights.front().spectrum = illuminant("A");
  scene.lights.front().spectrum_name = std::string(1, 'A');  // (not = "A": GCC 12 PR 105329 false -Wrestrict)
  const SceneComparison c = compare_scene(scene, RGBLights::White);
  ASSERT_EQ(c.approximations.size(), 2u);  // the light and the ambient (which follows it)
  EXPECT_EQ(c.approximations.front().name, "white-light");
  EXPECT_GT(c.total.absolute.statistics.mean, 5.0);
  EXPECT_NEAR(c.light_assumption.absolute.statistics.mean, c.total.absolute.statistics.mean, 1e-3);
  EXPECT_LT(c.spectral_products.absolute.statistics.max, 1e-3);
}

// A neutral grey (constant reflectance 0.5, phong, d = 1, W = 0) lit by A, against the RGB
// shortcut under white light: absolutely (both relative to E) the spectral render is yellow
// and the RGB one grey; adapted (the spectral render relative to A's white, the RGB render to
// E) both are the same grey, so the adapted ΔE00 is rounding. The whites are reported.
TEST(Comparison, AdaptedDifferenceTakesEachRenderRelativeToItsOwnWhite) {
  Scene scene = figure_tile("fig05", 4);
  scene.lights.resize(1);
  scene.lights.front().spectrum = illuminant("A");
  scene.ambient.reset();
  for (SceneObject& o : scene.objects) {
    o.model.kind = ModelKind::Phong;
    o.model.phong = PhongParameters{1.0, 0.0, 10.0};
    o.material.reflectance = SpectralDistribution::constant(0.5, scene.wavelengths, "grey");
  }
  const SceneComparison c = compare_scene(scene, RGBLights::White);
  EXPECT_GT(c.total.absolute.statistics.mean, 10.0);
  EXPECT_LT(c.total.adapted.statistics.max, 1e-3);
  EXPECT_TRUE(c.total.absolute.reference_white_XYZ.isApprox(Eigen::Vector3d::Ones(), 1e-15));
  // A's white: x = 0.44758, y = 0.40745 for the 2° observer (CIE 015:2018); on the scene's 5 nm
  // grid over 380-780 nm within 2e-4.
  const Eigen::Vector3d A = c.total.adapted.reference_white_XYZ;
  EXPECT_NEAR(A.x() / A.sum(), 0.4476, 2e-4);
  EXPECT_NEAR(A.y() / A.sum(), 0.4074, 2e-4);
  EXPECT_NEAR(c.total.adapted.test_white_XYZ.x() / c.total.adapted.test_white_XYZ.sum(), 1.0 / 3.0, 1e-3);
  // Per object: one entry per object, over the pixels where it is in front.
  ASSERT_EQ(c.total.absolute.per_object.size(), scene.objects.size());
  std::size_t pixels = 0;
  for (const ErrorStatistics& s : c.total.absolute.per_object) pixels += s.count;
  EXPECT_EQ(pixels, c.total.absolute.statistics.count);
  std::printf("[ measured ] grey under A vs the white-light shortcut: absolute mean dE00 %.3f, adapted max %.3g\n",
              c.total.absolute.statistics.mean, c.total.adapted.statistics.max);
}

// A metal with the exact conductor Fresnel term: the spectral products carry the error even
// with the actual lights.
TEST(Comparison, FresnelErrorRemainsWithActualLights) {
  Scene scene = figure_tile("fig10", 2);
  scene.objects.front().model.metal.fresnel = FresnelModel::ExactConductor;
  scene.lights.front().direction = Eigen::Vector3d(1, 0, -0.8).normalized();
  const SceneComparison c = compare_scene(scene, RGBLights::Actual);
  ASSERT_EQ(c.approximations.size(), 1u);
  EXPECT_EQ(c.approximations.front().name, "fresnel");
  EXPECT_GT(c.spectral_products.absolute.statistics.max, 0.5);
}

}  // namespace
}  // namespace specshade
