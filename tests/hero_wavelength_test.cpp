// Hero-wavelength Monte Carlo (spectral/integration/hero_wavelength.hpp, spectral/pcg32.hpp): the PCG32
// reference sequence, the pdfs and their inverse CDFs, the random rule equal to the estimator,
// unbiasedness against 1 nm brute force within a confidence bound, and the 1 / √M error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cie1931_observer.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/integration/hero_wavelength.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/pcg32.hpp"
#include "spectral/integration/wavelength_rule.hpp"

namespace specshade {
namespace {

using test_support::kY;
using test_support::xyz;

// A smooth product spectrum on 380-780 nm: ColorChecker "orange" under D65, tabulated at 1 nm
// and looked up linearly (as colorchecker_methods does).
struct Product {
  std::vector<double> values;  // 380 ... 780 nm
  Product() {
    const auto patch = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions.channel("orange");
    const auto d65 = illuminant("D65");
    for (double w : SpectralShape{380, 780, 1}.wavelengths_nm()) values.push_back(patch(w) * d65(w) / 100.0);
  }
  double operator()(double wavelength_nm) const {
    const double x = wavelength_nm - 380.0;
    const std::size_t j = std::min(static_cast<std::size_t>(x), values.size() - 2);
    const double f = x - static_cast<double>(j);
    return values[j] + f * (values[j + 1] - values[j]);
  }
};

TEST(Pcg32, ReproducesTheReferenceSequence) {
  // pcg32-demo (pcg-c-basic), pcg32_srandom_r(42, 54).
  Pcg32 rng(42, 54);
  for (std::uint32_t expected : {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u, 0x83d2f293u, 0xbfa4784bu, 0xcbed606eu})
    EXPECT_EQ(rng(), expected);
  Pcg32 a(1, 0), b(1, 1);
  EXPECT_NE(a(), b());
  Pcg32 c(3);
  for (int i = 0; i < 1000; ++i) {
    const double u = c.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(HeroWavelength, PdfsIntegrateToOneAndInvertTheirCdf) {
  for (HeroPdf kind : {HeroPdf::Uniform, HeroPdf::Visible}) {
    const HeroWavelengthSampler sampler(xyz(), kY, 380, 780, kind);
    double integral = 0.0;
    const int n = 400000;
    for (int i = 0; i < n; ++i) integral += sampler.pdf(380.0 + (i + 0.5) * 400.0 / n) * 400.0 / n;  // midpoint
    EXPECT_NEAR(integral, 1.0, 1e-9);
    EXPECT_EQ(sampler.pdf(379.0), 0.0);
    EXPECT_EQ(sampler.pdf(781.0), 0.0);
    EXPECT_NEAR(sampler.sample(0.0).wavelength_nm, 380.0, 1e-9);
    EXPECT_NEAR(sampler.sample(1.0 - 1e-16).wavelength_nm, 780.0, 1e-6);
    // F(F⁻¹(u)) = u by the midpoint integral of the pdf, and the returned pdf is p(λ).
    for (double u : {0.1, 0.25, 0.5, 0.9}) {
      const WavelengthSample s = sampler.sample(u);
      EXPECT_NEAR(s.pdf, sampler.pdf(s.wavelength_nm), 1e-14);
      double F = 0.0;
      const int m = 100000;
      const double h = (s.wavelength_nm - 380.0) / m;
      for (int i = 0; i < m; ++i) F += sampler.pdf(380.0 + (i + 0.5) * h) * h;
      EXPECT_NEAR(F, u, 1e-9) << u;
    }
  }
  // The visible pdf peaks at 538 nm.
  const HeroWavelengthSampler visible(xyz(), kY, 380, 780, HeroPdf::Visible);
  EXPECT_GT(visible.pdf(538.0), visible.pdf(450.0));
  EXPECT_GT(visible.pdf(538.0), visible.pdf(650.0));
}

TEST(HeroWavelength, RuleEqualsTheEstimatorForTheSameDraws) {
  const Product S;
  for (HeroPdf kind : {HeroPdf::Uniform, HeroPdf::Visible}) {
    const HeroWavelengthSampler sampler(xyz(), kY, 380, 780, kind);
    for (std::size_t M : {1u, 4u, 16u}) {
      const TristimulusWeights rule = hero_wavelength_rule(sampler, 99, M);
      ASSERT_EQ(rule.wavelengths_nm.size(), 4 * M);
      EXPECT_TRUE(std::is_sorted(rule.wavelengths_nm.begin(), rule.wavelengths_nm.end()));
      std::vector<double> values;
      for (double w : rule.wavelengths_nm) values.push_back(S(w));
      Pcg32 rng(99);
      const Eigen::Vector3d estimate = sampler.estimate(rng, M, S);
      EXPECT_LE((integrate(rule, values) - estimate).norm(), 1e-13 * estimate.norm()) << M;
    }
  }
  // The 4 wavelengths of one uniform sample are rotated by a quarter of the range.
  const HeroWavelengthSampler uniform(xyz(), kY, 380, 780, HeroPdf::Uniform);
  const TristimulusWeights one = hero_wavelength_rule(uniform, 5, 1);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_NEAR(one.wavelengths_nm[i] - one.wavelengths_nm[i - 1], 100.0, 1e-9);
}

// Mean of N independent single-sample estimates against 1 nm brute force: within 4 standard
// errors plus the difference between the continuous integral and the 1 nm sum (< 1e-4 here).
TEST(HeroWavelength, IsUnbiasedAgainst1nmBruteForce) {
  const Product S;
  const Eigen::Vector3d reference = integrate(brute_force_rule(xyz(), kY, 380, 780, 1), S.values);
  const int N = 20000;
  for (HeroPdf kind : {HeroPdf::Uniform, HeroPdf::Visible}) {
    const HeroWavelengthSampler sampler(xyz(), kY, 380, 780, kind);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
    for (int seed = 0; seed < N; ++seed) {
      Pcg32 rng(static_cast<std::uint64_t>(seed), 17);
      const Eigen::Vector3d e = sampler.estimate(rng, 1, S);
      sum += e;
      sum2 += e.cwiseProduct(e);
    }
    const Eigen::Vector3d mean = sum / N;
    const Eigen::Vector3d standard_error = ((sum2 / N - mean.cwiseProduct(mean)) / (N - 1)).cwiseSqrt();
    for (int c = 0; c < 3; ++c)
      EXPECT_LE(std::abs(mean[c] - reference[c]), 4.0 * standard_error[c] + 1e-4 * reference[c]) << c;
    std::printf("[ measured ] hero %s, %d x 1 sample: mean - 1 nm = (%+.2e, %+.2e, %+.2e), standard error (%.1e, %.1e, %.1e)\n",
                kind == HeroPdf::Visible ? "visible" : "uniform", N, mean[0] - reference[0], mean[1] - reference[1],
                mean[2] - reference[2], standard_error[0], standard_error[1], standard_error[2]);
  }
  // E = 1 has expected luminance 1.
  const HeroWavelengthSampler sampler(xyz(), kY, 380, 780, HeroPdf::Visible);
  double Y = 0.0;
  for (int seed = 0; seed < 2000; ++seed) {
    Pcg32 rng(static_cast<std::uint64_t>(seed), 3);
    Y += sampler.estimate(rng, 1, [](double) { return 1.0; })[1];
  }
  EXPECT_NEAR(Y / 2000, 1.0, 0.02);
}

TEST(HeroWavelength, ErrorFallsAsOneOverRootM) {
  const Product S;
  const Eigen::Vector3d reference = integrate(brute_force_rule(xyz(), kY, 380, 780, 1), S.values);
  const HeroWavelengthSampler sampler(xyz(), kY, 380, 780, HeroPdf::Visible);
  std::vector<double> rms;
  for (std::size_t M : {1u, 4u, 16u, 64u}) {
    double sum2 = 0.0;
    const int N = 2000;
    for (int seed = 0; seed < N; ++seed) {
      Pcg32 rng(static_cast<std::uint64_t>(seed), M);
      sum2 += (sampler.estimate(rng, M, S) - reference).squaredNorm();
    }
    rms.push_back(std::sqrt(sum2 / N));
  }
  std::printf("[ measured ] hero visible, rms |dXYZ| for M = 1, 4, 16, 64: %.3e %.3e %.3e %.3e (ratios %.2f %.2f %.2f)\n",
              rms[0], rms[1], rms[2], rms[3], rms[0] / rms[1], rms[1] / rms[2], rms[2] / rms[3]);
  for (std::size_t i = 1; i < rms.size(); ++i) {
    EXPECT_GT(rms[i - 1] / rms[i], 1.7) << i;  // 2 expected: 4 x the samples
    EXPECT_LT(rms[i - 1] / rms[i], 2.3) << i;
  }
}

TEST(HeroWavelength, RejectsBadArguments) {
  EXPECT_THROW(HeroWavelengthSampler(xyz(), kY, 380, 780, HeroPdf::Visible, 0), InvalidArgument);
  EXPECT_THROW(HeroWavelengthSampler(xyz(), kY, 780, 380), InvalidArgument);
  EXPECT_THROW(HeroWavelengthSampler(xyz(), kY, 380.5, 780), InvalidArgument);
  const HeroWavelengthSampler sampler(xyz(), kY, 380, 780);
  EXPECT_THROW(hero_wavelength_rule(sampler, 1, 0), InvalidArgument);
}

}  // namespace
}  // namespace specshade
