// The exact path: per-scene integrals of the products of spectra and tabulated
// Fresnel integrals give the 1 nm spectral answer within the requested ΔE00 tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <variant>

#include "analysis/colour_error.hpp"
#include "analysis/error_statistics.hpp"
#include "paper_scenes.hpp"
#include "shading/render/exact_terms.hpp"
#include "shading/render/fresnel_integral_table.hpp"
#include "shading/models/metal_ior.hpp"
#include "analysis/paper_figures.hpp"
#include "shading/render/renderer.hpp"
#include "shading/scene/scene_json.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {
namespace {

using test_support::paper_scene;
// The brute-force reference: the spectral path on 1 nm over the scene's range.
Render brute_force_1nm(Scene scene) {
  scene.wavelengths.interval_nm = 1.0;
  return render(scene, {SpectralPath{}});
}

ErrorStatistics delta_E00(const Render& reference, const Render& test) {
  const DeltaEImage d = delta_E00_image(reference.cie_rgb, test.cie_rgb, cie_rgb_display_white_XYZ());
  EXPECT_EQ(d.non_finite_count, 0u);
  return error_statistics(d.delta_E, reference.coverage);
}

Render exact(const Scene& scene, double tolerance = 1e-3) {
  return render(scene, {ExactPath{tolerance}});
}

// The three scenes of data/scenes/: conductor Fresnel under D65 and A (three lights), a
// filtering translucent sphere under F11, Phong under A.
TEST(ExactPath, MatchesOneNanometreBruteForceOnThePaperScenes) {
  for (const char* name : {"paper_metals_under_D65_and_A.json", "paper_translucency_under_F11.json",
                           "paper_colours_under_A.json"}) {
    const Scene scene = paper_scene(name, 256, 160);
    const Render reference = brute_force_1nm(scene);
    const Render x = exact(scene);
    const ErrorStatistics e = delta_E00(reference, x);
    EXPECT_LE(e.max, 1e-3) << name;
    EXPECT_GT(e.count, 10000u) << name;
    std::printf("[ measured ] exact path vs 1 nm brute force, %s: max dE00 %.3g, mean %.3g; %zu Fresnel tables\n", name,
                e.max, e.mean, x.fresnel_tables);
  }
}

// A looser tolerance builds smaller tables and still holds; eq. (19) with R of gold (n ≈ 40
// in the red: a narrow dip near grazing incidence) is the hardest case for the tables.
TEST(ExactPath, ToleranceIsMetForEveryRequestedLevel) {
  Scene scene = paper_scene("paper_metals_under_D65_and_A.json", 192, 120);
  for (auto& o : scene.objects) o.model.metal.fresnel = FresnelModel::CookTorranceFromR;
  const Render reference = brute_force_1nm(scene);
  for (double tolerance : {1e-4, 1e-3, 1e-2, 1e-1}) {
    const Render x = exact(scene, tolerance);
    const ErrorStatistics e = delta_E00(reference, x);
    EXPECT_LE(e.max, tolerance) << tolerance;
    std::printf("[ measured ] exact path, eq. (19) metals, tolerance %.0e: max dE00 %.3g\n", tolerance, e.max);
  }
}

// Where no table is needed (filters, Phong, Schlick, F(λ, 0)) the exact path is the 1 nm
// spectral path up to float storage.
TEST(ExactPath, EqualsSpectralWithoutFresnelTables) {
  Scene scene = paper_scene("paper_translucency_under_F11.json", 160, 100);
  Scene metals = paper_scene("paper_metals_under_D65_and_A.json", 160, 100);
  for (auto& o : metals.objects) o.model.metal.fresnel = FresnelModel::Schlick;
  for (const Scene* s : {&scene, &metals}) {
    const Render reference = brute_force_1nm(*s);
    const Render x = exact(*s);
    EXPECT_EQ(x.fresnel_tables, 0u);
    double worst = 0;
    for (int y = 0; y < s->height; ++y)
      for (int xx = 0; xx < s->width; ++xx) {
        const Eigen::Array3f a = reference.cie_rgb.at(xx, y), b = x.cie_rgb.at(xx, y);
        worst = std::max(worst, double(((a - b).abs() / a.abs().max(1e-3f)).maxCoeff()));
      }
    EXPECT_LT(worst, 1e-5);
  }
}

// Rows go to whichever thread asks next (parallel_rows.hpp): the pixels must not depend on
// which thread computed them, nor on how many there were.
TEST(ExactPath, EveryPathGivesTheSamePixelsOnAnyNumberOfThreads) {
  for (const std::string name :
       {"paper_metals_under_D65_and_A.json", "paper_translucency_under_F11.json", "paper_colours_under_A.json"}) {
    const Scene scene = paper_scene(name, 96, 60);
    for (const RenderPath& path : {RenderPath{SpectralPath{}}, RenderPath{RGBPath{}}, RenderPath{ExactPath{}},
                                   RenderPath{SpectralPath{HeroSampling{4, 1}}}}) {
      const Render one = render(scene, {path, 1});
      for (int threads : {2, 5}) {
        const Render many = render(scene, {path, threads});
        EXPECT_EQ(many.coverage, one.coverage) << name << " " << to_string(path) << " on " << threads;
        EXPECT_EQ(many.front_object, one.front_object) << name << " " << to_string(path) << " on " << threads;
        bool same = true;
        for (int y = 0; y < scene.height; ++y)
          for (int x = 0; x < scene.width; ++x) same = same && (many.cie_rgb.at(x, y) == one.cie_rgb.at(x, y)).all();
        EXPECT_TRUE(same) << name << " " << to_string(path) << " on " << threads;
      }
    }
  }
}

// The table's own bound: at random angles the interpolation error stays within a small
// multiple of the tolerance it was built for (the check is at interval midpoints).
TEST(FresnelIntegralTable, InterpolationErrorAtRandomAngles) {
  const SpectralGrid grid({380, 780, 1});
  const MultiSpectralDistributions nk = metal_ior("Au");
  const Spectrum n = grid.sample(nk.channel("n")), k = grid.sample(nk.channel("k"));
  const Spectrum I = grid.sample(illuminant("A"));
  auto G = [&](double c) {
    Spectrum F(n.size());
    for (Eigen::Index i = 0; i < n.size(); ++i) F(i) = fresnel_conductor(c, n(i), k(i));
    return FresnelIntegralTable::Values(grid.integrate(F * I).matrix());
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double tolerance : {1e-3, 1e-5, 1e-7}) {
    const FresnelIntegralTable table = FresnelIntegralTable::build(G, tolerance);
    EXPECT_LE(table.achieved_relative_error(), tolerance);
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
      const double c = u(rng);
      const RGB g = G(c).array();
      worst = std::max(worst, (table(c) - g).abs().maxCoeff() / CIE_RGB_luminance(g));
    }
    EXPECT_LE(worst, 4 * tolerance) << tolerance;
    EXPECT_GT(table.dense_intervals(), 0) << "a smooth conductor term is looked up on the dense table";
    std::printf("[ measured ] gold conductor table, tolerance %.0e: %d cubic intervals, %d dense, max relative error at "
                "2000 random angles %.3g\n",
                tolerance, table.intervals(), table.dense_intervals(), worst);
  }
  // Nodes include both ends: normal and grazing incidence are reproduced exactly.
  const FresnelIntegralTable table = FresnelIntegralTable::build(G, 1e-3);
  EXPECT_TRUE(((table(1.0) - G(1.0).array()).abs() <= 1e-15 * G(1.0).array().abs().maxCoeff()).all());
  EXPECT_TRUE(((table(0.0) - G(0.0).array()).abs() <= 1e-15 * G(0.0).array().abs().maxCoeff()).all());
  EXPECT_TRUE(table(std::nan("")).allFinite());
  EXPECT_THROW(FresnelIntegralTable::build(G, 0.0), InvalidArgument);
}

