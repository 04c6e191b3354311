// Robustness of the spectral integration (tristimulus.hpp, spectral_grid.hpp) on awkward
// spectra: a single 1 nm emission line (sampled at 1 and at 5 nm), negative values, irregular
// and very dense grids, sample ranges shorter than the observer (constant extrapolation =
// explicit extension = ASTM E308's end adjustment), and the accuracy of the summation against
// a compensated dot product.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "spectral/cmfs.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/interpolation.hpp"
#include "spectral/spectral_distribution.hpp"
#include "spectral/spectral_grid.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {
namespace {

constexpr Observer k2deg = Observer::CIE1931_2deg;

std::vector<double> zeros_on(const SpectralShape& shape) { return std::vector<double>(shape.size(), 0.0); }

Eigen::Index row_of(const SpectralShape& shape, double wavelength_nm) {
  return static_cast<Eigen::Index>(std::lround((wavelength_nm - shape.start_nm) / shape.interval_nm));
}

// Ogita, Rump & Oishi (2005) Dot2: the dot product as if in twice the working precision
// (TwoProduct by fma, TwoSum), rounded once at the end.
double dot2(const double* x, const double* y, std::size_t n) {
  double p = x[0] * y[0];
  double s = std::fma(x[0], y[0], -p);
  for (std::size_t i = 1; i < n; ++i) {
    const double h = x[i] * y[i];
    const double r = std::fma(x[i], y[i], -h);
    const double q_sum = p + h;
    const double z = q_sum - p;
    const double q = (p - (q_sum - z)) + (h - z);
    p = q_sum;
    s += q + r;
  }
  return p + s;
}

// A mercury line: 1 nm wide, 1e6 on a zero background. At 1 nm the integration gives
// exactly k · 1e6 · c̄(546) (the sum has one non-zero term; W = k c̄ Δλ with Δλ = 1).
TEST(IntegrationRobustness, OneNanometreLineAt1nmIsTheCMFTimesK) {
  const SpectralShape shape{360, 830, 1};
  auto values = zeros_on(shape);
  values[static_cast<std::size_t>(row_of(shape, 546))] = 1e6;
  const SpectralDistribution line(shape.wavelengths_nm(), values, "Hg 546 nm");
  const auto& cmfs = cmfs_XYZ(k2deg);
  ASSERT_EQ(cmfs.wavelengths_nm().front(), 360.0);
  const Eigen::Vector3d cbar = cmfs.values().row(546 - 360).transpose();
  for (const bool emissive : {true, false}) {
    const auto D65 = illuminant("D65");
    const auto weights = tristimulus_weights(k2deg, emissive ? nullptr : &D65, TristimulusMethod::Integration, shape);
    const Eigen::Vector3d XYZ = sd_to_XYZ(line, weights);
    const double S546 = emissive ? 1.0 : D65(546.0);
    for (int i = 0; i < 3; ++i) {
      // Exactly the one weight times 1e6 (all other products are 0 · w = 0) ...
      EXPECT_EQ(XYZ[i], weights.matrix(i, row_of(shape, 546)) * 1e6) << i;
      // ... which is k · S(546) · c̄(546) · 1e6 to the rounding of the product.
      EXPECT_NEAR(XYZ[i], weights.k * S546 * cbar[i] * 1e6, 4e-16 * std::abs(XYZ[i])) << i;
    }
    EXPECT_TRUE((msds_to_XYZ(MultiSpectralDistributions(shape.wavelengths_nm(),
                                                        Eigen::Map<const Eigen::VectorXd>(values.data(), 471), {"line"}),
                             weights)
                     .col(0)
                     .array() == XYZ.array())
                    .all());
  }
}

// The same line at 5 nm: the integration samples the spectrum at 545 and 550 nm, where it is
// 0, so a line between the 5 nm wavelengths is missed entirely (XYZ = 0); a line that falls on
// one (545 nm) is counted as 5 nm wide, i.e. 5 times its energy. Sampling is point sampling,
// not band averaging: line spectra must be given at 1 nm (or as band powers, CIE 015 §7.2).
TEST(IntegrationRobustness, OneNanometreLineAt5nmIsMissedOrCountedFiveTimes) {
  const SpectralShape one{360, 830, 1}, five{360, 830, 5};
  const auto W1 = tristimulus_weights(k2deg, nullptr, TristimulusMethod::Integration, one);
  const auto W5 = tristimulus_weights(k2deg, nullptr, TristimulusMethod::Integration, five);
  for (const auto interpolation : {Interpolation::Auto, Interpolation::Linear, Interpolation::CubicSpline}) {
    auto values = zeros_on(one);
    values[static_cast<std::size_t>(row_of(one, 546))] = 1e6;
    const SpectralDistribution at546(one.wavelengths_nm(), values, "546", interpolation);
    const Eigen::Vector3d missed = sd_to_XYZ(at546, W5);
    EXPECT_LE(missed.cwiseAbs().maxCoeff(), 1e-9 * 1e6) << to_string(interpolation);  // node values of 0
    EXPECT_GT(sd_to_XYZ(at546, W1)(1), 1e5);

    std::fill(values.begin(), values.end(), 0.0);
    values[static_cast<std::size_t>(row_of(one, 545))] = 1e6;
    const SpectralDistribution at545(one.wavelengths_nm(), values, "545", interpolation);
    const Eigen::Vector3d XYZ1 = sd_to_XYZ(at545, W1), XYZ5 = sd_to_XYZ(at545, W5);
    // XYZ5 / XYZ1 = 5 k5 / k1, and k5 ≈ k1 (Σ ȳ Δλ is nearly the same at 1 and 5 nm).
    const Eigen::Vector3d ratio = XYZ5.cwiseQuotient(XYZ1);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(ratio[i], 5.0 * W5.k / W1.k, 1e-12) << i;
      EXPECT_NEAR(ratio[i], 5.0, 5e-4) << i;
    }
    if (interpolation == Interpolation::Auto)
      std::printf("[ measured ] 1 nm line of 1e6 at 545 nm: Y(5 nm) / Y(1 nm) = %.9f (5 k5/k1, k5/k1 = %.9f); "
                  "at 546 nm the 5 nm sum gives |XYZ| = %.3g\n",
                  ratio[1], W5.k / W1.k, missed.norm());
  }
}

