// ASTM E308-15 / E2022-11 tristimulus weights: the ColorChecker reference computed by
// colour-science 0.4.6, colour-science's published weighting-factor example, and properties
// that hold independently of any table (Lagrange exactness, Y = 100 for the perfect diffuser,
// an independent naive implementation, E308's end adjustment).
#include <gtest/gtest.h>

#include "expect_eigen.hpp"
#include "reference_tables.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "spectral/integration/astm_e2022.hpp"
#include "spectral/blackbody.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {
namespace {

using test_support::max_abs;
using test_support::read_reference;


const SpectralShape kShape380_780_10{380, 780, 10};

// The 24 BabelColor patches (380-730 nm at 10 nm, extended to 780 nm by their 730 nm value:
// the samples' constant extrapolation) under D65, CIE 1931 2°, E308 at 10 nm over 380-780 nm.
// illuminant("D65") is the CIE's defining 5 nm table interpolated linearly, as colour-science
// has it. Measured: 5e-11; with the rounded CIE 1 nm table (D65-1nm) 2.5e-5.
TEST(ASTME308, ColorCheckerD65MatchesColourScience) {
  const auto reference = read_reference("colorchecker_D65_2deg_astm_e308_10nm.csv");
  const auto& patches = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  ASSERT_EQ(reference.size(), 24u);
  ASSERT_EQ(patches.channel_count(), 24u);

  const auto d65 = illuminant("D65");
  const auto weights = tristimulus_weights(Observer::CIE1931_2deg, &d65, TristimulusMethod::ASTME308, kShape380_780_10);
  const Eigen::Matrix3Xd XYZ = msds_to_XYZ(patches, weights);
  const auto d65_1nm = illuminant("D65-1nm");
  const Eigen::Matrix3Xd XYZ_1nm_table = msds_to_XYZ(
      patches, tristimulus_weights(Observer::CIE1931_2deg, &d65_1nm, TristimulusMethod::ASTME308, kShape380_780_10));

  double worst = 0, worst_1nm_table = 0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    // Patch order is the column order; the reference writes the labels with spaces and
    // appends the density of the neutrals ("white 9.5 (.05 D)").
    std::string label = patches.labels()[i];
    for (char& c : label) c = c == '_' ? ' ' : c;
    EXPECT_EQ(reference[i].name.rfind(label, 0), 0u) << reference[i].name << " vs " << label;
    ASSERT_EQ(reference[i].values.size(), 3u);
    const Eigen::Vector3d expected(reference[i].values[0], reference[i].values[1], reference[i].values[2]);
    const auto c = static_cast<Eigen::Index>(i);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(XYZ(j, c), expected[j], 1e-6) << reference[i].name << " " << j;
    // One patch at a time gives the same.
    EXPECT_LE(max_abs(sd_to_XYZ(patches.channel(i), weights) - XYZ.col(c)), 1e-12);
    worst = std::max(worst, max_abs(XYZ.col(c) - expected));
    worst_1nm_table = std::max(worst_1nm_table, max_abs(XYZ_1nm_table.col(c) - expected));
  }
  EXPECT_LE(worst, 1e-9);
  std::printf("[ measured ] ColorChecker E308 10 nm: max |dXYZ| %.2e (colour-science D65), %.2e (CIE 1 nm D65 table)\n",
              worst, worst_1nm_table);
  // The CIE 1 nm D65 table's rounding moves XYZ by up to 2.5e-5 (white patch Z).
  EXPECT_LE(worst_1nm_table, 3e-5);
  EXPECT_GT(worst_1nm_table, 1e-6);
}

