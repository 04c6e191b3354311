// The validation atlas (PAPER.md §5): the metal Fresnel atlas (assumption 3 of §4 and its
// alternatives against the exact conductor Fresnel term) and the ColorChecker white-light
// error (§2's white-light assumption, without and with CAT02 adaptation).
#include "analysis/atlas.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "spectral/errors.hpp"

namespace specshade {
namespace {

const FresnelAngleCurve& find_curve(const std::vector<FresnelAngleCurve>& curves, const std::string& metal,
                                    const std::string& illuminant, const std::string& approximation) {
  for (const auto& c : curves)
    if (c.metal == metal && c.illuminant == illuminant && c.approximation == approximation) return c;
  throw std::runtime_error("no curve " + metal + "/" + illuminant + "/" + approximation);
}

// The default atlas, computed once for every test of this file.
const std::vector<FresnelAngleCurve>& default_atlas(double* seconds = nullptr) {
  static double elapsed = 0;
  static const std::vector<FresnelAngleCurve> curves = [] {
    const auto start = std::chrono::steady_clock::now();
    auto result = metal_fresnel_atlas();
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }();
  if (seconds) *seconds = elapsed;
  return curves;
}

TEST(AtlasFresnel, DefaultAtlasIsCompleteFiniteAndFast) {
  double seconds = 0;
  const auto& curves = default_atlas(&seconds);
  const auto metals = default_atlas_metals();
  const auto illuminants = default_atlas_illuminants();
  const auto approximations = fresnel_atlas_approximations();
  ASSERT_EQ(curves.size(), metals.size() * illuminants.size() * approximations.size());
  EXPECT_EQ(curves.front().metal, "Au");
  EXPECT_EQ(curves.front().illuminant, "E");
  EXPECT_EQ(curves.front().approximation, "normal-incidence");
  EXPECT_EQ(curves.back().metal, "mcpeak2015/Cu");
  for (const auto& c : curves) {
    ASSERT_EQ(c.angle_deg.size(), 90u) << describe(c);
    ASSERT_EQ(c.delta_E00.size(), 90u) << describe(c);
    EXPECT_EQ(c.angle_deg.front(), 0.0);
    EXPECT_EQ(c.angle_deg.back(), 89.0);
    double worst = 0;
    for (double dE : c.delta_E00) {
      ASSERT_TRUE(std::isfinite(dE)) << describe(c);
      ASSERT_GE(dE, 0.0);
      worst = std::max(worst, dE);
    }
    EXPECT_EQ(c.max_delta_E00, worst);
    EXPECT_TRUE(std::isfinite(c.delta_E00_at_80deg));
    EXPECT_NEAR(c.delta_E00_at_80deg, c.delta_E00[80], 1e-12) << describe(c);  // step 1°: 80° is on the grid
  }
  std::printf("[ measured ] default metal Fresnel atlas (%zu curves x 90 angles): %.3f s\n", curves.size(), seconds);
  EXPECT_LT(seconds, 30.0);
}

TEST(AtlasFresnel, SpectralFormsAreExactAtNormalIncidence) {
  // At θ = 0 every spectral form is F(λ, 0) = R(λ); schlick-rgb differs only by the
  // r̄ḡb̄ ↔ x̄ȳz̄ table mismatch.
  for (const auto& c : default_atlas()) {
    if (c.approximation == "schlick-rgb")
      EXPECT_LT(c.delta_E00.front(), 0.05) << describe(c);
    else
      EXPECT_LT(c.delta_E00.front(), 1e-6) << describe(c);
  }
}

TEST(AtlasFresnel, NormalIncidenceErrorGrowsTowardsGrazing) {
  const auto& curves = default_atlas();
  for (const auto& metal : default_atlas_metals())
    for (const auto& illuminant : default_atlas_illuminants()) {
      const auto& c = find_curve(curves, metal, illuminant, "normal-incidence");
      EXPECT_LT(c.delta_E00[10], c.delta_E00[60]) << describe(c);
      EXPECT_LT(c.delta_E00[60], c.delta_E00[85]) << describe(c);
    }
  const auto& gold = find_curve(curves, "Au", "D65", "normal-incidence");
  std::printf("[ measured ] Au under D65, F(λ,0) vs exact conductor: ΔE00 %.3f at 60°, %.3f at 80°, max %.3f\n",
              gold.delta_E00[60], gold.delta_E00_at_80deg, gold.max_delta_E00);
  for (const auto& approximation : fresnel_atlas_approximations())
    std::printf("[ measured ]   %s\n", describe(find_curve(curves, "Au", "D65", approximation)).c_str());
  for (const auto& metal : {"Cu", "Ag", "Al"})
    std::printf("[ measured ]   %s\n", describe(find_curve(curves, metal, "D65", "normal-incidence")).c_str());
  EXPECT_GT(gold.delta_E00_at_80deg, 1.0);
}

TEST(AtlasFresnel, SchlickOnColoursEqualsSpectralSchlick) {
  // Schlick's form is linear in F0, so it commutes with the integration: applied to C_0 and
  // C_s it gives the spectral Schlick colour up to the r̄ḡb̄ <-> x̄ȳz̄ table mismatch.
  const auto& curves = default_atlas();
  for (const auto& metal : default_atlas_metals())
    for (const auto& illuminant : default_atlas_illuminants()) {
      const auto& spectral = find_curve(curves, metal, illuminant, "schlick");
      const auto& rgb = find_curve(curves, metal, illuminant, "schlick-rgb");
      for (std::size_t i = 0; i < spectral.delta_E00.size(); ++i)
        ASSERT_NEAR(rgb.delta_E00[i], spectral.delta_E00[i], 0.05) << describe(rgb) << " at " << i << "°";
    }
}

TEST(AtlasFresnel, HeadlineTableAt80Degrees) {
  // Schlick follows the rise of the coloured metals towards white far better than F(λ, 0); it
  // misses the dip of the conductor Fresnel term before grazing, which dominates for W.
  const auto& curves = default_atlas();
  std::printf("[ measured ] ΔE00 against the exact conductor Fresnel term at 80°, D65:\n");
  std::printf("[ measured ]   %-14s %17s %8s %8s %12s\n", "metal", "normal-incidence", "eq19", "schlick",
              "schlick-rgb");
  for (const auto& metal : default_atlas_metals()) {
    std::printf("[ measured ]   %-14s", metal.c_str());
    for (const auto& approximation : fresnel_atlas_approximations())
      std::printf(" %*.3f", approximation == "normal-incidence" ? 17 : approximation == "schlick-rgb" ? 12 : 8,
                  find_curve(curves, metal, "D65", approximation).delta_E00_at_80deg);
    std::printf("\n");
  }
  for (const auto& metal : {"Au", "Cu"})
    for (const auto& illuminant : default_atlas_illuminants())
      EXPECT_LT(find_curve(curves, metal, illuminant, "schlick").delta_E00_at_80deg,
                find_curve(curves, metal, illuminant, "normal-incidence").delta_E00_at_80deg)
          << metal << " under " << illuminant;
}

TEST(AtlasFresnel, StepAndNamesAreValidated) {
  EXPECT_THROW(metal_fresnel_atlas({"Au"}, {"D65"}, 0.0), InvalidArgument);
  EXPECT_THROW(metal_fresnel_atlas({"Au"}, {"D65"}, -1.0), InvalidArgument);
  EXPECT_THROW(metal_fresnel_atlas({"Au"}, {"D65"}, std::numeric_limits<double>::quiet_NaN()), InvalidArgument);
  EXPECT_THROW(metal_fresnel_atlas({"Au"}, {"D65"}, 90.0), InvalidArgument);
  EXPECT_THROW(metal_fresnel_atlas({"Unobtainium"}, {"D65"}), InvalidArgument);
  EXPECT_THROW(metal_fresnel_atlas({"Au"}, {"no-such-light"}), InvalidArgument);
  EXPECT_TRUE(metal_fresnel_atlas({}, {"D65"}).empty());

  const auto coarse = metal_fresnel_atlas({"Au"}, {"D65"}, 7.0);  // 0, 7, ..., 84: 80° off the grid
  ASSERT_EQ(coarse.size(), 4u);
  EXPECT_EQ(coarse[0].angle_deg.size(), 13u);
  EXPECT_EQ(coarse[0].angle_deg.back(), 84.0);
  const auto& fine = find_curve(default_atlas(), "Au", "D65", "normal-incidence");
  EXPECT_NEAR(coarse[0].delta_E00_at_80deg, fine.delta_E00_at_80deg, 1e-12);
  EXPECT_NEAR(coarse[0].delta_E00[12], fine.delta_E00[84], 1e-12);

  const auto csv = to_csv(coarse);
  EXPECT_EQ(csv.rfind("metal,illuminant,approximation,angle_deg,delta_E00\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 13);
}

// ---- ColorChecker white-light error -------------------------------------------------------

const WhiteLightSummary& find_summary(const std::vector<WhiteLightSummary>& summaries, const std::string& name) {
  for (const auto& s : summaries)
    if (s.illuminant == name) return s;
  throw std::runtime_error("no summary for " + name);
}

TEST(AtlasWhiteLight, ColorCheckerUnderRealLights) {
  const auto errors = colorchecker_white_light_errors({"E", "D65", "A", "F11", "F2", "LED-B3"});
  ASSERT_EQ(errors.size(), 6u * 24u);
  for (const auto& e : errors) {
    ASSERT_TRUE(std::isfinite(e.delta_E00_unadapted) && std::isfinite(e.delta_E00_adapted)) << describe(e);
    if (e.illuminant == "E") {
      EXPECT_NEAR(e.delta_E00_unadapted, 0.0, 1e-9) << describe(e);
      EXPECT_NEAR(e.delta_E00_adapted, 0.0, 1e-9) << describe(e);
    }
  }
  const auto summaries = summarise(errors);
  ASSERT_EQ(summaries.size(), 6u);
  for (const auto& s : summaries) {
    EXPECT_EQ(s.patches, 24);
    std::printf("[ measured ] %s\n", describe(s).c_str());
  }
  const auto& d65 = find_summary(summaries, "D65");
  const auto& a = find_summary(summaries, "A");
  const auto& f11 = find_summary(summaries, "F11");
  EXPECT_LT(d65.mean_adapted, 0.25 * d65.mean_unadapted);
  EXPECT_LT(a.mean_adapted, 0.25 * a.mean_unadapted);
  EXPECT_GT(f11.mean_adapted, d65.mean_adapted);  // a line spectrum: more colour inconstancy

  for (const auto& e : errors)
    if (e.patch == "white_9.5" && e.illuminant == "A") {
      std::printf("[ measured ] %s\n", describe(e).c_str());
      EXPECT_GT(e.delta_E00_unadapted, 10.0);
      EXPECT_LT(e.delta_E00_adapted, 2.0);
    }
  std::printf("[ measured ] ColorChecker under A, white-light assumption: mean ΔE00 %.3f unadapted, %.3f adapted\n",
              a.mean_unadapted, a.mean_adapted);

  const auto csv = to_csv(errors);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 6 * 24);
  EXPECT_THROW(colorchecker_white_light_errors({"no-such-light"}), InvalidArgument);
}

}  // namespace
}  // namespace specshade