// Negative values (the CIE 1931 r̄ lobe, a negative "reflectance") pass through linearly:
// no clamping anywhere in the integration.
TEST(IntegrationRobustness, NegativeValuesPassThroughLinearly) {
  const auto& rgb = cmfs_CIE1931_RGB();
  // r̄ with the default (Auto) interpolation, as the mixes below.
  const SpectralDistribution rbar(rgb.channel(0).wavelengths_nm(), rgb.channel(0).values(), "rbar");
  ASSERT_LT(*std::min_element(rbar.values().begin(), rbar.values().end()), -0.05);  // the negative lobe
  const auto D65 = illuminant("D65");
  const SpectralShape shape{360, 830, 1};
  const auto W = tristimulus_weights(k2deg, &D65, TristimulusMethod::Integration, shape);
  const Eigen::Vector3d white = sd_to_XYZ(SpectralDistribution::constant(1.0, shape), W);
  // A constant −0.5: exactly −0.5 times the white.
  EXPECT_LE((sd_to_XYZ(SpectralDistribution::constant(-0.5, shape), W) + 0.5 * white).norm(), 1e-13);
  // Linearity with a negative sample: XYZ(a r̄ + b S) = a XYZ(r̄) + b XYZ(S).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> other(rbar.size()), mix(rbar.size());
  for (auto& v : other) v = u(rng);
  const double a = -3.0, b = 0.7;
  for (std::size_t i = 0; i < mix.size(); ++i) mix[i] = a * rbar.values()[i] + b * other[i];
  const SpectralDistribution S_other(rbar.wavelengths_nm(), other), S_mix(rbar.wavelengths_nm(), mix);
  const Eigen::Vector3d lhs = sd_to_XYZ(S_mix, W), rhs = a * sd_to_XYZ(rbar, W) + b * sd_to_XYZ(S_other, W);
  EXPECT_LE((lhs - rhs).norm(), 1e-12 * (std::abs(a) + b) * white.norm());
  // r̄ as a sample on its own grid has X < 0? It is the weights applied to its values:
  // equal to the weights on its grid times its (negative and positive) values, rounding aside.
  const SpectralShape rshape = *rbar.shape();
  const auto Wr = tristimulus_weights(k2deg, &D65, TristimulusMethod::Integration, rshape);
  const Eigen::Map<const Eigen::VectorXd> rv(rbar.values().data(), static_cast<Eigen::Index>(rbar.size()));
  EXPECT_LE((sd_to_XYZ(rbar, Wr) - Wr.matrix * rv).norm(), 1e-13);
  EXPECT_LE((XYZ_from_sampled(rv, Wr).col(0) - Wr.matrix * rv).norm(), 1e-13);
  // The RGB route: a 1 nm line at 500 nm has a negative R (outside the RGB gamut), exactly
  // r̄(500) Δλ / Y(E).
  const SpectralGrid grid({380, 780, 5});
  Spectrum line = grid.constant(0.0);
  line[(500 - 380) / 5] = 1.0;
  const RGB c = grid.integrate(line);
  EXPECT_LT(c[0], 0.0);
  EXPECT_EQ(c[0], grid.to_CIE_RGB()(0, (500 - 380) / 5));
  EXPECT_NEAR(c[0] / c[1], rbar(500.0) / rgb.channel(1)(500.0), 1e-14);
}

