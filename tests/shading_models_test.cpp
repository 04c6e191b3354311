// The paper's models at chosen points against hand computations, the paper's stated limits,
// and the derivation of eq. (2) from eq. (1): spectral and RGB evaluation agree.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "shading/models/metal.hpp"
#include "shading/models/phong.hpp"
#include "shading/models/translucency.hpp"
#include "spectral/datasets.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/spectral_grid.hpp"

namespace specshade {
namespace {

const Eigen::Vector3d kN{0, 0, 1};

// Geometry with the light at polar angle theta_deg in the x-z plane and the viewer at
// view_deg on the other side (coplanar).
ShadingGeometry geometry(double theta_deg, double view_deg) {
  const double t = theta_deg * std::numbers::pi / 180, v = view_deg * std::numbers::pi / 180;
  return ShadingGeometry::from_directions(kN, {std::sin(t), 0, std::cos(t)}, {-std::sin(v), 0, std::cos(v)});
}

TEST(ShadingGeometry, CosinesAndDegenerateCases) {
  const auto g = geometry(30, 30);  // viewer at the mirror direction
  EXPECT_NEAR(g.cos_theta, std::cos(std::numbers::pi / 6), 1e-15);
  EXPECT_NEAR(g.cos_delta, 1.0, 1e-15);
  EXPECT_NEAR(g.cos_alpha, 1.0, 1e-15);
  EXPECT_NEAR(g.cos_half_view, std::cos(std::numbers::pi / 6), 1e-15);
  EXPECT_TRUE(g.lit);
  // Light behind the surface: nothing lit, all light terms 0.
  const auto behind = ShadingGeometry::from_directions(kN, {0, 0, -1}, {0, 0, 1});
  EXPECT_FALSE(behind.lit);
  EXPECT_EQ(behind.cos_theta, 0.0);
  // L = −V with the viewer below the horizon: no half vector.
  const auto opposite = ShadingGeometry::from_directions(kN, {0.6, 0, 0.8}, {-0.6, 0, -0.8});
  EXPECT_FALSE(opposite.has_half_vector);
  EXPECT_EQ(opposite.cos_alpha, 0.0);
  // Zero-length inputs are back-facing, not NaN.
  const auto zero = ShadingGeometry::from_directions(Eigen::Vector3d::Zero(), {0, 0, 1}, {0, 0, 1});
  EXPECT_FALSE(zero.lit);
}

// eq. (2) at a point, by hand: C = [d + (1−d) cosθ] C_0 + W (cos δ)^n C_s.
TEST(Phong, Eq2ByHand) {
  const auto g = geometry(60, 20);
  const RGB C0{0.5, 0.2, 0.1}, Cs{1, 1, 1};
  const PhongParameters p{0.3, 0.8, 12};
  const LitTerm<RGB> light{C0, Cs, 1.0, g};
  const RGB c = phong<RGB>(C0, std::span(&light, 1), p);
  // R = 2(N·L)N − L for L at 60°: (−sin60, 0, cos60); V at 20° on the other side.
  const double cos_delta = -std::sin(std::numbers::pi / 3) * -std::sin(std::numbers::pi / 9) +
                           std::cos(std::numbers::pi / 3) * std::cos(std::numbers::pi / 9);
  const RGB expected = (0.3 + 0.7 * 0.5) * C0 + 0.8 * std::pow(cos_delta, 12) * Cs;
  EXPECT_TRUE(c.isApprox(expected, 1e-14));
}

// eq. (4): with W = 1 the highlight centre (cos δ = 1) is exactly the display white, and far
// from it (cos δ = 0) the colour is the diffuse C̄_1.
TEST(Phong, Eq4WhiteHighlightLimits) {
  const RGB C0{0.7, 0.3, 0.1}, white{1, 1, 1};
  const PhongParameters p{0.5, 1.0, 10};
  const LitTerm<RGB> centre{C0, C0, 1.0, geometry(30, 30)};
  EXPECT_TRUE((phong_white_highlight<RGB>(C0, std::span(&centre, 1), white, p) == white).all());
  // Light and viewer both at 45° on the same side: R·V = 0, so cos δ = 0 and C̄ = C̄_1.
  const LitTerm<RGB> away{C0, C0, 1.0, ShadingGeometry::from_directions(kN, {1, 0, 1}, {1, 0, 1})};
  ASSERT_NEAR(away.geometry.cos_delta, 0.0, 1e-15);
  const RGB c1 = (0.5 + 0.5 * away.geometry.cos_theta) * C0;
  EXPECT_TRUE(phong_white_highlight<RGB>(C0, std::span(&away, 1), white, p).isApprox(c1, 1e-14));
  // W = 0: no highlight at all.
  EXPECT_TRUE(phong_white_highlight<RGB>(C0, std::span(&centre, 1), white, {0.5, 0.0, 10})
                  .isApprox((0.5 + 0.5 * centre.geometry.cos_theta) * C0, 1e-15));
}

// A light of weight a_e blends its highlight with strength a_e W (cos δ)^n, as phong() weights
// its highlight term by a_e: at the centre of a weight-0.25 light, C̄ = C̄_1 + 0.25 (C̄_max − C̄_1).
TEST(Phong, WhiteHighlightCarriesTheLightWeight) {
  const RGB C0{0.7, 0.3, 0.1}, white{1, 1, 1};
  const PhongParameters p{0.5, 1.0, 10};
  const LitTerm<RGB> weak{C0, C0, 0.25, geometry(30, 30)};
  ASSERT_NEAR(weak.geometry.cos_delta, 1.0, 1e-15);
  const RGB c1 = 0.5 * C0 + 0.25 * 0.5 * weak.geometry.cos_theta * C0;  // eq. (4)'s C̄_1 with a_e = 0.25
  const RGB expected = c1 + 0.25 * (white - c1);
  EXPECT_TRUE(phong_white_highlight<RGB>(C0, std::span(&weak, 1), white, p).isApprox(expected, 1e-14));
  // Weight 0: that light adds no highlight.
  const LitTerm<RGB> off{C0, C0, 0.0, geometry(30, 30)};
  EXPECT_TRUE(phong_white_highlight<RGB>(C0, std::span(&off, 1), white, p).isApprox(0.5 * C0, 1e-15));
}

// A light behind the surface contributes nothing, highlight included; the ambient term stays.
TEST(Phong, LightBehindContributesNothing) {
  const RGB C0{0.7, 0.3, 0.1};
  const LitTerm<RGB> behind{C0, {1, 1, 1}, 1.0, ShadingGeometry::from_directions(kN, {0, 0.1, -1}, {0, 0, 1})};
  EXPECT_TRUE((phong<RGB>(C0, std::span(&behind, 1), {0.5, 1, 10}) == 0.5 * C0).all());
}

TEST(Translucency, KayOpacityLimits) {
  EXPECT_EQ(kay_opacity(0.3, 0.8, 0.0), 0.8);  // t_p = 0 gives t = t_h (0⁰ = 1)
  EXPECT_EQ(kay_opacity(1.0, 0.8, 0.0), 0.8);
  EXPECT_EQ(kay_opacity(1.0, 0.8, 1.0), 0.0);  // facing the viewer: transparent
  EXPECT_EQ(kay_opacity(0.0, 0.8, 1.0), 0.8);  // at the silhouette: t_h
  EXPECT_NEAR(kay_opacity(0.5, 0.8, 2.0), 0.8 * 0.25, 1e-15);
  EXPECT_EQ(kay_opacity(1.0 + 1e-15, 0.8, 0.5), 0.0);  // rounding above 1 is clamped, no NaN
}

// eq. (8) by hand: C̄ = C̄_1 + w (cos δ)^n (1 − C̄_1), C̄_1 = (1 − t) C̄_B + t [d + (1 − d) cos θ] C̄_0.
TEST(Translucency, Eq8ByHand) {
  const RGB behind{0.1, 0.6, 0.2}, C0{0.8, 0.4, 0.3}, white{1, 1, 1};
  const auto g = geometry(40, 10);
  const LitTerm<RGB> light{C0, C0, 1.0, g};
  const TranslucencyParameters p{0.4, 1.0, 10, 0.8, 1.0};
  const double cos_view = std::cos(10 * std::numbers::pi / 180);
  const double t = 0.8 * (1 - cos_view);
  const RGB c1 = (1 - t) * behind + t * (0.4 + 0.6 * g.cos_theta) * C0;
  const RGB expected = c1 + std::pow(g.cos_delta, 10) * (white - c1);
  EXPECT_TRUE(translucent<RGB>(behind, C0, std::span(&light, 1), white, cos_view, p).isApprox(expected, 1e-14));
}

// eq. (12) by hand with a simple D: C̄ = {d + Σ a_e D G/(N·V)} C̄_0; eq. (11) has the 1/π.
TEST(Metal, Eq11And12ByHand) {
  const RGB C0{0.9, 0.7, 0.3};
  const auto g = geometry(30, 10);
  const LitTerm<RGB> light{C0, C0, 0.7, g};
  auto D = [](double c) { return 2.0 * c; };
  const double nh = g.cos_alpha, nv = g.cos_view, vh = g.cos_half_view, nl = g.cos_theta;
  const double G = std::min({1.0, 2 * nh * nv / vh, 2 * nh * nl / vh});
  const RGB eq12 = metal_microfacet<RGB>(0.1 * C0, std::span(&light, 1), [&](std::size_t) { return D; }, kEq12SpecularScale);
  EXPECT_TRUE(eq12.isApprox((0.1 + 0.7 * D(nh) * G / nv) * C0, 1e-14));
  const RGB eq11 = metal_microfacet<RGB>(0.1 * C0, std::span(&light, 1), [&](std::size_t) { return D; }, kEq11SpecularScale);
  EXPECT_TRUE(eq11.isApprox((0.1 + 0.7 * D(nh) * G / (std::numbers::pi * nv)) * C0, 1e-14));
}

TEST(Metal, GeometricAttenuationStaysFiniteAtGrazingView) {
  // Viewer exactly at the horizon: N·V = 0; G/(N·V) tends to 2(N·H)/(V·H).
  const auto g = ShadingGeometry::from_directions(kN, {0.5, 0, std::sqrt(0.75)}, {-1, 0, 0});
  EXPECT_EQ(g.cos_view, 0.0);
  const double value = attenuation_over_cos_view(g);
  EXPECT_TRUE(std::isfinite(value));
  EXPECT_NEAR(value, 2 * g.cos_alpha / g.cos_half_view, 1e-12);
}

// eq. (15) and (16) by hand, with two lobes on the main light as in fig. 13.
TEST(Metal, Eq15And16ByHand) {
  const RGB C0{0.9, 0.7, 0.3};
  const auto g = geometry(50, 5);
  const LitTerm<RGB> light{C0, C0, 1.0, g};
  const std::vector<CosineLobe> lobes{{0.2, 20}, {0.8, 3}};
  auto lobes_for = [&](std::size_t) { return std::span<const CosineLobe>(lobes); };
  const RGB eq15 = metal_cosine_power<RGB>(0.1 * C0, std::span(&light, 1), lobes_for, CosinePowerForm::HalfVector);
  EXPECT_TRUE(eq15.isApprox((0.1 + 0.2 * std::pow(g.cos_alpha, 20) + 0.8 * std::pow(g.cos_alpha, 3)) * C0, 1e-14));
  const RGB eq16 = metal_cosine_power<RGB>(0.1 * C0, std::span(&light, 1), lobes_for, CosinePowerForm::MirrorDirection);
  EXPECT_TRUE(eq16.isApprox((0.1 + 0.2 * std::pow(g.cos_delta, 20) + 0.8 * std::pow(g.cos_delta, 3)) * C0, 1e-14));
  // Coplanar L, N, V: the angle between N and H is half that between R and V (PAPER.md), so
  // (16) falls off faster than (15) for the same exponent.
  const double alpha = std::acos(g.cos_alpha), delta = std::acos(g.cos_delta);
  EXPECT_NEAR(2 * alpha, delta, 1e-12);
  EXPECT_LT(eq16.x(), eq15.x());
}

// The paper's derivation of eq. (2) from eq. (1), numerically: with one light spectrum and
// λ-independent geometry, evaluating on spectra and integrating equals integrating first
// (C_0 = ∫ r̄ C I, C_s = ∫ r̄ I) and evaluating on RGB — for every model here.
TEST(SpectralVersusRGB, AgreeForOneLightSpectrum) {
  const SpectralGrid grid({380, 780, 5});
  const auto& chart = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  for (const char* light_name : {"D65", "A", "F2", "LED-B3"}) {
    Spectrum I = grid.sample(illuminant(light_name));
    I /= grid.luminance(I);  // Y = 1
    const Spectrum white_spectrum = grid.constant(1.0) / grid.luminance(grid.constant(1.0));
    const RGB white = grid.integrate(white_spectrum);
    for (const char* patch : {"orange", "blue", "white_9.5", "cyan"}) {
      const Spectrum C = grid.sample(chart.channel(patch));
      const Spectrum CI = C * I;
      const RGB C0 = grid.integrate(CI), Cs = grid.integrate(I);
      const std::vector<ShadingGeometry> geometries{geometry(30, 30), geometry(60, 10), geometry(80, 70), geometry(10, 5)};
      for (const auto& g : geometries) {
        const LitTerm<Spectrum> ls{CI, I, 1.0, g};
        const LitTerm<RGB> lr{C0, Cs, 1.0, g};
        const std::span<const LitTerm<Spectrum>> S(&ls, 1);
        const std::span<const LitTerm<RGB>> R(&lr, 1);
        auto agree = [&](const Spectrum& spectral, const RGB& rgb, const char* model) {
          const RGB integrated = grid.integrate(spectral);
          EXPECT_LE((integrated - rgb).abs().maxCoeff(), 1e-9 * std::max(1.0, rgb.abs().maxCoeff()))
              << model << " " << light_name << " " << patch;
        };
        const PhongParameters p{0.5, 0.8, 10};
        agree(phong<Spectrum>(CI, S, p), phong<RGB>(C0, R, p), "eq. (1), eq. (2)");
        agree(phong_white_highlight<Spectrum>(CI, S, white_spectrum, p), phong_white_highlight<RGB>(C0, R, white, p),
              "eq. (3), eq. (4)");
        const TranslucencyParameters t{0.5, 1.0, 10, 0.8, 1.0};
        agree(translucent<Spectrum>(0.3 * CI, CI, S, white_spectrum, 0.7, t),
              translucent<RGB>(0.3 * C0, C0, R, white, 0.7, t), "eq. (7), eq. (8)");
        auto D = [](std::size_t) { return [](double c) { return 25.0 * std::exp(-(1 - c * c) / (c * c) / 0.04) / std::pow(c, 4); }; };
        agree(metal_microfacet<Spectrum>(0.1 * CI, S, D, kEq12SpecularScale),
              metal_microfacet<RGB>(0.1 * C0, R, D, kEq12SpecularScale), "eq. (9), eq. (12), F(λ,0)");
      }
    }
  }
}

}  // namespace
}  // namespace specshade