// A term too curved for the dense table within its 2^13 intervals keeps the cubic lookups,
// within the tolerance all the same. exp(50 c): linear interpolation's error h² G''/8 G needs
// h <= 1.3e-5 for half of 1e-7 (80,000 intervals), and h <= 1.3e-3 for half of 1e-3.
TEST(FresnelIntegralTable, TooCurvedForTheDenseTableKeepsTheCubicLookups) {
  auto G = [](double c) { return FresnelIntegralTable::Values(Eigen::Vector3d::Constant(std::exp(50 * c))); };
  const FresnelIntegralTable fine = FresnelIntegralTable::build(G, 1e-7);
  EXPECT_EQ(fine.dense_intervals(), 0);
  const FresnelIntegralTable coarse = FresnelIntegralTable::build(G, 1e-3);
  EXPECT_GE(coarse.dense_intervals(), 512);
  EXPECT_LE(coarse.dense_intervals(), 2048);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double c = u(rng);
    const double g = std::exp(50 * c);
    EXPECT_EQ((fine(c) - fine.cubic(c)).abs().maxCoeff(), 0.0);
    EXPECT_LE((fine(c) - g).abs().maxCoeff(), 4e-7 * g) << c;
    EXPECT_LE((coarse(c) - g).abs().maxCoeff(), 4e-3 * g) << c;
  }
}

