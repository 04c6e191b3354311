// Tristimulus values: the CIE illuminants' white points (colour-science 0.4.6 reference), the
// summation recomputed by hand, emissive normalisation, the CIE 1931 RGB route against XYZ,
// batch conversion against one sample at a time, and the errors.
#include <gtest/gtest.h>

#include "expect_eigen.hpp"
#include "reference_tables.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "spectral/cmfs.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {
namespace {

using test_support::max_abs;
using test_support::read_reference;


const SpectralShape kShape380_780_5{380, 780, 5};

// XYZ (Y = 100) and xy of A, D50, D65, F1-F12: the perfect diffuser under each illuminant,
// summed at 5 nm over 380-780 nm with the CIE 1931 2° observer (only the tables' 5 nm points
// enter). Measured: xy 6.4e-8 (D50), 4e-11 for the others; XYZ 5e-10 except D50, 3.0e-5: the
// project's D50 is the CIE 1 nm table (ISO/CIE 11664-2), whose 5 nm values differ in the last
// digits from the 3-decimal D50 table colour-science uses (24.4875 vs 24.488 at 380 nm).
TEST(Tristimulus, IlluminantWhitePointsMatchReference) {
  const auto reference = read_reference("illuminants_2deg_380_780_5nm.csv");
  ASSERT_EQ(reference.size(), 15u);
  const auto white = SpectralDistribution::constant(1.0, kShape380_780_5, "perfect diffuser");
  double worst_XYZ = 0, worst_xy = 0;
  for (const auto& row : reference) {
    ASSERT_EQ(row.values.size(), 5u) << row.name;
    const auto S = illuminant(row.name);
    const double tolerance_XYZ = row.name == "D50" ? 5e-5 : 1e-6;
    for (auto method : {TristimulusMethod::Integration, TristimulusMethod::ASTME308}) {
      const Eigen::Vector3d XYZ = sd_to_XYZ(white, tristimulus_weights(Observer::CIE1931_2deg, &S, method, kShape380_780_5));
      const Eigen::Vector2d xy = XYZ.head<2>() / XYZ.sum();
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(XYZ(j), row.values[static_cast<std::size_t>(j)], tolerance_XYZ) << row.name << " " << j;
      EXPECT_NEAR(xy(0), row.values[3], 1e-6) << row.name;
      EXPECT_NEAR(xy(1), row.values[4], 1e-6) << row.name;
      EXPECT_NEAR(XYZ(1), 100.0, 1e-12);
      worst_xy = std::max(worst_xy, max_abs(xy - Eigen::Vector2d(row.values[3], row.values[4])));
      if (row.name != "D50")
        worst_XYZ = std::max(worst_XYZ, max_abs(XYZ - Eigen::Vector3d(row.values[0], row.values[1], row.values[2])));
    }
  }
  EXPECT_LE(worst_XYZ, 1e-8);
  EXPECT_LE(worst_xy, 1e-7);
  std::printf("[ measured ] illuminant white points: max |dXYZ| (without D50) %.2e, max |dxy| %.2e\n", worst_XYZ, worst_xy);
}

// Integration recomputed from the raw tables: at 5 nm every wavelength is a table point, so
// X = 100 Σ S x̄ R / Σ S ȳ with the tables' own numbers (Δλ cancels).
TEST(Tristimulus, IntegrationIsTheNormalisedSum) {
  const auto S = illuminant("A");
  const auto& cmfs = cmfs_XYZ(Observer::CIE1931_2deg);
  const auto sample = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions.channel("orange");
  const SpectralShape shape{380, 730, 10};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double white = 0;
  for (double w : shape.wavelengths_nm()) {
    const auto row = static_cast<Eigen::Index>(std::lround(w - 360.0));
    const Eigen::Vector3d c = cmfs.values().row(row).transpose();
    sum += S(w) * c * sample(w);
    white += S(w) * c(1);
  }
  const auto weights = tristimulus_weights(Observer::CIE1931_2deg, &S, TristimulusMethod::Integration, shape);
  EXPECT_NEAR(weights.k, 100.0 / (white * 10.0), 1e-15);
  EXPECT_LE((sd_to_XYZ(sample, weights) - sum * (100.0 / white)).norm(), 1e-12);
}

// Emissive (no illuminant): S ≡ 1, so an equal-energy spectrum of value 1 has Y = 100, and
// an illuminant as an emissive sample has the chromaticity of its perfect-diffuser white.
TEST(Tristimulus, EmissiveNormalisation) {
  const SpectralShape shape{360, 830, 1};
  for (auto method : {TristimulusMethod::Integration, TristimulusMethod::ASTME308}) {
    const auto emissive = tristimulus_weights(Observer::CIE1931_2deg, nullptr, method, shape);
    const auto& ybar = cmfs_XYZ(Observer::CIE1931_2deg).values().col(1);
    EXPECT_NEAR(emissive.k, 100.0 / ybar.sum(), 1e-15);
    EXPECT_NEAR(sd_to_XYZ(SpectralDistribution::constant(1.0, shape), emissive)(1), 100.0, 1e-11);
    const auto S = illuminant("D65");
    const Eigen::Vector3d XYZ = sd_to_XYZ(S, emissive);
    const Eigen::Vector3d white =
        sd_to_XYZ(SpectralDistribution::constant(1.0, shape), tristimulus_weights(Observer::CIE1931_2deg, &S, method, shape));
    EXPECT_LE((XYZ / XYZ(1) * 100.0 - white).norm(), 1e-11);
  }
  // E308 at 10 nm with no illuminant is E2022 with S ≡ 1.
  const auto e308 = tristimulus_weights(Observer::CIE1931_2deg, nullptr, TristimulusMethod::ASTME308, {360, 780, 10});
  const auto E = SpectralDistribution::constant(1.0, {300, 830, 1});
  const auto with_E = tristimulus_weights(Observer::CIE1931_2deg, &E, TristimulusMethod::ASTME308, {360, 780, 10});
  EXPECT_LE(max_abs(e308.matrix - with_E.matrix), 1e-14);
}

// CIE 1931 RGB (r̄ḡb̄ at 5 nm, Sprague-interpolated to 1 nm) with luminance l = (0.17697,
// 0.81240, 0.01063) / 0.17697: M · RGB reproduces XYZ from x̄ȳz̄, with M the CIE 1931 matrix
// whose second row is l. The r̄ḡb̄ table has 5 decimals, so agreement is to that rounding:
// measured max |M·RGB − XYZ| / 100 = 6.1e-5 over the ColorChecker and the white under D65,
// A and F2.
TEST(Tristimulus, CIE1931RGBRouteMatchesXYZ) {
  const Eigen::RowVector3d luminance = Eigen::RowVector3d(0.17697, 0.81240, 0.01063) / 0.17697;
  Eigen::Matrix3d M;
  M << 0.49, 0.31, 0.20, 0.17697, 0.81240, 0.01063, 0.0, 0.01, 0.99;
  M /= 0.17697;
  const SpectralShape shape{380, 780, 1};
  auto samples = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  double worst = 0;
  for (const char* name : {"D65", "A", "F2"}) {
    const auto S = illuminant(name);
    const auto rgb_weights = tristimulus_weights(cmfs_CIE1931_RGB(), luminance, &S, TristimulusMethod::Integration, shape);
    const auto xyz_weights = tristimulus_weights(Observer::CIE1931_2deg, &S, TristimulusMethod::Integration, shape);
    Eigen::Matrix3Xd RGB = msds_to_XYZ(samples, rgb_weights), XYZ = msds_to_XYZ(samples, xyz_weights);
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(shape.size()));
    const Eigen::Vector3d white_RGB = XYZ_from_sampled(one, rgb_weights);
    EXPECT_NEAR(luminance * white_RGB, 100.0, 1e-10);
    worst = std::max(worst, max_abs((M * RGB - XYZ) / 100.0));
    worst = std::max(worst, max_abs((M * white_RGB - XYZ_from_sampled(one, xyz_weights)) / 100.0));
  }
  EXPECT_LE(worst, 1e-4);
  std::printf("[ measured ] CIE 1931 RGB route: max |M RGB - XYZ| / 100 = %.2e\n", worst);
}