// A cubic polynomial on an irregular grid (0.3 to 7 nm steps): the not-a-knot cubic spline
// reproduces it exactly, so the XYZ equals that of the polynomial sampled on 1 nm.
TEST(IntegrationRobustness, IrregularAndDenseGrids) {
  const auto p = [](double w) {
    const double x = (w - 600.0) / 250.0;
    return 0.5 + 0.3 * x - 0.2 * x * x + 0.1 * x * x * x;
  };
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> step(0.3, 7.0);
  std::vector<double> w{360.0}, v;
  while (w.back() < 830.0) w.push_back(std::min(830.0, w.back() + step(rng)));
  for (double x : w) v.push_back(p(x));
  ASSERT_FALSE(is_uniform_grid(w));
  const SpectralDistribution irregular(w, v, "cubic, irregular");
  ASSERT_EQ(resolve_interpolation(irregular.interpolation(), w), Interpolation::CubicSpline);
  const SpectralShape shape{360, 830, 1};
  const auto D65 = illuminant("D65");
  const auto W = tristimulus_weights(k2deg, &D65, TristimulusMethod::Integration, shape);
  std::vector<double> exact;
  for (double x : shape.wavelengths_nm()) exact.push_back(p(x));
  const Eigen::Vector3d reference = sd_to_XYZ(SpectralDistribution(shape.wavelengths_nm(), exact), W);
  const Eigen::Vector3d XYZ = sd_to_XYZ(irregular, W);
  const double rel = (XYZ - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
  std::printf("[ measured ] cubic on an irregular grid (%zu points): max relative XYZ difference %.3g\n", w.size(), rel);
  EXPECT_LT(rel, 1e-12);
  const MultiSpectralDistributions batch(w, Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())),
                                         {"p"});
  EXPECT_LE((msds_to_XYZ(batch, W).col(0) - XYZ).norm(), 1e-12 * XYZ.norm());

  // 0.1 nm (4701 wavelengths): the equal-energy white still has Y = 100, a sample given at 0.1 nm
  // and integrated at 1 nm uses its 1 nm values, and a smooth spectrum integrates to nearly the
  // same XYZ at 0.1 nm as at 1 nm (the CMFs between their 1 nm points are interpolated).
  const SpectralShape dense{360, 830, 0.1};
  ASSERT_EQ(dense.size(), 4701u);
  const auto Wd = tristimulus_weights(k2deg, &D65, TristimulusMethod::Integration, dense);
  EXPECT_NEAR(sd_to_XYZ(SpectralDistribution::constant(1.0, dense), Wd)(1), 100.0, 1e-12);
  std::vector<double> dv;
  for (double x : dense.wavelengths_nm()) dv.push_back(p(x));
  const SpectralDistribution dense_sd(dense.wavelengths_nm(), dv);
  const Eigen::Vector3d XYZd = sd_to_XYZ(dense_sd, Wd), XYZd_at_1nm = sd_to_XYZ(dense_sd, W);
  EXPECT_LE((XYZd_at_1nm - reference).norm(), 1e-12 * reference.norm());
  const double rel_dense = (XYZd - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
  std::printf("[ measured ] smooth spectrum at 0.1 nm vs 1 nm: max relative XYZ difference %.3g\n", rel_dense);
  EXPECT_LT(rel_dense, 1e-4);
  EXPECT_TRUE(XYZd.allFinite());
}

