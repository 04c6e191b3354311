// The microfacet terms of the metal model: the eq. (17) Beckmann lobe and the eq. (13)
// two-lobe mix, the eq. (14) constraint, eq. (18) geometric attenuation and G/(N·V) — hand
// computations, the normalisation of D, and the degenerate limits.
#include "numeric_constants.hpp"
#include "shading/models/microfacet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "spectral/errors.hpp"

namespace specshade {
namespace {

using test_support::kInf;
using test_support::kNaN;
using test_support::kPi;

double deg(double degrees) { return degrees * kPi / 180.0; }

// eq. (17) written out with tan²α = (1 − cos²α)/cos²α.
double beckmann_by_hand(double m, double c) {
  const double tan2 = (1.0 - c * c) / (c * c);
  return std::exp(-tan2 / (m * m)) / (m * m * c * c * c * c);
}

// A direction in the x-z plane at angle theta from the normal z, on the +x (side = 1) or
// −x (side = −1) side.
Eigen::Vector3d in_plane(double theta_deg, double side) {
  return {side * std::sin(deg(theta_deg)), 0.0, std::cos(deg(theta_deg))};
}

const Eigen::Vector3d kNormal(0.0, 0.0, 1.0);

TEST(MicrofacetBeckmann, PeakIsOneOverMSquared) {
  for (const double m : {0.05, 0.1, 0.4, 1.0, 3.0}) {
    EXPECT_DOUBLE_EQ(beckmann(m, 1.0), 1.0 / (m * m)) << m;
    EXPECT_DOUBLE_EQ(beckmann(m, 1.0 + 1e-15), 1.0 / (m * m)) << m;  // clamped to 1
  }
  EXPECT_DOUBLE_EQ(beckmann(1e-10, 1.0), 1e20);
  EXPECT_NEAR(beckmann(1e-150, 1.0), kBeckmannCap, 1e-12 * kBeckmannCap);
}

TEST(MicrofacetBeckmann, HandComputedPoints) {
  // m = 0.4, α = 30°: tan²α = (1/4)/(3/4) = 1/3, cos⁴α = 9/16.
  EXPECT_NEAR(beckmann(0.4, std::cos(deg(30.0))), std::exp(-(1.0 / 3.0) / 0.16) / (0.16 * 9.0 / 16.0), 1e-13);
  // m = 0.1, α = 5°, 10°; m = 0.4, α = 45° (tan² = 1, cos⁴ = 1/4).
  EXPECT_NEAR(beckmann(0.4, std::sqrt(0.5)), std::exp(-1.0 / 0.16) / (0.16 * 0.25), 1e-13);
  for (const double m : {0.1, 0.4, 0.7}) {
    for (const double alpha : {1.0, 5.0, 10.0, 20.0, 45.0, 70.0, 85.0}) {
      const double c = std::cos(deg(alpha));
      const double expected = beckmann_by_hand(m, c);
      EXPECT_NEAR(beckmann(m, c), expected, 1e-12 * std::max(expected, 1e-300)) << m << " " << alpha;
    }
  }
}

TEST(MicrofacetBeckmann, IntegratesToPiWithTheCosineFactor) {
  // ∫ D(m, α) cos α dω = 2π ∫₀^{π/2} D cos α sin α dα = π (eq. 13 carries no 1/π; eq. 10 does).
  for (const double m : {0.1, 0.4}) {
    const int intervals = 200000;  // composite Simpson
    const double h = (kPi / 2.0) / intervals;
    double sum = 0.0;
    for (int i = 0; i <= intervals; ++i) {
      const double a = i * h;
      const double f = beckmann(m, std::cos(a)) * std::cos(a) * std::sin(a);
      sum += f * (i == 0 || i == intervals ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
    }
    const double integral = 2.0 * kPi * sum * h / 3.0;
    EXPECT_NEAR(integral, kPi, 1e-6) << m;
  }
}

TEST(MicrofacetBeckmann, DegenerateLimits) {
  for (const double m : {0.1, 0.4}) {
    EXPECT_DOUBLE_EQ(beckmann(m, 0.0), 0.0);      // α = 90°
    EXPECT_DOUBLE_EQ(beckmann(m, -1e-17), 0.0);   // back-facing rounding
    EXPECT_DOUBLE_EQ(beckmann(m, -1.0), 0.0);
    EXPECT_DOUBLE_EQ(beckmann(m, kNaN), 0.0);
    EXPECT_DOUBLE_EQ(beckmann(m, 1e-300), 0.0);   // far past underflow
    EXPECT_LT(beckmann(m, 1e-3), 1e-100);         // cos α -> 0 gives 0
  }
  // m -> 0: 0 off the peak, finite at it.
  for (const double m : {1e-10, 1e-100, 1e-160, 1e-300, 5e-324}) {
    EXPECT_DOUBLE_EQ(beckmann(m, std::cos(deg(1.0))), 0.0) << m;
    EXPECT_DOUBLE_EQ(beckmann(m, 1e-200), 0.0) << m;
    EXPECT_TRUE(std::isfinite(beckmann(m, 1.0))) << m;
    EXPECT_LE(beckmann(m, 1.0), kBeckmannCap) << m;
  }
  EXPECT_DOUBLE_EQ(beckmann(1e-160, 1.0), kBeckmannCap);
  // Large m flattens the lobe to 1/(m² cos⁴α) -> 0.
  EXPECT_NEAR(beckmann(1e3, 0.5), 1.0 / (1e6 * 0.0625) * std::exp(-3.0 / 1e6), 1e-20);
  EXPECT_DOUBLE_EQ(beckmann(1e200, 0.5), 0.0);
  // Invalid roughness.
  for (const double m : {0.0, -0.1, kNaN, kInf, -kInf}) EXPECT_THROW(beckmann(m, 0.5), InvalidArgument) << m;
}

TEST(MicrofacetBeckmann, NeverNaNOrInfOverAGrid) {
  const std::vector<double> ms = {5e-324, 1e-300, 1e-160, 1e-150, 1e-100, 1e-10, 0.01, 0.1, 0.4, 1.0, 10.0, 1e10, 1e200, 1e308};
  const std::vector<double> cosines = {-kInf, -1.0, -1e-17, 0.0, 5e-324, 1e-300, 1e-160, 1e-100, 1e-17, 1e-8,
                                       0.1, 0.5, 0.9, 1.0 - 1e-16, 1.0, 1.0 + 1e-15, 2.0, kInf, kNaN};
  for (const double m : ms) {
    for (const double c : cosines) {
      const double D = beckmann(m, c);
      EXPECT_TRUE(std::isfinite(D)) << m << " " << c;
      EXPECT_GE(D, 0.0) << m << " " << c;
      EXPECT_LE(D, kBeckmannCap) << m << " " << c;
    }
  }
}

TEST(MicrofacetTwoLobe, IsTheWeightedSum) {
  const std::vector<BeckmannLobe> lobes = {{0.3, 0.1}, {0.7, 0.4}};
  for (const double alpha : {0.0, 3.0, 10.0, 30.0, 60.0}) {
    const double c = std::cos(deg(alpha));
    const double expected = 0.3 * beckmann_by_hand(0.1, c) + 0.7 * beckmann_by_hand(0.4, c);
    EXPECT_NEAR(two_lobe_beckmann(lobes, c), expected, 1e-12 * expected) << alpha;
  }
  EXPECT_DOUBLE_EQ(two_lobe_beckmann(lobes, 1.0), 0.3 / 0.01 + 0.7 / 0.16);
  EXPECT_DOUBLE_EQ(two_lobe_beckmann({}, 0.7), 0.0);
  EXPECT_DOUBLE_EQ(two_lobe_beckmann(lobes, 0.0), 0.0);
  const std::vector<BeckmannLobe> one = {{2.0, 0.25}};
  EXPECT_DOUBLE_EQ(two_lobe_beckmann(one, 0.8), 2.0 * beckmann(0.25, 0.8));
  // Weight 0 is a lobe that contributes nothing, even at a capped peak.
  const std::vector<BeckmannLobe> zero = {{0.0, 1e-300}, {1.0, 0.4}};
  EXPECT_DOUBLE_EQ(two_lobe_beckmann(zero, 1.0), 1.0 / 0.16);
  const std::vector<BeckmannLobe> huge = {{1e300, 1e-160}};
  EXPECT_DOUBLE_EQ(two_lobe_beckmann(huge, 1.0), kBeckmannCap);
  for (const double w : {-0.1, kNaN, kInf}) {
    const std::vector<BeckmannLobe> bad = {{w, 0.1}};
    EXPECT_THROW(two_lobe_beckmann(bad, 0.5), InvalidArgument) << w;
  }
  const std::vector<BeckmannLobe> bad_m = {{0.5, 0.0}};
  EXPECT_THROW(two_lobe_beckmann(bad_m, 0.5), InvalidArgument);
}

TEST(MicrofacetConstraint, HighlightCentreIsExactlyOne) {
  struct Case {
    double d, m1, m2, share1;
  };
  // Fig. 10: m1 = 0.1, m2 = 0.4, with several d and shares; then other roughnesses.
  const std::vector<Case> cases = {{0.1, 0.1, 0.4, 0.5}, {0.05, 0.1, 0.4, 0.2},  {0.2, 0.1, 0.4, 0.8},
                                   {0.0, 0.1, 0.4, 0.5}, {0.1, 0.1, 0.4, 0.0},   {0.1, 0.1, 0.4, 1.0},
                                   {0.3, 0.05, 0.6, 0.37}, {0.01, 0.02, 0.9, 0.63}, {0.15, 0.3, 0.3, 0.5},
                                   {0.07, 1e-3, 2.0, 0.91}, {1.0, 0.1, 0.4, 0.5}};
  for (const Case& k : cases) {
    const auto lobes = lobes_from_constraint(k.d, k.m1, k.m2, k.share1);
    EXPECT_EQ(lobes[0].m, k.m1);
    EXPECT_EQ(lobes[1].m, k.m2);
    // eq. (14): w1/m1² + w2/m2² = 1 − d, with w1/m1² = share1 (1 − d).
    const double a = lobes[0].weight / (k.m1 * k.m1), b = lobes[1].weight / (k.m2 * k.m2);
    EXPECT_NEAR(a + b, 1.0 - k.d, 1e-15) << k.d << " " << k.share1;
    EXPECT_NEAR(a, k.share1 * (1.0 - k.d), 1e-15) << k.d << " " << k.share1;
    EXPECT_GE(lobes[0].weight, 0.0);
    EXPECT_GE(lobes[1].weight, 0.0);
    EXPECT_NEAR(highlight_centre_value(k.d, lobes), 1.0, 1e-15) << k.d << " " << k.m1 << " " << k.m2 << " " << k.share1;
  }
  // The fig. 10 weights for d = 0.1 and an even share, written out: w_j = ½ · 0.9 · m_j².
  const auto fig10 = lobes_from_constraint(0.1, 0.1, 0.4, 0.5);
  EXPECT_NEAR(fig10[0].weight, 0.0045, 1e-17);
  EXPECT_NEAR(fig10[1].weight, 0.072, 1e-16);
}

TEST(MicrofacetConstraint, InvalidInputsAreErrors) {
  EXPECT_THROW(lobes_from_constraint(-0.1, 0.1, 0.4, 0.5), InvalidArgument);
  EXPECT_THROW(lobes_from_constraint(1.1, 0.1, 0.4, 0.5), InvalidArgument);
  EXPECT_THROW(lobes_from_constraint(kNaN, 0.1, 0.4, 0.5), InvalidArgument);
  EXPECT_THROW(lobes_from_constraint(0.1, 0.1, 0.4, -0.01), InvalidArgument);
  EXPECT_THROW(lobes_from_constraint(0.1, 0.1, 0.4, 1.01), InvalidArgument);
  EXPECT_THROW(lobes_from_constraint(0.1, 0.0, 0.4, 0.5), InvalidArgument);
  EXPECT_THROW(lobes_from_constraint(0.1, 0.1, -0.4, 0.5), InvalidArgument);
  EXPECT_THROW(lobes_from_constraint(0.1, 1e-200, 0.4, 0.5), InvalidArgument);
  EXPECT_THROW(lobes_from_constraint(0.1, 0.1, kInf, 0.5), InvalidArgument);
}

// eq. (18) from the three directions, written out independently of ShadingGeometry.
double attenuation_by_hand(const Eigen::Vector3d& N, const Eigen::Vector3d& L_in, const Eigen::Vector3d& V_in) {
  const Eigen::Vector3d L = L_in.normalized(), V = V_in.normalized(), H = (L + V).normalized();
  const double nh = N.dot(H), nv = N.dot(V), nl = N.dot(L), vh = V.dot(H);
  return std::min({1.0, 2.0 * nh * nv / vh, 2.0 * nh * nl / vh});
}

TEST(MicrofacetAttenuation, ChosenGeometries) {
  // Mirror configuration at 60°: H = N, both terms 2·1·cos 60°/cos 60° = 2, so G = 1.
  EXPECT_DOUBLE_EQ(geometric_attenuation(ShadingGeometry::from_directions(kNormal, in_plane(60, 1), in_plane(60, -1))), 1.0);
  // Light at 80°, view along N: H at 40°, N·H = V·H = cos 40°, so G = 2 cos 80° (shadowing).
  EXPECT_NEAR(geometric_attenuation(ShadingGeometry::from_directions(kNormal, in_plane(80, 1), in_plane(0, 1))),
              2.0 * std::cos(deg(80.0)), 1e-15);
  // View at 80°, light along N: the same by symmetry (masking).
  EXPECT_NEAR(geometric_attenuation(ShadingGeometry::from_directions(kNormal, in_plane(0, 1), in_plane(80, -1))),
              2.0 * std::cos(deg(80.0)), 1e-15);
  // Light at 70°, view at 85°, opposite sides: H at 7.5°, V·H = cos 77.5°;
  // masking 2 cos 7.5° cos 85°/cos 77.5°.
  EXPECT_NEAR(geometric_attenuation(ShadingGeometry::from_directions(kNormal, in_plane(70, 1), in_plane(85, -1))),
              2.0 * std::cos(deg(7.5)) * std::cos(deg(85.0)) / std::cos(deg(77.5)), 1e-14);
  // Out of the plane, against the vectors directly.
  const Eigen::Vector3d N = Eigen::Vector3d(0.1, -0.2, 1.0).normalized();
  for (const auto& [L, V] : std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>{
           {{0.3, 0.4, 0.2}, {-0.7, 0.1, 0.15}}, {{0.9, 0.0, 0.1}, {-0.2, 0.6, 0.3}}, {{0.0, 0.1, 1.0}, {0.5, -0.5, 0.7}}}) {
    const double expected = attenuation_by_hand(N, L, V);
    EXPECT_NEAR(geometric_attenuation(ShadingGeometry::from_directions(N, L, V)), expected, 1e-14);
  }
}

TEST(MicrofacetAttenuation, HalfViewGoingToZero) {
  // L and V both grazing from opposite sides: H = N, V·H = N·V = N·L -> 0, the ratios stay 2.
  for (const double eps : {1e-3, 1e-6, 1e-10}) {
    const auto g = ShadingGeometry::from_directions(kNormal, {1.0, 0.0, eps}, {-1.0, 0.0, eps});
    ASSERT_TRUE(g.has_half_vector) << eps;
    EXPECT_LT(g.cos_half_view, 2 * eps);
    EXPECT_DOUBLE_EQ(geometric_attenuation(g), 1.0) << eps;
  }
  // V turning to −L with L lit: V is below the surface, N·V = 0, so G = 0 (the other path).
  for (const double eps : {1e-3, 1e-6, 1e-10}) {
    const auto g = ShadingGeometry::from_directions(kNormal, {1.0, 0.0, eps}, {-1.0, 0.0, -eps / 2});
    ASSERT_TRUE(g.lit);
    ASSERT_TRUE(g.has_half_vector) << eps;
    EXPECT_DOUBLE_EQ(geometric_attenuation(g), 0.0) << eps;
  }
  // L = −V: no half vector, G = 0.
  EXPECT_DOUBLE_EQ(geometric_attenuation(ShadingGeometry::from_directions(kNormal, {1.0, 0.0, 0.5}, {-1.0, 0.0, -0.5})), 0.0);
  // Geometries built by hand with V·H = 0 exactly.
  ShadingGeometry g;
  g.lit = g.has_half_vector = true;
  g.cos_alpha = 0.5, g.cos_view = 0.2, g.cos_theta = 0.3, g.cos_half_view = 0.0;
  EXPECT_DOUBLE_EQ(geometric_attenuation(g), 1.0);  // 2(N·H)(N·V)/0 = +∞
  g.cos_view = 0.0;
  EXPECT_DOUBLE_EQ(geometric_attenuation(g), 0.0);  // 0/0 taken as the lit limit, 0
  g.cos_view = 0.2, g.cos_alpha = 0.0;
  EXPECT_DOUBLE_EQ(geometric_attenuation(g), 0.0);
}

// G/(N·V), the factor of eq. (10), and G of eq. (18) are one function: G = (N·V) · G/(N·V),
// with one set of degenerate cases.
TEST(MicrofacetAttenuation, OverCosViewAndGAgree) {
  // Light at 80°, view along N (N·V = 1): G/(N·V) = G = 2 cos 80°.
  const auto shadowed = ShadingGeometry::from_directions(kNormal, in_plane(80, 1), in_plane(0, 1));
  EXPECT_NEAR(attenuation_over_cos_view(shadowed), 2.0 * std::cos(deg(80.0)), 1e-15);
  // Light and view at 70° and 85°: G/(N·V) = 2 cos 7.5°/cos 77.5° (masking divided by N·V).
  const auto masked = ShadingGeometry::from_directions(kNormal, in_plane(70, 1), in_plane(85, -1));
  EXPECT_NEAR(attenuation_over_cos_view(masked), 2.0 * std::cos(deg(7.5)) / std::cos(deg(77.5)), 1e-13);
  // Grazing view, N·V = 0: G = 0, and G/(N·V) its limit 2(N·H)/(V·H), finite.
  const auto grazing = ShadingGeometry::from_directions(kNormal, in_plane(30, 1), {-1.0, 0.0, 0.0});
  ASSERT_EQ(grazing.cos_view, 0.0);
  EXPECT_EQ(geometric_attenuation(grazing), 0.0);
  EXPECT_NEAR(attenuation_over_cos_view(grazing), 2.0 * grazing.cos_alpha / grazing.cos_half_view, 1e-15);
  // Hand-built V·H = 0: the ratios are +∞, G = 1 and G/(N·V) = 1/(N·V); with N·V = 0 also, 0.
  ShadingGeometry g;
  g.lit = g.has_half_vector = true;
  g.cos_alpha = 0.5, g.cos_view = 0.25, g.cos_theta = 0.3, g.cos_half_view = 0.0;
  EXPECT_EQ(attenuation_over_cos_view(g), 4.0);
  EXPECT_EQ(geometric_attenuation(g), 1.0);
  g.cos_view = 0.0;
  EXPECT_EQ(attenuation_over_cos_view(g), 0.0);
  EXPECT_EQ(geometric_attenuation(g), 0.0);
  // N·H = 0 (H at the horizon), even with V·H denormal: 0, not NaN.
  g.cos_view = 0.25, g.cos_alpha = 0.0, g.cos_half_view = 5e-324;
  EXPECT_EQ(attenuation_over_cos_view(g), 0.0);
  // Not lit, no half vector: 0.
  EXPECT_EQ(attenuation_over_cos_view(ShadingGeometry{}), 0.0);
  EXPECT_EQ(attenuation_over_cos_view(ShadingGeometry::from_directions(kNormal, {1.0, 0.0, 0.5}, {-1.0, 0.0, -0.5})), 0.0);
  // Random directions: G = min(1, (N·V) G/(N·V)) by definition, and G/(N·V) = G/(N·V) by hand
  // wherever N·V is not small.
  std::mt19937_64 random(20240612);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d L(normal(random), normal(random), normal(random));
    const Eigen::Vector3d V(normal(random), normal(random), normal(random));
    const auto geometry = ShadingGeometry::from_directions(kNormal, L, V);
    const double over = attenuation_over_cos_view(geometry);
    ASSERT_TRUE(std::isfinite(over));
    ASSERT_GE(over, 0.0);
    if (geometry.lit && geometry.has_half_vector && geometry.cos_view > 1e-3) {
      EXPECT_NEAR(over, std::max(0.0, attenuation_by_hand(kNormal, L, V)) / geometry.cos_view, 1e-12 * std::max(1.0, over));
    }
  }
}

TEST(MicrofacetAttenuation, DegenerateGeometries) {
  // Not lit: 0.
  EXPECT_DOUBLE_EQ(geometric_attenuation(ShadingGeometry::from_directions(kNormal, in_plane(100, 1), in_plane(0, 1))), 0.0);
  EXPECT_DOUBLE_EQ(geometric_attenuation(ShadingGeometry{}), 0.0);
  // Grazing view or light: 0.
  EXPECT_DOUBLE_EQ(geometric_attenuation(ShadingGeometry::from_directions(kNormal, in_plane(30, 1), {-1.0, 0.0, 0.0})), 0.0);
  EXPECT_DOUBLE_EQ(geometric_attenuation(ShadingGeometry::from_directions(kNormal, {1.0, 0.0, 0.0}, in_plane(30, -1))), 0.0);
  // Raw fields outside [0, 1] or NaN are clamped.
  ShadingGeometry g;
  g.lit = g.has_half_vector = true;
  g.cos_alpha = 1.0 + 1e-15, g.cos_view = kNaN, g.cos_theta = 0.5, g.cos_half_view = 0.5;
  EXPECT_DOUBLE_EQ(geometric_attenuation(g), 0.0);
  g.cos_view = 2.0, g.cos_half_view = -1e-17;
  EXPECT_DOUBLE_EQ(geometric_attenuation(g), 1.0);
  g.cos_half_view = kNaN;
  EXPECT_DOUBLE_EQ(geometric_attenuation(g), 1.0);
  // Random directions: always in [0, 1], and equal to the hand formula where it is defined.
  std::mt19937_64 random(20240611);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d L(normal(random), normal(random), normal(random));
    const Eigen::Vector3d V(normal(random), normal(random), normal(random));
    const auto geometry = ShadingGeometry::from_directions(kNormal, L, V);
    const double G = geometric_attenuation(geometry);
    ASSERT_TRUE(std::isfinite(G));
    ASSERT_GE(G, 0.0);
    ASSERT_LE(G, 1.0);
    if (geometry.lit && geometry.has_half_vector && kNormal.dot(V) > 0.0) {
      EXPECT_NEAR(G, std::max(0.0, attenuation_by_hand(kNormal, L, V)), 1e-12);
    }
  }
}

}  // namespace
}  // namespace specshade