// Batch conversion folds the resampling into the weights; it equals one sample at a time.
TEST(Tristimulus, BatchEqualsOneSampleAtATime) {
  const auto& patches = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;  // 10 nm, 380-730
  const auto S = illuminant("F2");
  for (const auto& shape : {SpectralShape{360, 830, 1}, SpectralShape{380, 780, 5}, SpectralShape{380, 780, 10},
                            SpectralShape{360, 780, 20}}) {
    for (auto method : {TristimulusMethod::Integration, TristimulusMethod::ASTME308}) {
      const auto weights = tristimulus_weights(Observer::CIE1964_10deg, &S, method, shape);
      const Eigen::Matrix3Xd batch = msds_to_XYZ(patches, weights);
      ASSERT_EQ(batch.cols(), 24);
      for (std::size_t i = 0; i < patches.channel_count(); ++i) {
        const Eigen::Vector3d one = sd_to_XYZ(patches.channel(i), weights);
        EXPECT_LE(max_abs(batch.col(static_cast<Eigen::Index>(i)) - one), 1e-12 * std::max(1.0, one.norm()))
            << shape.to_string() << " " << i;
      }
      // Already on the shape: the fast path gives the same.
      const auto aligned = patches.aligned(shape);
      EXPECT_LE(max_abs(msds_to_XYZ(aligned, weights) - batch), 1e-12 * 100.0);
      EXPECT_LE(max_abs(XYZ_from_sampled(aligned.values(), weights) - batch), 1e-12 * 100.0);
    }
  }
}