// colour-science's lagrange_coefficients_ASTME2022 example (3 decimals shown there) and the
// exact values of the quadratic / cubic Lagrange basis.
TEST(ASTME308, LagrangeCoefficientsASTME2022) {
  const Eigen::MatrixXd inner = lagrange_coefficients_ASTME2022(10, LagrangeInterval::Inner);
  const Eigen::MatrixXd boundary = lagrange_coefficients_ASTME2022(10, LagrangeInterval::Boundary);
  ASSERT_EQ(inner.rows(), 9);
  ASSERT_EQ(inner.cols(), 4);
  ASSERT_EQ(boundary.rows(), 9);
  ASSERT_EQ(boundary.cols(), 3);
  // r = 1.1 on nodes 0..3, r = 0.1 on nodes 0..2.
  EXPECT_NEAR(inner(0, 0), 0.1 * -0.9 * -1.9 / -6.0, 1e-15);
  EXPECT_NEAR(inner(0, 1), 1.1 * -0.9 * -1.9 / 2.0, 1e-15);
  EXPECT_NEAR(inner(0, 2), 1.1 * 0.1 * -1.9 / -2.0, 1e-15);
  EXPECT_NEAR(inner(0, 3), 1.1 * 0.1 * -0.9 / 6.0, 1e-15);
  EXPECT_NEAR(boundary(0, 0), 0.855, 1e-15);
  EXPECT_NEAR(boundary(0, 1), 0.19, 1e-15);
  EXPECT_NEAR(boundary(0, 2), -0.045, 1e-15);
  const double shown_inner[9][4] = {{-0.028, 0.940, 0.104, -0.016}, {-0.048, 0.864, 0.216, -0.032},
                                    {-0.059, 0.773, 0.331, -0.045}, {-0.064, 0.672, 0.448, -0.056},
                                    {-0.062, 0.562, 0.562, -0.062}, {-0.056, 0.448, 0.672, -0.064},
                                    {-0.045, 0.331, 0.773, -0.059}, {-0.032, 0.216, 0.864, -0.048},
                                    {-0.016, 0.104, 0.940, -0.028}};
  for (int h = 0; h < 9; ++h) {
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(inner(h, j), shown_inner[h][j], 1e-3) << h << " " << j;
    EXPECT_NEAR(inner.row(h).sum(), 1.0, 1e-15);
    EXPECT_NEAR(boundary.row(h).sum(), 1.0, 1e-15);
    // Symmetry: the interval read backwards.
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(inner(h, j), inner(8 - h, 3 - j), 1e-15);
  }
  EXPECT_THROW(lagrange_coefficients_ASTME2022(1, LagrangeInterval::Inner), InvalidArgument);
}

// colour-science's tristimulus_weighting_factors_ASTME2022 example: CIE 1964 10°, illuminant A
// (Planck formula) at 1 nm over 360-830 nm, 20 nm interval (23.5 intervals: the incomplete last
// one is added to the 820 nm weight), k such that the Y weights sum to 100. Shown to 7 decimals.
TEST(ASTME308, WeightingFactorsMatchColourScienceExample) {
  const auto& cmfs = cmfs_XYZ(Observer::CIE1964_10deg);
  const auto A = sd_CIE_illuminant_A({360, 830, 1});
  const Eigen::Map<const Eigen::VectorXd> S(A.values().data(), static_cast<Eigen::Index>(A.size()));
  Eigen::MatrixXd W = tristimulus_weighting_factors_ASTME2022(cmfs.values(), S, 20);
  ASSERT_EQ(W.rows(), 24);
  W *= 100.0 / W.col(1).sum();
  const std::vector<std::pair<int, Eigen::Vector3d>> shown{
      {0, {-0.0002981, -0.0000317, -0.0013301}}, {1, {-0.0087155, -0.0008915, -0.0407436}},
      {2, {0.0599679, 0.0050203, 0.2565018}},    {5, {1.9707727, 0.8552809, 11.4867325}},
      {11, {20.5535772, 17.5838219, -0.0026512}}, {12, {25.3315384, 14.8957035, 0.0}},
      {18, {0.0746341, 0.0290243, 0.0}},          {23, {0.0000962, 0.0000389, 0.0}},
  };
  for (const auto& [row, expected] : shown)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(W(row, j), expected[j], 1e-7 + 1e-8 * std::abs(expected[j])) << row;

  // The same table as (S c̄)ᵀ · L with L the 1 nm Lagrange interpolation matrix.
  const Eigen::MatrixXd L = lagrange_interpolation_matrix_ASTME2022(cmfs.size(), 20);
  Eigen::MatrixXd WL = L.transpose() * (S.asDiagonal() * cmfs.values());
  WL *= 100.0 / WL.col(1).sum();
  EXPECT_LE(max_abs(WL - W), 1e-12);
}