// A sample over 500-600 nm only: constant extrapolation (CIE 167, the default) extends it by
// its end values; the XYZ equals that of the explicit extension over the whole observer, for
// the integration at 1 and 5 nm and for ASTM E308 at 10 and 20 nm (where it is E308's own end
// adjustment). With zero extrapolation it equals the zero extension.
TEST(IntegrationRobustness, ShortRangeEqualsExplicitExtension) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  const auto D65 = illuminant("D65");
  struct Case {
    TristimulusMethod method;
    SpectralShape shape;
  };
  for (const Case& c : {Case{TristimulusMethod::Integration, {360, 830, 1}},
                        Case{TristimulusMethod::Integration, {360, 830, 5}},
                        Case{TristimulusMethod::ASTME308, {360, 830, 10}},
                        Case{TristimulusMethod::ASTME308, {360, 820, 20}},
                        Case{TristimulusMethod::ASTME308, {360, 780, 1}}}) {
    const double step = c.shape.interval_nm;
    const SpectralShape short_shape{500, 600, step};
    std::vector<double> values;
    for (std::size_t i = 0; i < short_shape.size(); ++i) values.push_back(u(rng));
    for (const auto extrapolation : {Extrapolation::Constant, Extrapolation::Zero}) {
      const SpectralDistribution sample(short_shape.wavelengths_nm(), values, "500-600", Interpolation::Auto,
                                        extrapolation);
      std::vector<double> extended;
      for (double w : c.shape.wavelengths_nm()) {
        if (w < 500.0)
          extended.push_back(extrapolation == Extrapolation::Constant ? values.front() : 0.0);
        else if (w > 600.0)
          extended.push_back(extrapolation == Extrapolation::Constant ? values.back() : 0.0);
        else
          extended.push_back(values[static_cast<std::size_t>(std::lround((w - 500.0) / step))]);
      }
      const auto W = tristimulus_weights(k2deg, &D65, c.method, c.shape);
      const Eigen::Vector3d XYZ = sd_to_XYZ(sample, W);
      const Eigen::Vector3d reference = sd_to_XYZ(SpectralDistribution(c.shape.wavelengths_nm(), extended), W);
      EXPECT_LE((XYZ - reference).norm(), 1e-13 * reference.norm())
          << to_string(c.method) << " " << c.shape.to_string() << " " << to_string(extrapolation);
      // The batch path folds the same extension into its weights.
      const MultiSpectralDistributions batch(
          short_shape.wavelengths_nm(),
          Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())), {"s"}, "",
          Interpolation::Auto, extrapolation);
      EXPECT_LE((msds_to_XYZ(batch, W).col(0) - reference).norm(), 1e-13 * reference.norm());
    }
  }
}