TEST(Tristimulus, ObserverOverloadIsXYZWithLuminanceY) {
  const auto S = illuminant("D50");
  const SpectralShape shape{380, 780, 10};
  for (auto observer : {Observer::CIE1931_2deg, Observer::CIE1964_10deg}) {
    const auto a = tristimulus_weights(observer, &S, TristimulusMethod::ASTME308, shape);
    const auto b = tristimulus_weights(cmfs_XYZ(observer), Eigen::RowVector3d(0, 1, 0), &S, TristimulusMethod::ASTME308, shape);
    EXPECT_TRUE(a.matrix == b.matrix);
    EXPECT_EQ(a.k, b.k);
  }
}

TEST(Tristimulus, MethodNames) {
  for (auto method : {TristimulusMethod::Integration, TristimulusMethod::ASTME308})
    EXPECT_EQ(parse_tristimulus_method(to_string(method)), method);
  EXPECT_EQ(to_string(TristimulusMethod::ASTME308), "astm-e308");
  EXPECT_EQ(parse_tristimulus_method("integration"), TristimulusMethod::Integration);
  EXPECT_THROW(parse_tristimulus_method("ASTM E308"), InvalidArgument);
  EXPECT_THROW(parse_tristimulus_method(""), InvalidArgument);
}

TEST(Tristimulus, InvalidArgumentsThrow) {
  const auto S = illuminant("D65");
  const SpectralShape shape{380, 780, 10};
  // Not three channels.
  const auto& patches = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  EXPECT_THROW(tristimulus_weights(patches, Eigen::RowVector3d(0, 1, 0), &S, TristimulusMethod::Integration, shape),
               InvalidArgument);
  // Invalid shape.
  EXPECT_THROW(tristimulus_weights(Observer::CIE1931_2deg, &S, TristimulusMethod::Integration, {380, 785, 10}),
               InvalidArgument);
  // No light: no normalisation.
  const auto dark = SpectralDistribution::constant(0.0, {300, 830, 1});
  EXPECT_THROW(tristimulus_weights(Observer::CIE1931_2deg, &dark, TristimulusMethod::Integration, shape), InvalidArgument);
  EXPECT_THROW(tristimulus_weights(Observer::CIE1931_2deg, &dark, TristimulusMethod::ASTME308, shape), InvalidArgument);
  EXPECT_THROW(tristimulus_weights(cmfs_XYZ(Observer::CIE1931_2deg), Eigen::RowVector3d(0, NAN, 0), &S,
                                   TristimulusMethod::Integration, shape),
               InvalidArgument);
  // Wrong sample count, non-finite values, overflow.
  const auto weights = tristimulus_weights(Observer::CIE1931_2deg, &S, TristimulusMethod::ASTME308, shape);
  EXPECT_THROW(XYZ_from_sampled(Eigen::VectorXd::Ones(40), weights), InvalidArgument);
  Eigen::VectorXd values = Eigen::VectorXd::Ones(41);
  values(3) = std::nan("");
  EXPECT_THROW(XYZ_from_sampled(values, weights), InvalidArgument);
  values(3) = INFINITY;
  EXPECT_THROW(XYZ_from_sampled(values, weights), InvalidArgument);
  EXPECT_THROW(sd_to_XYZ(SpectralDistribution::constant(1e308, shape), weights), InvalidArgument);
  // Hand-built weights that do not fit their shape.
  TristimulusWeights broken = weights;
  broken.wavelengths_nm = SpectralShape{380, 780, 5}.wavelengths_nm();
  EXPECT_THROW(sd_to_XYZ(SpectralDistribution::constant(1.0, shape), broken), InvalidArgument);
  EXPECT_THROW(msds_to_XYZ(patches, broken), InvalidArgument);
}

}  // namespace
}  // namespace specshade