// Lagrange interpolation is exact for polynomials of degree <= 2 (3-point) and <= 3 (4-point),
// and so are E308's 20 -> 10 nm formulas: for a quadratic reflectance E308 at 10 and 20 nm
// equals the 1 nm sum over the same range.
TEST(ASTME308, QuadraticReflectanceEqualsOneNanometreSum) {
  const auto quadratic = [](double w) {
    const double t = (w - 570.0) / 210.0;
    return 0.45 + 0.3 * t - 0.25 * t * t;
  };
  for (const char* name : {"A", "D65", "F2", "LED-B3", "D50"}) {
    const auto S = illuminant(name);
    for (auto observer : {Observer::CIE1931_2deg, Observer::CIE1964_10deg}) {
      for (const auto& [start, end] : {std::pair{360.0, 780.0}, {380.0, 780.0}, {400.0, 700.0}}) {
        const SpectralShape shape_1nm{start, end, 1};
        const auto w1 = shape_1nm.wavelengths_nm();
        Eigen::VectorXd R1(static_cast<Eigen::Index>(w1.size()));
        for (std::size_t i = 0; i < w1.size(); ++i) R1(static_cast<Eigen::Index>(i)) = quadratic(w1[i]);
        const Eigen::Vector3d expected =
            XYZ_from_sampled(R1, tristimulus_weights(observer, &S, TristimulusMethod::Integration, shape_1nm));
        for (double interval : {10.0, 20.0}) {
          const SpectralShape shape{start, end, interval};
          const auto w = shape.wavelengths_nm();
          std::vector<double> R;
          for (double wavelength : w) R.push_back(quadratic(wavelength));
          const auto weights = tristimulus_weights(observer, &S, TristimulusMethod::ASTME308, shape);
          const Eigen::Vector3d XYZ = sd_to_XYZ(SpectralDistribution(w, R), weights);
          EXPECT_LE((XYZ - expected).norm(), 1e-10 * expected.norm())
              << name << " " << to_string(observer) << " " << shape.to_string() << ": " << XYZ.transpose() << " vs "
              << expected.transpose();
        }
      }
    }
  }
}

// The perfect reflecting diffuser has Y = 100 for every method, interval and range.
TEST(ASTME308, PerfectDiffuserHasY100) {
  for (const char* name : {"D65", "A", "F11"}) {
    const auto S = illuminant(name);
    for (auto method : {TristimulusMethod::Integration, TristimulusMethod::ASTME308})
      for (double interval : {1.0, 5.0, 10.0, 20.0})
        for (const auto& [start, end] : {std::pair{360.0, 780.0}, {380.0, 780.0}, {400.0, 700.0}, {360.0, 820.0}}) {
          const SpectralShape shape{start, end, interval};
          const auto weights = tristimulus_weights(Observer::CIE1931_2deg, &S, method, shape);
          const Eigen::VectorXd one = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(shape.size()));
          EXPECT_NEAR(XYZ_from_sampled(one, weights)(1), 100.0, 1e-11) << name << " " << shape.to_string();
          EXPECT_NEAR(sd_to_XYZ(SpectralDistribution::constant(1.0, shape), weights)(1), 100.0, 1e-11);
        }
  }
}