// The summation: the library's XYZ (sd_to_XYZ, the batch XYZ_from_sampled, SpectralGrid's RGB)
// against a compensated dot product of the same weights, and the whole chain (k and the sum)
// against long double from the raw tables, for random spectra in [0, 1] and signed ones.
TEST(IntegrationRobustness, SummationAccuracyAgainstCompensatedSums) {
  const SpectralShape shape{360, 830, 1};
  const auto D65 = illuminant("D65");
  const auto W = tristimulus_weights(k2deg, &D65, TristimulusMethod::Integration, shape);
  const auto& cmfs = cmfs_XYZ(k2deg);
  const auto S = D65.sample(shape.wavelengths_nm());
  const auto n = static_cast<Eigen::Index>(shape.size());
  ASSERT_EQ(cmfs.values().rows(), n);
  // k = 100 / Σ S ȳ Δλ in long double.
  long double white = 0;
  for (Eigen::Index j = 0; j < n; ++j) white += static_cast<long double>(S[static_cast<std::size_t>(j)]) * cmfs.values()(j, 1);
  const long double k = 100.0L / white;

  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0, 1), su(-1, 1);
  constexpr int kSamples = 2000;
  Eigen::MatrixXd batch(n, kSamples);
  double max_dot = 0, max_chain = 0, max_batch = 0, max_signed = 0;
  const Eigen::Matrix<double, Eigen::Dynamic, 3> Wt = W.matrix.transpose();  // columns contiguous
  for (int s = 0; s < kSamples; ++s) {
    const bool is_signed = s % 4 == 3;
    std::vector<double> v(shape.size());
    for (auto& x : v) x = is_signed ? su(rng) : (s % 4 == 2 ? std::pow(u(rng), 8.0) : u(rng));
    batch.col(s) = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
    const Eigen::Vector3d XYZ = sd_to_XYZ(SpectralDistribution(shape.wavelengths_nm(), v), W);
    for (int i = 0; i < 3; ++i) {
      const double ref = dot2(Wt.col(i).data(), v.data(), v.size());
      double scale = 0;  // Σ |w v|: the condition-normalised error for signed samples
      long double chain = 0;
      for (Eigen::Index j = 0; j < n; ++j) {
        const auto jj = static_cast<std::size_t>(j);
        scale += std::abs(Wt(j, i) * v[jj]);
        chain += static_cast<long double>(S[jj]) * cmfs.values()(j, i) * v[jj];
      }
      const double chain_ref = static_cast<double>(k * chain);
      if (is_signed) {
        max_signed = std::max(max_signed, std::abs(XYZ[i] - ref) / scale);
      } else {
        max_dot = std::max(max_dot, std::abs(XYZ[i] - ref) / std::abs(ref));
        max_chain = std::max(max_chain, std::abs(XYZ[i] - chain_ref) / std::abs(chain_ref));
      }
    }
  }
  const Eigen::Matrix3Xd batch_XYZ = XYZ_from_sampled(batch, W);
  for (int s = 0; s < kSamples; ++s) {
    if (s % 4 == 3) continue;
    for (int i = 0; i < 3; ++i) {
      const double ref = dot2(Wt.col(i).data(), batch.col(s).data(), shape.size());
      max_batch = std::max(max_batch, std::abs(batch_XYZ(i, s) - ref) / std::abs(ref));
    }
  }
  // SpectralGrid (the renderer's r̄ḡb̄ at 5 nm, 81 bands).
  const SpectralGrid grid;
  const Eigen::Matrix<double, Eigen::Dynamic, 3> G = grid.to_CIE_RGB().transpose();
  double max_grid = 0;
  for (int s = 0; s < 500; ++s) {
    std::vector<double> xv(static_cast<std::size_t>(grid.size()));
    for (auto& value : xv) value = u(rng);
    const Spectrum x = Eigen::Map<const Eigen::ArrayXd>(xv.data(), grid.size());
    const RGB c = grid.integrate(x);
    for (int i = 0; i < 3; ++i) {
      const double ref = dot2(G.col(i).data(), xv.data(), xv.size());
      double scale = 0;
      for (int j = 0; j < grid.size(); ++j) scale += std::abs(G(j, i) * x[j]);
      max_grid = std::max(max_grid, std::abs(c[i] - ref) / scale);
    }
  }
  std::printf("[ measured ] XYZ summation vs compensated Dot2 (%d spectra, 471 bands): sd_to_XYZ max relative %.3g, "
              "XYZ_from_sampled %.3g, signed spectra (relative to sum |w v|) %.3g; whole chain vs long double %.3g; "
              "SpectralGrid RGB (relative to sum |w v|) %.3g\n",
              kSamples, max_dot, max_batch, max_signed, max_chain, max_grid);
  EXPECT_LT(max_dot, 1e-13);
  EXPECT_LT(max_batch, 1e-13);
  EXPECT_LT(max_signed, 1e-13);
  EXPECT_LT(max_chain, 1e-13);
  EXPECT_LT(max_grid, 1e-13);
}

}  // namespace
}  // namespace specshade
