// Fresnel reflectance: the exact conductor formula against independently computed reference
// values, eq. (19) and its inverse, Schlick, the model switch, and every degenerate limit;
// then the measured metal indices by name and their normal-incidence reflectance against the
// values tabulated in the data README (n and k interpolated linearly there).
#include "numeric_constants.hpp"
#include "shading/models/fresnel.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "reference_tables.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "shading/models/metal_ior.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

using test_support::kInf;
using test_support::kNaN;
using test_support::kPi;

const std::vector<FresnelModel> kModels = {FresnelModel::NormalIncidence, FresnelModel::CookTorranceFromR,
                                           FresnelModel::ExactConductor, FresnelModel::Schlick};

double cos_deg(double degrees) { return std::cos(degrees * kPi / 180.0); }

struct ConductorRow {
  std::string material;
  double n = 0, k = 0, theta_deg = 0, Rs = 0, Rp = 0, R = 0;
};

// tests/reference/fresnel_conductor.csv: material,n,k,theta_deg,Rs,Rp,R_unpolarised.
std::vector<ConductorRow> read_conductor_reference() {
  std::vector<ConductorRow> rows;
  for (const auto& row : test_support::read_reference("fresnel_conductor.csv")) {
    EXPECT_EQ(row.values.size(), 6u) << row.name;
    if (row.values.size() != 6) continue;
    const auto& v = row.values;
    rows.push_back({row.name, v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  return rows;
}

// The dielectric Fresnel equations written out with Snell's law in real arithmetic (n >= 1).
PolarisedReflectance dielectric_snell(double theta_rad, double n) {
  const double ci = std::cos(theta_rad), si = std::sin(theta_rad);
  const double st = si / n, ct = std::sqrt(1.0 - st * st);
  const double rs = (ci - n * ct) / (ci + n * ct), rp = (n * ci - ct) / (n * ci + ct);
  return {rs * rs, rp * rp};
}

TEST(FresnelConductor, MatchesEveryReferenceRow) {
  const std::vector<ConductorRow> rows = read_conductor_reference();
  ASSERT_EQ(rows.size(), 16u);
  double max_error = 0.0;
  for (const ConductorRow& r : rows) {
    const double c = cos_deg(r.theta_deg);
    const PolarisedReflectance R = fresnel_conductor_polarised(c, r.n, r.k);
    EXPECT_NEAR(R.Rs, r.Rs, 1e-9) << r.material << " " << r.theta_deg;
    EXPECT_NEAR(R.Rp, r.Rp, 1e-9) << r.material << " " << r.theta_deg;
    EXPECT_NEAR(R.unpolarised(), r.R, 1e-9) << r.material << " " << r.theta_deg;
    EXPECT_NEAR(fresnel_conductor(c, r.n, r.k), r.R, 1e-9) << r.material << " " << r.theta_deg;
    EXPECT_NEAR(fresnel_conductor_s(c, r.n, r.k), r.Rs, 1e-9) << r.material << " " << r.theta_deg;
    EXPECT_NEAR(fresnel_conductor_p(c, r.n, r.k), r.Rp, 1e-9) << r.material << " " << r.theta_deg;
    EXPECT_DOUBLE_EQ(fresnel(FresnelModel::ExactConductor, c, r.n, r.k), fresnel_conductor(c, r.n, r.k));
    max_error = std::max({max_error, std::abs(R.Rs - r.Rs), std::abs(R.Rp - r.Rp), std::abs(R.unpolarised() - r.R)});
  }
  RecordProperty("max_abs_error", std::to_string(max_error));
  std::cout << "fresnel_conductor.csv: max |error| = " << max_error << "\n";
}

TEST(FresnelConductor, WithoutAbsorptionIsTheDielectricFresnel) {
  for (const double n : {1.2, 1.5, 2.4, 4.0}) {
    for (double theta = 0.0; theta < 90.0; theta += 7.5) {
      const double t = theta * kPi / 180.0;
      const PolarisedReflectance expected = dielectric_snell(t, n);
      const PolarisedReflectance R = fresnel_conductor_polarised(std::cos(t), n, 0.0);
      EXPECT_NEAR(R.Rs, expected.Rs, 1e-14) << n << " " << theta;
      EXPECT_NEAR(R.Rp, expected.Rp, 1e-14) << n << " " << theta;
      // eq. (19) is the unpolarised dielectric Fresnel reflectance (Cook & Torrance 1982).
      EXPECT_NEAR(fresnel_dielectric_cook_torrance(std::cos(t), n), expected.unpolarised(), 1e-14) << n << " " << theta;
      EXPECT_NEAR(fresnel_conductor(std::cos(t), n, 0.0), fresnel_dielectric_cook_torrance(std::cos(t), n), 1e-14);
    }
  }
}

TEST(FresnelConductor, InternalReflectionBeyondTheCriticalAngle) {
  const double n = 1.0 / 1.5;  // glass to air, seen from the glass
  const double critical = std::asin(n);
  EXPECT_DOUBLE_EQ(fresnel_conductor(std::cos(critical + 0.01), n, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(fresnel_dielectric_cook_torrance(std::cos(critical + 0.01), n), 1.0);
  EXPECT_LT(fresnel_conductor(std::cos(critical - 0.1), n, 0.0), 1.0);
  EXPECT_NEAR(fresnel_conductor(std::cos(critical - 0.1), n, 0.0),
              fresnel_dielectric_cook_torrance(std::cos(critical - 0.1), n), 1e-14);
  EXPECT_NEAR(fresnel_conductor(1.0, n, 0.0), 0.04, 1e-15);  // ((1/1.5 − 1)/(1/1.5 + 1))² = 0.2² = 0.04
}

TEST(FresnelConductor, SPolarisedRisesMonotonicallyToOne) {
  for (const double k : {0.0, 0.5, 3.41}) {
    double previous = fresnel_conductor_s(1.0, 0.27, k);
    for (double theta = 1.0; theta <= 90.0; theta += 1.0) {
      const double Rs = fresnel_conductor_s(cos_deg(theta), 0.27, k);
      EXPECT_GE(Rs, previous - 1e-15) << k << " " << theta;  // k = 0, n < 1: total reflection, 1 to rounding
      previous = Rs;
    }
    EXPECT_DOUBLE_EQ(fresnel_conductor_polarised(0.0, 0.27, k).Rs, 1.0);
    EXPECT_DOUBLE_EQ(fresnel_conductor_polarised(0.0, 0.27, k).Rp, 1.0);
  }
}

TEST(FresnelConductor, PPolarisedHasItsMinimumNearThePseudoBrewsterAngle) {
  // For n = 0.27, k = 3.41 (copper near 600 nm) the reference table dips to Rp = 0.85 at 75°.
  const double at_75 = fresnel_conductor_p(cos_deg(75.0), 0.27, 3.41);
  EXPECT_LT(at_75, fresnel_conductor_p(1.0, 0.27, 3.41));
  EXPECT_LT(at_75, fresnel_conductor_p(cos_deg(89.0), 0.27, 3.41));
  // Dielectric: Rp = 0 at Brewster's angle tan θB = n.
  EXPECT_NEAR(fresnel_conductor_p(std::cos(std::atan(1.5)), 1.5, 0.0), 0.0, 1e-15);
}

TEST(FresnelNormalIncidence, FormulaAndMonotonicInK) {
  // ((n − 1)² + k²)/((n + 1)² + k²) written out: gold near 600 nm, n = 0.2, k = 3.1.
  EXPECT_NEAR(normal_incidence_reflectance(0.2, 3.1), (0.64 + 9.61) / (1.44 + 9.61), 1e-15);
  EXPECT_NEAR(normal_incidence_reflectance(1.5, 0.0), 0.04, 1e-15);
  EXPECT_DOUBLE_EQ(normal_incidence_reflectance(1.0, 0.0), 0.0);
  double previous = normal_incidence_reflectance(0.5, 0.0);
  for (double k = 0.25; k <= 10.0; k += 0.25) {
    const double R = normal_incidence_reflectance(0.5, k);
    EXPECT_GT(R, previous) << k;
    previous = R;
  }
}

TEST(FresnelModels, NormalIncidenceGivesR0ForEveryModel) {
  for (const auto& [n, k] : std::vector<std::pair<double, double>>{{0.27, 3.41}, {0.2, 3.1}, {1.5, 0.0}, {0.05, 4.0},
                                                                   {2.9, 3.1}, {1.0, 0.0}, {1.0, 1e-3}}) {
    const double R0 = normal_incidence_reflectance(n, k);
    for (const FresnelModel model : kModels) EXPECT_NEAR(fresnel(model, 1.0, n, k), R0, 1e-13) << to_string(model) << " " << n << " " << k;
    EXPECT_NEAR(fresnel_conductor(1.0, n, k), R0, 1e-14);
  }
}

TEST(FresnelModels, GrazingIncidenceGivesOne) {
  for (const auto& [n, k] : std::vector<std::pair<double, double>>{{0.27, 3.41}, {0.2, 3.1}, {1.5, 0.0}, {0.05, 4.0}}) {
    EXPECT_DOUBLE_EQ(fresnel(FresnelModel::ExactConductor, 0.0, n, k), 1.0);
    EXPECT_DOUBLE_EQ(fresnel(FresnelModel::CookTorranceFromR, 0.0, n, k), 1.0);
    EXPECT_DOUBLE_EQ(fresnel(FresnelModel::Schlick, 0.0, n, k), 1.0);
    EXPECT_DOUBLE_EQ(fresnel(FresnelModel::NormalIncidence, 0.0, n, k), normal_incidence_reflectance(n, k));
    // ... and is approached continuously.
    EXPECT_NEAR(fresnel(FresnelModel::ExactConductor, 1e-12, n, k), 1.0, 1e-9);
    EXPECT_NEAR(fresnel(FresnelModel::CookTorranceFromR, 1e-12, n, k), 1.0, 1e-9);
  }
}

TEST(FresnelModels, NoInterfaceReflectsNothing) {
  // n = 1, k = 0: 0 at normal incidence, finite (defined as 0, no interface) at grazing.
  for (const FresnelModel model : kModels) {
    EXPECT_DOUBLE_EQ(fresnel(model, 1.0, 1.0, 0.0), 0.0) << to_string(model);
    const double grazing = fresnel(model, 0.0, 1.0, 0.0);
    EXPECT_TRUE(std::isfinite(grazing)) << to_string(model);
    EXPECT_GE(grazing, 0.0);
    EXPECT_LE(grazing, 1.0);
  }
  EXPECT_DOUBLE_EQ(fresnel_conductor(0.0, 1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(fresnel_dielectric_cook_torrance(0.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(fresnel_schlick(0.0, 0.0), 1.0);  // Schlick knows no index
  // Close to n = 1 the reflectance is small except right at grazing.
  EXPECT_LT(fresnel_conductor(0.5, 1.0 + 1e-6, 0.0), 1e-10);
  EXPECT_LT(fresnel_conductor(0.5, 1.0, 1e-6), 1e-10);
}

TEST(FresnelModels, ParseAndToStringRoundTrip) {
  for (const FresnelModel model : kModels) EXPECT_EQ(parse_fresnel_model(to_string(model)), model);
  EXPECT_EQ(parse_fresnel_model("normal-incidence"), FresnelModel::NormalIncidence);
  EXPECT_EQ(parse_fresnel_model("eq19"), FresnelModel::CookTorranceFromR);
  EXPECT_EQ(parse_fresnel_model("conductor"), FresnelModel::ExactConductor);
  EXPECT_EQ(parse_fresnel_model("schlick"), FresnelModel::Schlick);
  EXPECT_EQ(parse_fresnel_model("Schlick"), FresnelModel::Schlick);  // names are read in any case
  try {
    parse_fresnel_model("fresnel");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("normal-incidence, eq19, conductor or schlick"), std::string::npos);
  }
}

TEST(FresnelModels, EachModelEvaluatesItsFormula) {
  const double n = 0.27, k = 3.41, c = cos_deg(60.0);
  const double R0 = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
  EXPECT_NEAR(fresnel(FresnelModel::NormalIncidence, c, n, k), R0, 1e-15);
  EXPECT_NEAR(fresnel(FresnelModel::Schlick, c, n, k), R0 + (1 - R0) * std::pow(0.5, 5), 1e-15);
  const double n_real = (1 + std::sqrt(R0)) / (1 - std::sqrt(R0));
  EXPECT_NEAR(fresnel(FresnelModel::CookTorranceFromR, c, n, k), fresnel_dielectric_cook_torrance(c, n_real), 1e-12);
  EXPECT_NEAR(fresnel(FresnelModel::ExactConductor, c, n, k), 0.910906492230, 1e-9);  // reference row at 60°
}

// The switch on (R0, n, k): R0 is read as given by the R0 models, n + ik by the conductor only.
TEST(FresnelModels, SwitchReadsR0OrTheIndex) {
  const double n = 0.27, k = 3.41, c = cos_deg(60.0), R0 = 0.5;  // R0 deliberately not that of n + ik
  EXPECT_EQ(fresnel(FresnelModel::NormalIncidence, c, R0, n, k), R0);
  EXPECT_EQ(fresnel(FresnelModel::Schlick, c, R0, n, k), fresnel_schlick(c, R0));
  EXPECT_EQ(fresnel(FresnelModel::CookTorranceFromR, c, R0, n, k),
            fresnel_dielectric_cook_torrance(c, index_from_normal_reflectance(R0)));
  EXPECT_EQ(fresnel(FresnelModel::ExactConductor, c, R0, n, k), fresnel_conductor(c, n, k));
  EXPECT_EQ(fresnel(FresnelModel::ExactConductor, c, 0.9, n, k), fresnel(FresnelModel::ExactConductor, c, R0, n, k));
  EXPECT_TRUE(reads_complex_index(FresnelModel::ExactConductor));
  for (const FresnelModel model : {FresnelModel::NormalIncidence, FresnelModel::CookTorranceFromR, FresnelModel::Schlick})
    EXPECT_FALSE(reads_complex_index(model)) << to_string(model);
}

// Over a spectrum the models are the scalar switch sample by sample (pbrt-v4's FrComplex over
// a SampledSpectrum); the R0 models need no n, k.
TEST(FresnelModels, OverWavelengthsIsTheSwitchPerSample) {
  const Eigen::VectorXd n{{0.27, 1.1, 0.05, 2.5}}, k{{3.41, 2.0, 4.0, 0.0}};
  Eigen::VectorXd R0(n.size());
  for (Eigen::Index i = 0; i < n.size(); ++i) R0(i) = normal_incidence_reflectance(n(i), k(i));
  for (const double c : {0.0, 0.2, cos_deg(60.0), 1.0}) {
    for (const FresnelModel model : kModels) {
      const Eigen::VectorXd F = fresnel(model, c, R0, n, k);
      ASSERT_EQ(F.size(), n.size());
      for (Eigen::Index i = 0; i < n.size(); ++i)
        EXPECT_EQ(F(i), fresnel(model, c, n(i), k(i))) << to_string(model) << " c=" << c << " i=" << i;
    }
  }
  const Eigen::VectorXd none;
  EXPECT_EQ(fresnel(FresnelModel::Schlick, 0.5, R0, none, none), fresnel(FresnelModel::Schlick, 0.5, R0, n, k));
  EXPECT_EQ(fresnel(FresnelModel::NormalIncidence, 0.5, R0, none, none), R0);
  EXPECT_THROW(fresnel(FresnelModel::ExactConductor, 0.5, R0, none, none), InvalidArgument);
  EXPECT_THROW(fresnel(FresnelModel::ExactConductor, 0.5, R0, n, Eigen::VectorXd(k.head(3))), InvalidArgument);
}

TEST(FresnelCookTorrance, Eq19WrittenOut) {
  // c = 0.5, n = 1.5: g² = 2.25 + 0.25 − 1 = 1.5.
  const double c = 0.5, g = std::sqrt(1.5);
  const double expected = 0.5 * std::pow(g - c, 2) / std::pow(g + c, 2) *
                          (1 + std::pow(c * (g + c) - 1, 2) / std::pow(c * (g - c) + 1, 2));
  EXPECT_NEAR(fresnel_dielectric_cook_torrance(c, 1.5), expected, 1e-15);
  // Monotonic in θ for an external dielectric reflection of moderate n (for large n the
  // unpolarised reflectance dips before the Brewster angle), and in n at fixed θ <= 60°.
  for (const double n : {1.1, 1.5, 2.0, 3.0}) {
    double previous = fresnel_dielectric_cook_torrance(1.0, n);
    for (double theta = 1.0; theta <= 90.0; theta += 1.0) {
      const double F = fresnel_dielectric_cook_torrance(cos_deg(theta), n);
      EXPECT_GE(F, previous) << n << " " << theta;
      previous = F;
    }
  }
  for (const double theta : {0.0, 30.0, 60.0}) {
    double previous = fresnel_dielectric_cook_torrance(cos_deg(theta), 1.0);
    for (double n = 1.05; n < 50.0; n *= 1.3) {
      const double F = fresnel_dielectric_cook_torrance(cos_deg(theta), n);
      EXPECT_GT(F, previous) << n << " " << theta;
      previous = F;
    }
  }
}

TEST(FresnelCookTorrance, IndexFromReflectanceInvertsEq19AtNormalIncidence) {
  for (const double R : {0.0, 1e-12, 0.04, 0.25, 0.408, 0.5, 0.792, 0.91, 0.957, 0.98, 0.999, 1.0 - 1e-9, 1.0 - 1e-14}) {
    const double n = index_from_normal_reflectance(R);
    if (R <= 0.999) {
      EXPECT_NEAR(n, (1 + std::sqrt(R)) / (1 - std::sqrt(R)), 1e-12 * n) << R;  // the paper's form
    }
    EXPECT_NEAR(fresnel_dielectric_cook_torrance(1.0, n), R, 1e-15) << R;
  }
  EXPECT_DOUBLE_EQ(index_from_normal_reflectance(0.0), 1.0);
  EXPECT_DOUBLE_EQ(index_from_normal_reflectance(-0.5), 1.0);
  EXPECT_DOUBLE_EQ(index_from_normal_reflectance(kNaN), 1.0);
  // R -> 1: a documented large finite n, for which eq. (19) is 1 to rounding.
  EXPECT_DOUBLE_EQ(index_from_normal_reflectance(1.0), kMaxIndexFromReflectance);
  EXPECT_DOUBLE_EQ(index_from_normal_reflectance(2.0), kMaxIndexFromReflectance);
  EXPECT_DOUBLE_EQ(index_from_normal_reflectance(kInf), kMaxIndexFromReflectance);
  EXPECT_DOUBLE_EQ(index_from_normal_reflectance(std::nextafter(1.0, 0.0)), kMaxIndexFromReflectance);
  // (Its Brewster-like dip sits at cos θ ~ 1/n, about 3e-17.)
  for (const double c : {0.0, 0.1, 0.3, 0.7, 1.0}) EXPECT_NEAR(fresnel_dielectric_cook_torrance(c, kMaxIndexFromReflectance), 1.0, 1e-15);
  for (const double c : {1e-17, 1e-12, 1e-6}) {
    const double F = fresnel_dielectric_cook_torrance(c, kMaxIndexFromReflectance);
    EXPECT_TRUE(F > 0.5 && F <= 1.0) << c;
  }
  // n -> infinity: F -> 1 at every angle.
  for (const double c : {0.0, 0.5, 1.0}) {
    EXPECT_DOUBLE_EQ(fresnel_dielectric_cook_torrance(c, 1e200), 1.0);
    EXPECT_DOUBLE_EQ(fresnel_dielectric_cook_torrance(c, kInf), 1.0);
    EXPECT_DOUBLE_EQ(fresnel_conductor(c, kInf, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(fresnel_conductor(c, 0.5, kInf), 1.0);
    EXPECT_DOUBLE_EQ(normal_incidence_reflectance(kInf, kInf), 1.0);
  }
}

TEST(FresnelSchlick, FormulaLimitsAndMonotonic) {
  EXPECT_NEAR(fresnel_schlick(0.5, 0.04), 0.04 + 0.96 * 0.03125, 1e-15);
  EXPECT_DOUBLE_EQ(fresnel_schlick(1.0, 0.3), 0.3);
  EXPECT_DOUBLE_EQ(fresnel_schlick(0.0, 0.3), 1.0);
  EXPECT_DOUBLE_EQ(fresnel_schlick(0.5, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(fresnel_schlick(0.5, -1.0), fresnel_schlick(0.5, 0.0));
  EXPECT_DOUBLE_EQ(fresnel_schlick(0.5, 2.0), 1.0);
  double previous = fresnel_schlick(1.0, 0.9);
  for (double theta = 1.0; theta <= 90.0; theta += 1.0) {
    const double F = fresnel_schlick(cos_deg(theta), 0.9);
    EXPECT_GE(F, previous);
    previous = F;
  }
}

// Schlick on colours is the spectral Schlick term integrated: linear in R, so for weights w(λ)
// (here arbitrary r̄ḡb̄ · I values on four wavelengths) ∫ w F_schlick(R) = C_0 + (C_s − C_0)(1 − c)⁵.
TEST(FresnelSchlick, OnColoursIsTheIntegralOfTheSpectralTerm) {
  EXPECT_EQ(schlick_weight(1.0), 0.0);
  EXPECT_EQ(schlick_weight(0.0), 1.0);
  EXPECT_NEAR(schlick_weight(0.5), 0.03125, 1e-17);
  EXPECT_EQ(schlick_weight(kNaN), 1.0);
  EXPECT_EQ(schlick_weight(1.0 + 1e-15), 0.0);
  Eigen::Matrix<double, 3, 4> weights;
  weights << 0.1, 0.4, 0.3, 0.0, 0.0, 0.2, 0.6, 0.1, 0.5, 0.1, 0.0, 0.0;
  const Eigen::Vector4d R{0.95, 0.6, 0.3, 0.2};
  const Eigen::Vector3d object = weights * R, light = weights * Eigen::Vector4d::Ones();
  for (const double c : {0.0, 0.3, 0.7, 1.0}) {
    Eigen::Vector4d F;
    for (int i = 0; i < 4; ++i) F(i) = fresnel_schlick(c, R(i));
    EXPECT_TRUE(fresnel_schlick_colour(c, object, light).isApprox(weights * F, 1e-14)) << c;
  }
  const Eigen::Array3d C0{0.2, 0.3, 0.4}, Cs{1.0, 1.0, 1.0};
  EXPECT_TRUE((fresnel_schlick_colour(1.0, C0, Cs) == C0).all());
  EXPECT_TRUE((fresnel_schlick_colour(0.0, C0, Cs) == Cs).all());
}

TEST(FresnelLimits, CosinesOutsideTheUnitIntervalAreClamped) {
  for (const FresnelModel model : kModels) {
    EXPECT_DOUBLE_EQ(fresnel(model, 1.0 + 1e-15, 0.27, 3.41), fresnel(model, 1.0, 0.27, 3.41)) << to_string(model);
    EXPECT_DOUBLE_EQ(fresnel(model, -1e-17, 0.27, 3.41), fresnel(model, 0.0, 0.27, 3.41)) << to_string(model);
    EXPECT_DOUBLE_EQ(fresnel(model, kNaN, 0.27, 3.41), fresnel(model, 0.0, 0.27, 3.41)) << to_string(model);
  }
}

TEST(FresnelLimits, VanishingIndexIsAMirror) {
  for (const double c : {0.0, 0.5, 1.0}) {
    EXPECT_DOUBLE_EQ(fresnel_conductor(c, 0.0, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(fresnel_dielectric_cook_torrance(c, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(normal_incidence_reflectance(0.0, 0.0), 1.0);
    EXPECT_NEAR(fresnel_conductor(c, 1e-9, 0.0), 1.0, 1e-8);
  }
  // Negative n or k (spline overshoot) count as 0.
  EXPECT_DOUBLE_EQ(fresnel_conductor(0.5, -0.01, 3.0), fresnel_conductor(0.5, 0.0, 3.0));
  EXPECT_DOUBLE_EQ(normal_incidence_reflectance(0.5, -1.0), normal_incidence_reflectance(0.5, 0.0));
}

TEST(FresnelLimits, NaNIndexIsAnError) {
  EXPECT_THROW(fresnel_conductor(0.5, kNaN, 1.0), InvalidArgument);
  EXPECT_THROW(fresnel_conductor(0.5, 1.0, kNaN), InvalidArgument);
  EXPECT_THROW(normal_incidence_reflectance(kNaN, 0.0), InvalidArgument);
  EXPECT_THROW(fresnel_dielectric_cook_torrance(0.5, kNaN), InvalidArgument);
  for (const FresnelModel model : kModels) EXPECT_THROW(fresnel(model, 0.5, kNaN, 0.0), InvalidArgument);
}

TEST(FresnelLimits, NeverNaNOrInfOverAGrid) {
  const std::vector<double> cosines = {-kInf, -1.0, -1e-17, 0.0, 5e-324, 1e-300, 1e-17, 1e-8, 0.1, 0.5,
                                       0.999999, 1.0 - 1e-16, 1.0, 1.0 + 1e-15, 2.0, kInf, kNaN};
  const std::vector<double> ns = {-1.0, 0.0, 5e-324, 1e-300, 1e-101, 1e-99, 1e-8, 0.05, 0.27, 0.5, 0.999, 1.0,
                                  1.0 + 1e-15, 1.0000001, 1.5, 3.0, 1e8, 1e99, 1e101, 1e200, 1e308, kInf};
  const std::vector<double> ks = {-1.0, 0.0, 5e-324, 1e-300, 1e-8, 0.1, 3.41, 10.0, 1e8, 1e101, 1e200, 1e308, kInf};
  const auto check = [](double value, const std::string& what) {
    EXPECT_TRUE(std::isfinite(value)) << what;
    EXPECT_GE(value, 0.0) << what;
    EXPECT_LE(value, 1.0) << what;
  };
  for (const double c : cosines) {
    for (const double n : ns) {
      const std::string at = "c=" + std::to_string(c) + " n=" + std::to_string(n);
      check(fresnel_dielectric_cook_torrance(c, n), "eq19 " + at);
      check(fresnel_schlick(c, n), "schlick " + at);
      for (const double k : ks) {
        const std::string here = at + " k=" + std::to_string(k);
        const PolarisedReflectance R = fresnel_conductor_polarised(c, n, k);
        check(R.Rs, "Rs " + here);
        check(R.Rp, "Rp " + here);
        for (const FresnelModel model : kModels) check(fresnel(model, c, n, k), to_string(model) + " " + here);
      }
    }
  }
  for (const double R : {-kInf, -1.0, 0.0, 5e-324, 0.5, 1.0 - 1e-16, 1.0, 2.0, kInf, kNaN}) {
    const double n = index_from_normal_reflectance(R);
    EXPECT_TRUE(std::isfinite(n)) << R;
    EXPECT_GE(n, 1.0) << R;
  }
}

// ---- Metal indices (shading/models/metal_ior.hpp) ----

const std::vector<double> kTableWavelengths = {450.0, 550.0, 600.0, 650.0};

struct TableRow {
  std::string name;
  std::vector<double> R;  // at 450, 550, 600, 650 nm
};

// shared/data/README.md, "Metals (R at normal incidence, n and k linearly interpolated)".
const std::vector<TableRow> kTable = {
    {"Cu", {0.538, 0.624, 0.821, 0.935}},          {"mcpeak2015/Cu", {0.582, 0.675, 0.945, 0.973}},
    {"pbrt_v4/Cu", {0.553, 0.634, 0.853, 0.941}},  {"mitsuba3/Cu", {0.553, 0.634, 0.853, 0.941}},
    {"Au", {0.408, 0.792, 0.910, 0.957}},          {"Ag", {0.980, 0.983, 0.987, 0.990}},
    {"Al", {0.922, 0.916, 0.911, 0.904}},          {"Pt", {0.687, 0.732, 0.749, 0.761}},
    {"Cr", {0.555, 0.555, 0.551, 0.556}},          {"Fe", {0.496, 0.512, 0.523, 0.531}},
    {"Ti", {0.544, 0.582, 0.603, 0.616}},          {"Ni", {0.571, 0.644, 0.673, 0.701}},
    {"W", {0.469, 0.496, 0.509, 0.517}},
};

TEST(MetalIor, NamesCoverThePrimarySetAndTheAlternatives) {
  const std::vector<std::string> names = metal_names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const char* name : {"Au", "Ag", "Cu", "Al", "Cr", "Fe", "Ti", "Ni", "Co", "Pd", "V", "Pt", "W", "mcpeak2015/Au",
                           "mcpeak2015/Ag", "mcpeak2015/Cu", "mitsuba3/Cu", "mitsuba3/Cu_palik", "mitsuba3/Ni_palik",
                           "pbrt_v4/CuZn", "pbrt_v4/Al"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  EXPECT_EQ(names.size(), 29u);
}

TEST(MetalIor, ResolvesEveryNameToNAndK) {
  for (const std::string& name : metal_names()) {
    const MultiSpectralDistributions nk = metal_ior(name);
    ASSERT_EQ(nk.labels(), (std::vector<std::string>{"n", "k"})) << name;
    EXPECT_EQ(nk.name(), name);
    EXPECT_EQ(nk.interpolation(), Interpolation::CubicSpline) << name;  // the dataset metadata
    EXPECT_EQ(nk.extrapolation(), Extrapolation::Constant) << name;
    EXPECT_GT(nk.size(), 10u) << name;
    EXPECT_EQ(metal_ior(name, Interpolation::Linear).interpolation(), Interpolation::Linear);
  }
  // Johnson & Christy gold, first row of data/metals/Au.csv.
  const MultiSpectralDistributions au = metal_ior("Au");
  EXPECT_DOUBLE_EQ(au.wavelengths_nm().front(), 187.9);
  EXPECT_DOUBLE_EQ(au.values()(0, 0), 1.28);
  EXPECT_DOUBLE_EQ(au.values()(0, 1), 1.188);
}

TEST(MetalIor, UnknownNameListsTheValidOnes) {
  try {
    metal_ior("Unobtainium");
    FAIL();
  } catch (const InvalidArgument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Unobtainium"), std::string::npos);
    EXPECT_NE(what.find("Au"), std::string::npos);
    EXPECT_NE(what.find("pbrt_v4/CuZn"), std::string::npos);
  }
  EXPECT_THROW(metal_ior("metals/Au.csv"), InvalidArgument);
  EXPECT_THROW(metal_ior("au"), InvalidArgument);
  EXPECT_THROW(metal_ior(""), InvalidArgument);
}

TEST(MetalIor, NormalIncidenceReflectanceMatchesTheDataTable) {
  double max_error = 0.0;
  for (const TableRow& row : kTable) {
    const SpectralDistribution R = normal_incidence_reflectance(metal_ior(row.name, Interpolation::Linear), kTableWavelengths);
    ASSERT_EQ(R.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(R.values()[i], row.R[i], 5e-4) << row.name << " at " << kTableWavelengths[i] << " nm";
      max_error = std::max(max_error, std::abs(R.values()[i] - row.R[i]));
    }
  }
  std::cout << "metal R0 (linear n, k) vs data README table: max |error| = " << max_error << "\n";
  // The other rows and notes of the table.
  const std::vector<double> at_600 = {600.0};
  EXPECT_NEAR(normal_incidence_reflectance(metal_ior("mitsuba3/Cr", Interpolation::Linear), at_600).values()[0], 0.646, 5e-4);
  EXPECT_NEAR(normal_incidence_reflectance(metal_ior("mitsuba3/Ni_palik", Interpolation::Linear), at_600).values()[0], 0.639,
              5e-4);
  // n, k at 600 nm of the three copper sets.
  for (const auto& [name, n, k] : std::vector<std::tuple<std::string, double, double>>{
           {"Cu", 0.494, 2.962}, {"mcpeak2015/Cu", 0.153, 3.125}, {"pbrt_v4/Cu", 0.390, 2.943}}) {
    const MultiSpectralDistributions nk = metal_ior(name, Interpolation::Linear).resampled(at_600);
    EXPECT_NEAR(nk.values()(0, 0), n, 5e-4) << name;
    EXPECT_NEAR(nk.values()(0, 1), k, 5e-4) << name;
  }
}

TEST(MetalIor, SplineAndLinearAgreeWhereTheDataAreDense) {
  // McPeak's 10 nm data: the two interpolations of R0 agree closely; Johnson & Christy's
  // sparse copper edge (582.1, 616.8 nm) is where they differ most.
  std::vector<double> visible;
  for (double w = 400.0; w <= 700.0; w += 5.0) visible.push_back(w);
  for (const char* name : {"mcpeak2015/Au", "mcpeak2015/Cu", "mcpeak2015/Ag", "Al"}) {
    const SpectralDistribution spline = normal_incidence_reflectance(metal_ior(name), visible);
    const SpectralDistribution linear = normal_incidence_reflectance(metal_ior(name, Interpolation::Linear), visible);
    for (std::size_t i = 0; i < visible.size(); ++i) EXPECT_NEAR(spline.values()[i], linear.values()[i], 5e-3) << name << " " << visible[i];
  }
}

TEST(MetalIor, ReflectanceIsTheFormulaAtTheSamplePoints) {
  const MultiSpectralDistributions nk = metal_ior("Cu");
  const SpectralDistribution R = normal_incidence_reflectance(nk, nk.wavelengths_nm());
  ASSERT_EQ(R.size(), nk.size());
  EXPECT_EQ(R.wavelengths_nm(), nk.wavelengths_nm());
  for (std::size_t i = 0; i < nk.size(); ++i) {
    const double n = nk.values()(static_cast<Eigen::Index>(i), 0), k = nk.values()(static_cast<Eigen::Index>(i), 1);
    EXPECT_NEAR(R.values()[i], ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k), 1e-12) << nk.wavelengths_nm()[i];
  }
  EXPECT_EQ(R.interpolation(), Interpolation::CubicSpline);
}

// F(λ, 0) of assumption 3 is the exact conductor term at θ = 0 from the same splined n and k,
// at every integer wavelength (so at every node of a 1 nm or 5 nm grid): the error of the
// normal-incidence stand-in at 0° is rounding, not the 0.8 % (Au, 507 nm) that a spline of R0
// sampled at the data's wavelengths left.
TEST(MetalIor, MaterialReflectanceIsTheConductorTermAtNormalIncidence) {
  for (const char* name : {"Au", "Cu", "Ag", "Al", "mcpeak2015/Au"}) {
    const MultiSpectralDistributions nk = metal_ior(name);
    const SpectralDistribution R = normal_incidence_reflectance(nk);
    EXPECT_LE(R.wavelengths_nm().front(), 300.0) << name;
    EXPECT_GE(R.wavelengths_nm().back(), 830.0) << name;
    double worst = 0.0;
    for (double w = 360.0; w <= 830.0; w += 1.0) {
      const double n = nk.channel(0)(w), k = nk.channel(1)(w);
      worst = std::max(worst, std::abs(R(w) - fresnel_conductor(1.0, n, k)));
    }
    EXPECT_LE(worst, 1e-15) << name;
    // Between the nodes the spline of R0 stays within 5e-7 of R0 of the splined n, k
    // (measured: Ag 2.7e-7, Cu 1.4e-7).
    double between = 0.0;
    for (double w = 360.25; w <= 830.0; w += 0.5) {
      const double n = nk.channel(0)(w), k = nk.channel(1)(w);
      between = std::max(between, std::abs(R(w) - normal_incidence_reflectance(n, k)));
    }
    EXPECT_LE(between, 5e-7) << name;
  }
}

TEST(MetalIor, EveryMetalGivesAFiniteReflectanceOverTheVisible) {
  std::vector<double> wavelengths;
  for (double w = 360.0; w <= 830.0; w += 1.0) wavelengths.push_back(w);
  for (const std::string& name : metal_names()) {
    for (const Interpolation method : {Interpolation::CubicSpline, Interpolation::Linear}) {
      const SpectralDistribution R = normal_incidence_reflectance(metal_ior(name, method), wavelengths);
      for (std::size_t i = 0; i < R.size(); ++i) {
        ASSERT_TRUE(std::isfinite(R.values()[i])) << name << " " << wavelengths[i];
        ASSERT_GE(R.values()[i], 0.0) << name << " " << wavelengths[i];
        ASSERT_LE(R.values()[i], 1.0) << name << " " << wavelengths[i];
      }
    }
  }
}

TEST(MetalIor, InvalidWavelengthsOrColumnsAreErrors) {
  const MultiSpectralDistributions nk = metal_ior("Au");
  EXPECT_THROW(normal_incidence_reflectance(nk, std::vector<double>{}), InvalidArgument);
  EXPECT_THROW(normal_incidence_reflectance(nk, std::vector<double>{600.0, 500.0}), InvalidArgument);
  const MultiSpectralDistributions no_k({500.0, 600.0}, Eigen::MatrixXd::Ones(2, 1), {"n"}, "no k");
  EXPECT_THROW(normal_incidence_reflectance(no_k, std::vector<double>{550.0}), InvalidArgument);
}

}  // namespace
}  // namespace specshade