// E308 at 1 and 5 nm is the sum of the 1 nm tables sub-sampled: the integration weights.
TEST(ASTME308, OneAndFiveNanometreAreIntegration) {
  const auto S = illuminant("D65");
  for (double interval : {1.0, 5.0}) {
    const SpectralShape shape{360, 780, interval};
    const auto e308 = tristimulus_weights(Observer::CIE1931_2deg, &S, TristimulusMethod::ASTME308, shape);
    const auto integration = tristimulus_weights(Observer::CIE1931_2deg, &S, TristimulusMethod::Integration, shape);
    EXPECT_EQ(e308.shape, integration.shape);
    EXPECT_EQ(e308.k, integration.k);
    EXPECT_TRUE(e308.matrix == integration.matrix) << interval;
  }
}

// An independent, naive E308: interpolate the 10 nm sample to 1 nm with the E2022 rule
// (quadratic through the first / last three measurement points in the first / last interval,
// cubic through the four surrounding points inside), then sum S c̄ R at 1 nm and normalise
// with the 1 nm sum of S ȳ. For 20 nm data, first E308's 20 -> 10 nm interpolation.
double lagrange_at(const std::vector<double>& x, const std::vector<double>& y, double q) {
  double sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double basis = 1;
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i) basis *= (q - x[j]) / (x[i] - x[j]);
    sum += basis * y[i];
  }
  return sum;
}

std::vector<double> naive_10nm_to_1nm(const std::vector<double>& w10, const std::vector<double>& R10) {
  const std::size_t n = w10.size();
  std::vector<double> R1;
  for (double q = w10.front(); q <= w10.back() + 1e-9; q += 1.0) {
    const auto m = static_cast<std::size_t>(std::floor((q - w10.front()) / 10.0 + 1e-9));
    if (std::abs(q - w10[std::min(m, n - 1)]) < 1e-9) { R1.push_back(R10[std::min(m, n - 1)]); continue; }
    std::size_t first = 0, count = 0;
    if (m == 0) first = 0, count = 3;
    else if (m == n - 2) first = n - 3, count = 3;
    else first = m - 1, count = 4;
    const std::vector<double> x(w10.begin() + static_cast<std::ptrdiff_t>(first),
                                w10.begin() + static_cast<std::ptrdiff_t>(first + count));
    const std::vector<double> y(R10.begin() + static_cast<std::ptrdiff_t>(first),
                                R10.begin() + static_cast<std::ptrdiff_t>(first + count));
    R1.push_back(lagrange_at(x, y, q));
  }
  return R1;
}

std::vector<double> naive_20nm_to_10nm(const std::vector<double>& R20) {
  const std::size_t n = R20.size();
  std::vector<double> R10;
  for (std::size_t i = 0; i < n; ++i) {
    R10.push_back(R20[i]);
    if (i + 1 == n) break;
    if (i == 0) R10.push_back((3 * R20[0] + 6 * R20[1] - R20[2]) / 8);
    else if (i + 2 == n) R10.push_back((3 * R20[n - 1] + 6 * R20[n - 2] - R20[n - 3]) / 8);
    else R10.push_back((-R20[i - 1] + 9 * R20[i] + 9 * R20[i + 1] - R20[i + 2]) / 16);
  }
  return R10;
}

Eigen::Vector3d naive_E308(const std::vector<double>& R1, const SpectralDistribution& S, Observer observer,
                           double start) {
  const auto& cmfs = cmfs_XYZ(observer).values();  // 1 nm from 360 nm
  Eigen::Vector3d XYZ = Eigen::Vector3d::Zero();
  double white = 0;
  for (std::size_t i = 0; i < R1.size(); ++i) {
    const double w = start + static_cast<double>(i);
    const Eigen::Vector3d c = cmfs.row(static_cast<Eigen::Index>(std::lround(w - 360.0))).transpose();
    XYZ += S(w) * c * R1[i];
    white += S(w) * c(1);
  }
  return XYZ * (100.0 / white);
}

