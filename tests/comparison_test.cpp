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
  EXPECT_LT(c.total.statistics.max, 1e-3);
  EXPECT_GT(c.total.statistics.count, 1000u);
  std::printf("[ measured ] eq. (1)->(2) exact case (F11, eq. 4): max dE00 %.3g over %zu pixels\n",
              c.total.statistics.max, c.total.statistics.count);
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
  EXPECT_GT(c.total.statistics.mean, 5.0);
  EXPECT_NEAR(c.light_assumption.statistics.mean, c.total.statistics.mean, 1e-3);
  EXPECT_LT(c.spectral_products.statistics.max, 1e-3);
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
  EXPECT_GT(c.spectral_products.statistics.max, 0.5);
}

}  // namespace
}  // namespace specshade