// Schlick's form is linear in R0, so the RGB path's Schlick on C_0 and C_s is the integral of
// the spectral Schlick term: `--path auto` may take the RGB path for such a scene.
TEST(ExactPath, SchlickOnTheRGBPathIsExactAndAutoTakesIt) {
  Scene scene = paper_scene("paper_metals_under_D65_and_A.json", 160, 100);
  for (auto& o : scene.objects) o.model.metal.fresnel = FresnelModel::Schlick;
  const Render spectral = render(scene, {SpectralPath{}});
  const Render rgb = render(scene, {RGBPath{}});
  EXPECT_LT(delta_E00(spectral, rgb).max, 1e-4);
  EXPECT_TRUE(std::holds_alternative<RGBPath>(automatic_path(scene)));
  for (auto& o : scene.objects) o.model.metal.fresnel = FresnelModel::ExactConductor;
  EXPECT_TRUE(std::holds_alternative<ExactPath>(automatic_path(scene)));
  EXPECT_TRUE(std::holds_alternative<RGBPath>(automatic_path(paper_scene("paper_colours_under_A.json", 256, 160))));
  EXPECT_TRUE(std::holds_alternative<ExactPath>(automatic_path(paper_scene("paper_translucency_under_F11.json", 256, 160))));
}

// The other samplings of the spectral path: hero wavelengths are unbiased for the 1 nm sum
// (the mean over pixels of many samples approaches it), the linear basis with as many
// components as independent products is exact, and both stay finite.
TEST(SpectralSampling, HeroAndLinearBasisConvergeToOneNanometre) {
  Scene scene = paper_scene("paper_translucency_under_F11.json", 64, 40);
  const Render reference = brute_force_1nm(scene);
  double previous = 1e300;
  for (int M : {1, 16, 256}) {
    const double mean = delta_E00(reference, render(scene, {SpectralPath{HeroSampling{M}}})).mean;
    EXPECT_LT(mean, previous) << M;
    previous = mean;
  }
  EXPECT_LT(previous, 5.0);  // ~1/sqrt(M): 33 at M = 1 (bench), so ~2 at M = 256
  SpectralPath basis{BasisSampling{400}};  // reduced to the rank of the scene's products
  EXPECT_LT(delta_E00(reference, render(scene, {basis})).max, 1e-3);
  basis.keep_spectrum = true;
  EXPECT_THROW(render(scene, {basis}), InvalidArgument);
}

// A point rule as the spectral grid: the 1 nm brute-force rule given as nodes and weights
// renders what the uniform 1 nm grid renders.
TEST(SpectralSampling, PointRuleGridEqualsUniformGrid) {
  Scene scene = paper_scene("paper_colours_under_A.json", 64, 40);
  const SpectralGrid uniform({380, 780, 1});
  TristimulusWeights one_nm = uniform.weights();
  one_nm.name = "1 nm as a rule";
  const GridSampling rule{std::make_shared<const SpectralGrid>(one_nm)};
  EXPECT_LT(delta_E00(brute_force_1nm(scene), render(scene, {SpectralPath{rule}})).max, 1e-6);
  EXPECT_THROW(SpectralGrid(TristimulusWeights{.name = "decreasing", .shape = {}, .wavelengths_nm = {500, 400},
                                               .matrix = Eigen::Matrix<double, 3, 2>::Ones()}),
               InvalidArgument);
  EXPECT_THROW(SpectralGrid(TristimulusWeights{.name = "wrong width", .shape = {}, .wavelengths_nm = {400, 500},
                                               .matrix = Eigen::Matrix<double, 3, 3>::Ones()}),
               InvalidArgument);
}

}  // namespace
}  // namespace specshade
