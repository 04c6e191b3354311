// Point rules for tristimulus integration (spectral/integration/wavelength_rule.hpp,
// spectral/integration/gauss_quadrature.hpp): normalisation, agreement with TristimulusWeights and the
// spectral grid, ASTM E2022 / E308 consistency, and Gaussian quadrature's exactness for
// polynomials of degree <= 2k - 1 on the discrete 1 nm measure (and its failure at 2k).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "cie1931_observer.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/integration/gauss_quadrature.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/sample_colours.hpp"
#include "spectral/spectral_grid.hpp"
#include "spectral/tristimulus.hpp"
#include "spectral/integration/wavelength_rule.hpp"

namespace specshade {
namespace {

using test_support::kY;
using test_support::xyz;

// p(t) = Σ a_i t^i with t = (λ - 580) / 200, evaluated by Horner.
double polynomial(const std::vector<double>& a, double wavelength_nm) {
  const double t = (wavelength_nm - 580.0) / 200.0;
  double v = 0.0;
  for (auto it = a.rbegin(); it != a.rend(); ++it) v = v * t + *it;
  return v;
}

std::vector<double> values_at(const TristimulusWeights& rule, const std::vector<double>& a) {
  std::vector<double> v;
  for (double w : rule.wavelengths_nm) v.push_back(polynomial(a, w));
  return v;
}

TEST(GaussQuadrature, ExactForPolynomialsOfDegreeUpTo2kMinus1OnADiscreteMeasure) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x, w;
  for (int j = 0; j < 200; ++j) {
    x.push_back(-3.0 + 0.03 * j + 0.01 * u(rng));
    w.push_back(u(rng));
  }
  double mu0 = 0.0;
  for (double v : w) mu0 += v;
  for (std::size_t k : {1u, 2u, 5u, 10u, 20u}) {
    const QuadratureRule rule = gauss_quadrature_discrete(x, w, k);
    ASSERT_EQ(rule.nodes.size(), k);
    double sum = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      EXPECT_GT(rule.weights[i], 0.0);
      EXPECT_GE(rule.nodes[i], x.front());
      EXPECT_LE(rule.nodes[i], x.back());
      if (i > 0) {
        EXPECT_GT(rule.nodes[i], rule.nodes[i - 1]);
      }
      sum += rule.weights[i];
    }
    EXPECT_NEAR(sum, mu0, 1e-12 * mu0);
    // Monomials of the centred variable up to degree 2k - 1, and (x - x̂_1)² ... (x - x̂_k)² of degree 2k,
    // which the rule maps to 0 although its integral is positive.
    for (std::size_t d = 0; d < 2 * k; ++d) {
      double exact = 0.0, quadrature = 0.0, scale = 0.0;
      for (std::size_t j = 0; j < x.size(); ++j) {
        exact += w[j] * std::pow(x[j] / 3.0, static_cast<double>(d));
        scale += w[j] * std::abs(std::pow(x[j] / 3.0, static_cast<double>(d)));
      }
      for (std::size_t i = 0; i < k; ++i) quadrature += rule.weights[i] * std::pow(rule.nodes[i] / 3.0, static_cast<double>(d));
      EXPECT_NEAR(quadrature, exact, 1e-12 * scale) << "k " << k << " degree " << d;
    }
    double node_polynomial = 0.0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      double p = 1.0;
      for (double node : rule.nodes) p *= (x[j] - node) * (x[j] - node);
      node_polynomial += w[j] * p;
    }
    EXPECT_GT(node_polynomial, 0.0) << "k " << k;
  }
}

TEST(GaussQuadrature, RejectsBadMeasures) {
  const std::vector<double> x{1, 2, 3}, w{1, 0, 1};
  EXPECT_THROW(gauss_quadrature_discrete(x, w, 3), InvalidArgument);  // only 2 positive weights
  EXPECT_THROW(gauss_quadrature_discrete(x, w, 0), InvalidArgument);
  EXPECT_THROW(gauss_quadrature_discrete(std::vector<double>{1, 1, 2}, std::vector<double>{1, 1, 1}, 1), InvalidArgument);
  EXPECT_THROW(gauss_quadrature_discrete(x, std::vector<double>{1, -1, 1}, 1), InvalidArgument);
  EXPECT_NO_THROW(gauss_quadrature_discrete(x, w, 2));
}