TEST(ASTME308, AgreesWithNaiveLagrangeImplementation) {
  std::mt19937 random(20240611);
  std::uniform_real_distribution<double> phase(0.0, 6.283185307179586), amplitude(0.02, 0.12);
  for (const auto& [name, observer] : {std::pair{"D65", Observer::CIE1931_2deg}, {"A", Observer::CIE1964_10deg},
                                       {"F11", Observer::CIE1931_2deg}}) {
    const auto S = illuminant(name);
    // A smooth random reflectance: a few low-frequency sinusoids around 0.5.
    double a[4], p[4];
    for (int i = 0; i < 4; ++i) a[i] = amplitude(random), p[i] = phase(random);
    const auto R = [&](double w) {
      double v = 0.5;
      for (int i = 0; i < 4; ++i) v += a[i] * std::sin((i + 1) * (w - 360.0) / 140.0 + p[i]);
      return v;
    };
    for (const auto& [start, end] : {std::pair{360.0, 780.0}, {380.0, 780.0}, {400.0, 700.0}}) {
      for (double interval : {10.0, 20.0}) {
        const SpectralShape shape{start, end, interval};
        const auto w = shape.wavelengths_nm();
        std::vector<double> values;
        for (double wavelength : w) values.push_back(R(wavelength));
        const auto R10 = interval == 10.0 ? values : naive_20nm_to_10nm(values);
        const auto w10 = SpectralShape{start, end, 10}.wavelengths_nm();
        ASSERT_EQ(R10.size(), w10.size());
        const Eigen::Vector3d expected = naive_E308(naive_10nm_to_1nm(w10, R10), S, observer, start);
        const Eigen::Vector3d XYZ =
            sd_to_XYZ(SpectralDistribution(w, values), tristimulus_weights(observer, &S, TristimulusMethod::ASTME308, shape));
        EXPECT_LE((XYZ - expected).norm(), 1e-10 * expected.norm())
            << name << " " << shape.to_string() << ": " << XYZ.transpose() << " vs " << expected.transpose();
      }
    }
  }
}

// ASTM E308's adjustment for a sample measured over a shorter range than the weights (the
// weights outside added to the first / last measured wavelength; colour-science's
// adjust_tristimulus_weighting_factors_ASTME308) equals aligning the sample to the weights'
// shape with constant extrapolation, which sd_to_XYZ does.
TEST(ASTME308, EndAdjustmentIsConstantExtrapolation) {
  const auto S = illuminant("D65");
  const auto weights = tristimulus_weights(Observer::CIE1931_2deg, &S, TristimulusMethod::ASTME308, {360, 780, 10});
  const SpectralShape measured{400, 700, 10};
  const auto w = measured.wavelengths_nm();
  std::vector<double> R;
  for (double wavelength : w) R.push_back(0.3 + 0.2 * std::cos(wavelength / 50.0));
  // Adjusted table on 400-700 nm: columns 360..400 summed into 400, 700..780 into 700.
  const Eigen::Index first = 4, last = 34;
  Eigen::Matrix3Xd adjusted = weights.matrix.middleCols(first, last - first + 1);
  adjusted.col(0) = weights.matrix.leftCols(first + 1).rowwise().sum();
  adjusted.col(last - first) = weights.matrix.rightCols(weights.matrix.cols() - last).rowwise().sum();
  const Eigen::Vector3d expected = adjusted * Eigen::Map<const Eigen::VectorXd>(R.data(), static_cast<Eigen::Index>(R.size()));
  const SpectralDistribution sample(w, R, "short", Interpolation::Auto, Extrapolation::Constant);
  EXPECT_LE((sd_to_XYZ(sample, weights) - expected).norm(), 1e-12 * expected.norm());
}

