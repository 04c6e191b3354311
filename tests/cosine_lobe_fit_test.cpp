// eq. (15) and eq. (16) fitted numerically to eq. (12) (PAPER.md §4 "Cheaper forms", §5):
// exact recovery of known parameters, the fit to the two-lobe Beckmann highlight of
// figs. 10/11, and the exponent relation of the coplanar case.
#include "analysis/cosine_lobe_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "spectral/errors.hpp"

namespace specshade {
namespace {

std::vector<BeckmannLobe> figure_lobes() {
  const auto lobes = lobes_from_constraint(0.1, 0.1, 0.4, 0.5);  // figs. 10/11, eq. (14)
  return {lobes.begin(), lobes.end()};
}

void expect_finite(const CosineLobeFit& fit) {
  EXPECT_TRUE(std::isfinite(fit.a)) << describe(fit);
  EXPECT_TRUE(std::isfinite(fit.exponent)) << describe(fit);
  EXPECT_TRUE(std::isfinite(fit.rms_residual)) << describe(fit);
  EXPECT_TRUE(std::isfinite(fit.initial_rms_residual)) << describe(fit);
  EXPECT_TRUE(std::isfinite(fit.mean_delta_E00)) << describe(fit);
  EXPECT_TRUE(std::isfinite(fit.max_delta_E00)) << describe(fit);
  EXPECT_GE(fit.max_delta_E00, fit.mean_delta_E00);
}

TEST(CosineLobeFit, SceneCoversTheDisc) {
  const LobeFitScene scene = lobe_fit_scene(0.1, "Au", "E", 64);
  // Pixel centres inside the unit disc: close to π/4 of the 64² grid.
  EXPECT_NEAR(static_cast<double>(scene.pixels.size()) / (64.0 * 64.0), 3.14159265 / 4.0, 0.01);
  EXPECT_TRUE(scene.object.allFinite());
  EXPECT_GT(scene.object(0), scene.object(2));  // gold: more red than blue
  int lit = 0;
  for (const auto& g : scene.pixels) lit += g.lit ? 1 : 0;
  EXPECT_GT(lit, 0);
  EXPECT_LT(lit, static_cast<int>(scene.pixels.size()));
  EXPECT_THROW(lobe_fit_scene(0.1, "Au", "E", 1), InvalidArgument);
  EXPECT_THROW(lobe_fit_scene(1.5, "Au", "E", 64), InvalidArgument);
  EXPECT_THROW(lobe_fit_scene(0.1, "Unobtainium", "E", 64), InvalidArgument);
  EXPECT_THROW(lobe_fit_scene(0.1, "Au", "no-such-light", 64), InvalidArgument);
}

TEST(CosineLobeFit, RecoversKnownParametersOfEitherForm) {
  for (const auto form : {CosinePowerForm::HalfVector, CosinePowerForm::MirrorDirection}) {
    const CosineLobeFit fit = fit_cosine_lobe(form, 0.1, CosinePowerTarget{form, 0.7, 25.0}, "Au", "D65");
    expect_finite(fit);
    EXPECT_NEAR(fit.a, 0.7, 1e-8) << describe(fit);
    EXPECT_NEAR(fit.exponent, 25.0, 1e-6) << describe(fit);
    EXPECT_LT(fit.rms_residual, 1e-8) << describe(fit);
    EXPECT_LT(fit.max_delta_E00, 1e-6) << describe(fit);
    EXPECT_GT(fit.initial_rms_residual, 0.1) << describe(fit);
    EXPECT_TRUE(fit.converged) << describe(fit);
    std::printf("[ measured ] recovery: %s\n", describe(fit).c_str());
  }
}

TEST(CosineLobeFit, FitsTheBeckmannHighlightOfEq12) {
  const auto lobes = figure_lobes();
  const CosineLobeFit fit15 = fit_cosine_lobe(CosinePowerForm::HalfVector, 0.1, lobes, "Au", "E");
  const CosineLobeFit fit16 = fit_cosine_lobe(CosinePowerForm::MirrorDirection, 0.1, lobes, "Au", "E");
  for (const auto& fit : {fit15, fit16}) {
    expect_finite(fit);
    EXPECT_LT(fit.rms_residual, fit.initial_rms_residual) << describe(fit);
    EXPECT_TRUE(fit.converged) << describe(fit);
    EXPECT_GT(fit.a, 0.0) << describe(fit);
    EXPECT_GT(fit.exponent, 0.0) << describe(fit);
    EXPECT_EQ(fit.target.rfind("eq12", 0), 0u);
    std::printf("[ measured ] %s\n", describe(fit).c_str());
  }
  EXPECT_EQ(fit15.form, "eq15");
  EXPECT_EQ(fit16.form, "eq16");
  // The angle between N and H is half that between R and V (coplanar case): eq. (16) needs
  // a smaller exponent for the same highlight.
  EXPECT_LT(fit16.exponent, fit15.exponent);
  std::printf("[ measured ] eq. (15) vs (12), Au under E: a = %.4f, n = %.3f, ΔE00 mean %.3f, max %.3f; "
              "eq. (16): a = %.4f, M = %.3f (n15/M = %.2f)\n",
              fit15.a, fit15.exponent, fit15.mean_delta_E00, fit15.max_delta_E00, fit16.a, fit16.exponent,
              fit15.exponent / fit16.exponent);
}

TEST(CosineLobeFit, Eq12FitDoesNotDependOnTheStartingPoint) {
  const LobeFitScene scene = lobe_fit_scene(0.1, "Au", "E", 64);
  const auto target = render_lobe_fit_target(scene, MicrofacetTarget{figure_lobes()});
  const CosineLobeFit reference = fit_cosine_lobe_to(CosinePowerForm::HalfVector, scene, target);
  for (const CosineLobe start : {CosineLobe{0.2, 2.0}, CosineLobe{0.5, 60.0}, CosineLobe{2.0, 200.0}}) {
    const CosineLobeFit fit = fit_cosine_lobe_to(CosinePowerForm::HalfVector, scene, target, start);
    EXPECT_NEAR(fit.a, reference.a, 1e-6 * reference.a) << describe(fit);
    EXPECT_NEAR(fit.exponent, reference.exponent, 1e-6 * reference.exponent) << describe(fit);
  }
}

TEST(CosineLobeFit, FitToGivenColoursValidatesItsInput) {
  const LobeFitScene scene = lobe_fit_scene(0.1, RGB(0.5, 0.4, 0.3), 16);
  std::vector<RGB> target = render_lobe_fit_target(scene, CosinePowerTarget{CosinePowerForm::HalfVector, 0.5, 8.0});
  const CosineLobeFit fit = fit_cosine_lobe_to(CosinePowerForm::HalfVector, scene, target);
  EXPECT_NEAR(fit.a, 0.5, 1e-8);
  EXPECT_NEAR(fit.exponent, 8.0, 1e-6);
  EXPECT_TRUE(fit.metal.empty());
  target.pop_back();
  EXPECT_THROW(fit_cosine_lobe_to(CosinePowerForm::HalfVector, scene, target), InvalidArgument);
  target.push_back(RGB(std::nan(""), 0, 0));
  EXPECT_THROW(fit_cosine_lobe_to(CosinePowerForm::HalfVector, scene, target), InvalidArgument);
}

}  // namespace
}  // namespace specshade