TEST(WavelengthRule, BruteForceMatchesTristimulusWeightsAndTheSpectralGrid) {
  // x̄ȳz̄, emissive TristimulusWeights (E = 1 -> Y = 100) at 1, 5, 10 and 20 nm.
  for (double interval : {1.0, 5.0, 10.0, 20.0}) {
    const TristimulusWeights rule = brute_force_rule(xyz(), kY, 380, 780, interval);
    const TristimulusWeights tw =
        tristimulus_weights(Observer::CIE1931_2deg, nullptr, TristimulusMethod::Integration, {380, 780, interval});
    ASSERT_EQ(rule.wavelengths_nm, tw.shape.wavelengths_nm());
    EXPECT_LE((rule.matrix * 100.0 - tw.matrix).cwiseAbs().maxCoeff(), 1e-14 * tw.matrix.cwiseAbs().maxCoeff()) << interval;
    EXPECT_NEAR(kY * rule.matrix.rowwise().sum(), 1.0, 1e-14);
  }
  // CIE 1931 r̄ḡb̄ at 5 nm: the renderer's grid.
  const TristimulusWeights rgb = brute_force_rule(cmfs_CIE1931_RGB(), CIE1931_RGB_luminance(), 380, 780, 5);
  const SpectralGrid grid({380, 780, 5});
  EXPECT_LE((rgb.matrix - grid.to_CIE_RGB()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(rgb.name, "brute force 5 nm");
}

TEST(TristimulusWeights, NormaliseScalesTheWhiteToItsLuminance) {
  const TristimulusWeights raw = point_sampling_weights(xyz(), nullptr, {380, 780, 5}, "x̄ȳz̄ at 5 nm");
  EXPECT_EQ(raw.k, 1.0);
  EXPECT_EQ(raw.wavelengths_nm, (SpectralShape{380, 780, 5}.wavelengths_nm()));
  const double white = kY * raw.matrix.rowwise().sum();
  TristimulusWeights to_100 = raw, to_1 = raw;
  normalise(to_100, kY, 100.0);
  normalise(to_1, kY, 1.0);
  EXPECT_NEAR(kY * to_100.matrix.rowwise().sum(), 100.0, 1e-12);
  EXPECT_EQ(to_100.k, 100.0 / white);
  EXPECT_TRUE(to_1.matrix == raw.matrix / white);  // divided, not multiplied by 1 / white
  EXPECT_EQ(to_1.k, 1.0 / white);
  // A white without luminance has no normalisation.
  TristimulusWeights dark = raw;
  dark.matrix.setZero();
  EXPECT_THROW(normalise(dark, kY, 1.0), InvalidArgument);
}

TEST(TristimulusWeights, TheGridIsBruteForceAndSpansItsNodes) {
  // The renderer's uniform grid is the r̄ḡb̄ brute-force rule, to the bit.
  const TristimulusWeights rgb = brute_force_rule(cmfs_CIE1931_RGB(), CIE1931_RGB_luminance(), 380, 780, 5);
  EXPECT_TRUE(SpectralGrid({380, 780, 5}).to_CIE_RGB() == rgb.matrix);
  EXPECT_EQ(spanning_shape({400.0, 410.0, 430.0}), (SpectralShape{400, 430, 15}));
  EXPECT_EQ(spanning_shape({550.0}), (SpectralShape{550, 550, 1}));
  EXPECT_THROW(spanning_shape({}), InvalidArgument);
  // CMF rows at table wavelengths are the table's; outside the table (zero extrapolation) 0.
  const Eigen::MatrixXd c = cmfs_at(xyz(), std::vector<double>{300.0, 555.0});
  EXPECT_EQ(c.row(0), Eigen::RowVector3d::Zero());
  EXPECT_EQ(c.row(1), xyz().resampled(std::vector<double>{555.0}).values().row(0));
}

TEST(WavelengthRule, Cmfs1nmSelectsTheRowsOfA1nmTable) {
  const Eigen::MatrixXd selected = cmfs_1nm(xyz(), 380, 780);
  const Eigen::MatrixXd interpolated = xyz().resampled(SpectralShape{380, 780, 1}.wavelengths_nm()).values();
  ASSERT_EQ(selected.rows(), 401);
  EXPECT_LE((selected - interpolated).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(WavelengthRule, ASTME2022WithAnIlluminantIsE308At10nm) {
  const auto d65 = illuminant("D65");
  const TristimulusWeights e2022 = astm_e2022_rule(xyz(), kY, 380, 780, 10, &d65);
  const TristimulusWeights e308 = astm_e308_rule(xyz(), kY, d65, 380, 780, 10);
  ASSERT_EQ(e2022.wavelengths_nm, e308.wavelengths_nm);
  EXPECT_LE((e2022.matrix - e308.matrix).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(kY * e308.matrix.rowwise().sum(), 1.0, 1e-14);
  // E308 at 20 nm folds the 20 -> 10 nm interpolation; E2022's own 20 nm table is close but not equal.
  const TristimulusWeights e2022_20 = astm_e2022_rule(xyz(), kY, 380, 780, 20, &d65);
  const TristimulusWeights e308_20 = astm_e308_rule(xyz(), kY, d65, 380, 780, 20);
  const double difference = (e2022_20.matrix - e308_20.matrix).cwiseAbs().maxCoeff();
  std::printf("[ measured ] D65 20 nm weights: max |E2022 20 nm - E308 (20 -> 10 nm)| = %.2e (max weight %.2e)\n",
              difference, e308_20.matrix.maxCoeff());
  EXPECT_GT(difference, 1e-6);
  EXPECT_LT(difference, 0.05 * e308_20.matrix.maxCoeff());
  // E308 applied to the ColorChecker reproduces tristimulus_weights.
  const auto& patches = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  const Eigen::Matrix3Xd expected =
      msds_to_XYZ(patches, tristimulus_weights(Observer::CIE1931_2deg, &d65, TristimulusMethod::ASTME308, {380, 780, 10}));
  for (std::size_t p = 0; p < patches.channel_count(); ++p) {
    const Eigen::Vector3d XYZ = 100.0 * integrate(e308, patches.channel(p));
    EXPECT_LE((XYZ - expected.col(static_cast<Eigen::Index>(p))).cwiseAbs().maxCoeff(), 1e-12) << p;
  }
  // Without an illuminant: E = 1 has luminance 1.
  const TristimulusWeights e = astm_e2022_rule(xyz(), kY, 380, 780, 10);
  EXPECT_NEAR(kY * e.matrix.rowwise().sum(), 1.0, 1e-14);
  EXPECT_EQ(e.name, "ASTM E2022 10 nm");
}

// Σ_c (Gauss rule)(S) / Σ_c (Gauss rule)(1) against the same for 1 nm brute force: Gauss with
// w = x̄ + ȳ + z̄ is exact on the discrete 1 nm measure for polynomial S of degree <= 2k - 1.
TEST(WavelengthRule, GaussianQuadratureIsExactForPolynomialsUpToDegree2kMinus1) {
  const TristimulusWeights brute = brute_force_rule(xyz(), kY, 380, 780, 1);
  std::mt19937_64 rng(1988);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto channel_sum = [](const TristimulusWeights& rule, const std::vector<double>& values) {
    return integrate(rule, values).sum();
  };
  double worst = 0.0, smallest_miss = 1e300;
  for (std::size_t k : {3u, 4u, 6u, 8u, 12u, 16u}) {
    const TristimulusWeights gauss = gaussian_quadrature_rule(xyz(), kY, 380, 780, k);
    ASSERT_EQ(gauss.wavelengths_nm.size(), k);
    EXPECT_EQ(gauss.name, "Gauss k=" + std::to_string(k));
    EXPECT_NEAR(kY * gauss.matrix.rowwise().sum(), 1.0, 1e-14);
    for (double node : gauss.wavelengths_nm) {
      EXPECT_GT(node, 380.0);
      EXPECT_LT(node, 780.0);
    }
    const std::vector<double> one{1.0};
    const double gauss_one = channel_sum(gauss, values_at(gauss, one)), brute_one = channel_sum(brute, values_at(brute, one));
    for (std::size_t degree = 0; degree < 2 * k; ++degree) {
      std::vector<double> a(degree + 1);
      for (double& c : a) c = u(rng);
      a.back() = 1.0;
      const double g = channel_sum(gauss, values_at(gauss, a)) / gauss_one;
      const double b = channel_sum(brute, values_at(brute, a)) / brute_one;
      const double relative = std::abs(g - b) / std::max(std::abs(b), 1e-3);
      worst = std::max(worst, relative);
      EXPECT_LE(relative, 1e-10) << "k " << k << " degree " << degree;
    }
    // Degree 2k: Π (λ - λ_i)² vanishes at every node, so the rule gives 0 for a positive integral.
    auto node_polynomial_squared = [&gauss](const std::vector<double>& wavelengths_nm) {
      std::vector<double> values;
      for (double w : wavelengths_nm) {
        double p = 1.0;
        for (double node : gauss.wavelengths_nm) p *= (w - node) * (w - node) / (200.0 * 200.0);
        values.push_back(p);
      }
      return values;
    };
    const double b = channel_sum(brute, node_polynomial_squared(brute.wavelengths_nm)) / brute_one;
    EXPECT_GT(b, 0.0) << "k " << k;
    const std::vector<double> at_nodes = node_polynomial_squared(gauss.wavelengths_nm);
    const double g = channel_sum(gauss, at_nodes) / gauss_one;
    smallest_miss = std::min(smallest_miss, std::abs(g - b) / b);
    EXPECT_GT(std::abs(g - b) / b, 0.5) << "k " << k;
  }
  std::printf("[ measured ] Gauss k=3..16, degree <= 2k-1: worst relative error %.1e; degree 2k (node polynomial squared): smallest relative error %.2f\n", worst,
              smallest_miss);
}

// For r̄ḡb̄, c̄ / (|r̄| + |ḡ| + |b̄|) has kinks where the negative lobes cross zero, so the rule is
// not exact for any polynomial S and converges slowly; w = |ȳ| does better there.
TEST(WavelengthRule, GaussianQuadratureForCIERGBConvergesOnASmoothSpectrum) {
  const auto a = illuminant("A");
  const Eigen::RowVector3d l = CIE1931_RGB_luminance();
  const Eigen::Vector3d reference = integrate(brute_force_rule(cmfs_CIE1931_RGB(), l, 380, 780, 1), a);
  for (QuadratureWeight weight : {QuadratureWeight::SumOfAbsoluteChannels, QuadratureWeight::AbsoluteLuminance}) {
    std::vector<double> errors;
    for (std::size_t k : {3u, 8u, 16u, 24u}) {
      const TristimulusWeights gauss = gaussian_quadrature_rule(cmfs_CIE1931_RGB(), l, 380, 780, k, weight);
      EXPECT_NEAR(l * gauss.matrix.rowwise().sum(), 1.0, 1e-14);
      errors.push_back((integrate(gauss, a) - reference).norm() / reference.norm());
    }
    std::printf("[ measured ] Gauss r̄ḡb̄, illuminant A, w = %s: relative |dRGB| k = 3, 8, 16, 24: %.1e %.1e %.1e %.1e\n",
                weight == QuadratureWeight::SumOfAbsoluteChannels ? "sum |c̄|" : "|ȳ|", errors[0], errors[1], errors[2],
                errors[3]);
    EXPECT_LT(errors[2], 0.1 * errors[0]);
    EXPECT_LT(errors[3], 0.1 * errors[0]);
  }
}

TEST(WavelengthRule, RejectsBadArguments) {
  EXPECT_THROW(brute_force_rule(xyz(), kY, 380, 780, 7), InvalidArgument);
  EXPECT_THROW(brute_force_rule(xyz(), kY, 780, 380, 5), InvalidArgument);
  EXPECT_THROW(astm_e2022_rule(xyz(), kY, 380, 780, 1), InvalidArgument);
  EXPECT_THROW(astm_e2022_rule(xyz(), kY, 380, 780, 15), InvalidArgument);
  EXPECT_THROW(astm_e308_rule(xyz(), kY, illuminant("D65"), 380, 780, 7), InvalidArgument);
  EXPECT_THROW(gaussian_quadrature_rule(xyz(), kY, 380, 780, 0), InvalidArgument);
  EXPECT_THROW(gaussian_quadrature_rule(xyz(), kY, 380.5, 780, 4), InvalidArgument);
  const MultiSpectralDistributions two({400, 500, 600}, Eigen::MatrixXd::Ones(3, 2), {"a", "b"});
  EXPECT_THROW(brute_force_rule(two, kY, 400, 600, 100), InvalidArgument);
  // Outside the CMF tables the white has no luminance.
  EXPECT_THROW(brute_force_rule(cmfs_CIE1931_RGB(), CIE1931_RGB_luminance(), 900, 1000, 10), InvalidArgument);
  const TristimulusWeights rule = brute_force_rule(xyz(), kY, 380, 780, 10);
  EXPECT_THROW(integrate(rule, std::vector<double>(40, 1.0)), InvalidArgument);
}

}  // namespace
}  // namespace specshade