// E308's 20 -> 10 nm interpolation: nodes kept, rows summing to 1, the documented formulas,
// exact for quadratics (ends) and cubics (inside); W20 = W10 · M.
TEST(ASTME308, TwentyToTenNanometreInterpolation) {
  const Eigen::MatrixXd M = interpolation_matrix_ASTME308_20nm_to_10nm(6);
  ASSERT_EQ(M.rows(), 11);
  ASSERT_EQ(M.cols(), 6);
  for (Eigen::Index i = 0; i < M.rows(); ++i) EXPECT_NEAR(M.row(i).sum(), 1.0, 1e-15);
  EXPECT_EQ(M(4, 2), 1.0);
  EXPECT_DOUBLE_EQ(M(1, 0), 3.0 / 8);
  EXPECT_DOUBLE_EQ(M(1, 1), 6.0 / 8);
  EXPECT_DOUBLE_EQ(M(1, 2), -1.0 / 8);
  EXPECT_DOUBLE_EQ(M(9, 5), 3.0 / 8);
  EXPECT_DOUBLE_EQ(M(9, 4), 6.0 / 8);
  EXPECT_DOUBLE_EQ(M(9, 3), -1.0 / 8);
  EXPECT_DOUBLE_EQ(M(5, 1), -1.0 / 16);
  EXPECT_DOUBLE_EQ(M(5, 2), 9.0 / 16);
  EXPECT_DOUBLE_EQ(M(5, 4), -1.0 / 16);
  Eigen::VectorXd x20(6), q(6), c(6);
  for (Eigen::Index j = 0; j < 6; ++j) x20(j) = 2.0 * static_cast<double>(j);
  q = (1.0 - 0.3 * x20.array() + 0.2 * x20.array().square()).matrix();
  c = (q.array() + 0.05 * x20.array().cube()).matrix();
  const Eigen::VectorXd q10 = M * q, c10 = M * c;
  for (Eigen::Index i = 0; i < 11; ++i) {
    const double x = static_cast<double>(i);
    EXPECT_NEAR(q10(i), 1.0 - 0.3 * x + 0.2 * x * x, 1e-13) << i;
    if (i >= 2 && i <= 8) {
      EXPECT_NEAR(c10(i), 1.0 - 0.3 * x + 0.2 * x * x + 0.05 * x * x * x, 1e-13) << i;
    }
  }
  EXPECT_THROW(interpolation_matrix_ASTME308_20nm_to_10nm(2), InvalidArgument);

  const auto S = illuminant("D50");
  const auto W10 = tristimulus_weights(Observer::CIE1931_2deg, &S, TristimulusMethod::ASTME308, {400, 700, 10});
  const auto W20 = tristimulus_weights(Observer::CIE1931_2deg, &S, TristimulusMethod::ASTME308, {400, 700, 20});
  EXPECT_EQ(W20.shape, (SpectralShape{400, 700, 20}));
  EXPECT_EQ(W20.k, W10.k);
  EXPECT_LE(max_abs(W20.matrix - W10.matrix * interpolation_matrix_ASTME308_20nm_to_10nm(16)), 1e-13);
}

TEST(ASTME308, UnsupportedShapesThrow) {
  const auto S = illuminant("D65");
  const auto e308 = TristimulusMethod::ASTME308;
  for (double interval : {2.0, 4.0, 15.0, 30.0})
    EXPECT_THROW(tristimulus_weights(Observer::CIE1931_2deg, &S, e308, {360, 780, interval}), InvalidArgument)
        << interval;
  EXPECT_THROW(tristimulus_weights(Observer::CIE1931_2deg, &S, e308, {385, 775, 10}), InvalidArgument);
  EXPECT_THROW(tristimulus_weights(Observer::CIE1931_2deg, &S, e308, {400, 410, 10}), InvalidArgument);  // 2 points
  EXPECT_THROW(tristimulus_weights(Observer::CIE1931_2deg, &S, e308, {400, 420, 20}), InvalidArgument);
  EXPECT_THROW(tristimulus_weights(Observer::CIE1931_2deg, &S, e308, {400, 710, 20}), InvalidArgument);  // 310/20
  // Integration takes any interval.
  EXPECT_NO_THROW(tristimulus_weights(Observer::CIE1931_2deg, &S, TristimulusMethod::Integration, {360, 780, 15}));
  EXPECT_NO_THROW(tristimulus_weights(Observer::CIE1931_2deg, &S, e308, {400, 420, 10}));  // 3 points
}

}  // namespace
}  // namespace specshade
