// Interpolation: exactness on the functions each method must reproduce, node values,
// extrapolation rules, and the matrix form equal to the direct form.
#include <gtest/gtest.h>

#include <cmath>

#include "spectral/errors.hpp"
#include "spectral/interpolation.hpp"
#include "spectral/spectral_distribution.hpp"

namespace specshade {
namespace {

std::vector<double> grid(double start, double end, double step) {
  std::vector<double> x;
  for (double w = start; w <= end + 1e-9; w += step) x.push_back(w);
  return x;
}

// Sprague's quintic reproduces polynomials up to degree 4 where all 6 points it uses are
// table points (its derivative estimates are exact to that degree). CIE 167's boundary
// extension is not a polynomial extrapolation, so the first and last two intervals differ.
TEST(Interpolation, SpragueReproducesPolynomials) {
  const auto x = grid(380, 780, 10);
  auto quartic = [](double w) { const double t = (w - 580) / 200; return 1 + t - 2 * t * t + 0.5 * std::pow(t, 3) + 0.3 * std::pow(t, 4); };
  auto cubic = [](double w) { const double t = (w - 580) / 200; return 0.2 + t - 2 * t * t + 0.5 * t * t * t; };
  std::vector<double> yq, yc;
  for (double w : x) yq.push_back(quartic(w)), yc.push_back(cubic(w));
  const auto q = grid(381, 779, 1);
  const auto vq = interpolate(x, yq, q, Interpolation::Sprague, Extrapolation::Constant);
  const auto vc = interpolate(x, yc, q, Interpolation::Sprague, Extrapolation::Constant);
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i] < 400 || q[i] > 750) continue;
    EXPECT_NEAR(vq[i], quartic(q[i]), 1e-12) << q[i];
    EXPECT_NEAR(vc[i], cubic(q[i]), 1e-12) << q[i];
  }
}

TEST(Interpolation, NodesAreReturnedExactly) {
  const auto x = grid(380, 780, 5);
  std::vector<double> y;
  for (double w : x) y.push_back(std::sin(w / 37.0) + 2.0);
  for (auto method : {Interpolation::Sprague, Interpolation::CubicSpline, Interpolation::Linear}) {
    const auto v = interpolate(x, y, x, method, Extrapolation::Zero);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(v[i], y[i]) << to_string(method) << " " << x[i];
  }
}

TEST(Interpolation, NotAKnotSplineReproducesCubicsOnIrregularGrids) {
  const std::vector<double> x{187.9, 206.6, 226.2, 250.5, 301.6, 354.2, 387.5, 413.3, 442.8, 476.9, 496.8, 517.6, 582.1, 616.8, 659.5, 708.4, 826.6, 1088.0};
  auto f = [](double w) { const double t = (w - 500) / 300; return 0.4 - t + 3 * t * t - 1.5 * t * t * t; };
  std::vector<double> y;
  for (double w : x) y.push_back(f(w));
  const auto q = grid(190, 1080, 3.7);
  const auto v = interpolate(x, y, q, Interpolation::CubicSpline, Extrapolation::Constant);
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(v[i], f(q[i]), 1e-11) << q[i];
}

TEST(Interpolation, LinearIsPiecewiseLinear) {
  const std::vector<double> x{400, 410, 430}, y{1, 3, -1};
  const std::vector<double> q{405, 420, 425};
  const auto v = interpolate(x, y, q, Interpolation::Linear, Extrapolation::Zero);
  EXPECT_DOUBLE_EQ(v[0], 2.0);
  EXPECT_DOUBLE_EQ(v[1], 1.0);
  EXPECT_DOUBLE_EQ(v[2], 0.0);
}

TEST(Interpolation, ExtrapolationIsConstantOrZero) {
  const auto x = grid(400, 700, 10);
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = 1.0 + static_cast<double>(i);
  const std::vector<double> q{360, 399.999, 700.001, 830};
  const auto c = interpolate(x, y, q, Interpolation::Auto, Extrapolation::Constant);
  const auto z = interpolate(x, y, q, Interpolation::Auto, Extrapolation::Zero);
  EXPECT_EQ(c[0], y.front());
  EXPECT_EQ(c[1], y.front());
  EXPECT_EQ(c[2], y.back());
  EXPECT_EQ(c[3], y.back());
  for (double v : z) EXPECT_EQ(v, 0.0);
}

TEST(Interpolation, MatrixFormEqualsDirectForm) {
  const std::vector<double> irregular{380, 383, 390, 401, 420, 433, 450, 480, 500};
  const auto uniform = grid(380, 500, 10);
  const auto q = grid(370, 510, 1);
  for (const auto* x : {&irregular, &uniform}) {
    std::vector<double> y;
    for (double w : *x) y.push_back(std::cos(w / 21.0));
    for (auto method : {Interpolation::Auto, Interpolation::CubicSpline, Interpolation::Linear}) {
      const auto direct = interpolate(*x, y, q, method, Extrapolation::Constant);
      const Eigen::MatrixXd m = interpolation_matrix(*x, q, method, Extrapolation::Constant);
      const Eigen::VectorXd via_matrix = m * Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
      for (std::size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(via_matrix(static_cast<Eigen::Index>(i)), direct[i], 1e-13);
    }
  }
}

// The matrix is built row by row (six Sprague weights, two linear ones): each column must be
// exactly the interpolation of a unit vector, as when it was built column by column.
TEST(Interpolation, MatrixColumnsAreTheInterpolatedUnitVectors) {
  const std::vector<double> irregular{380, 383, 390, 401, 420, 433, 450, 480, 500};
  const auto uniform = grid(380, 500, 10);
  const std::vector<double> single{550};
  auto q = grid(370, 510, 1);
  q.push_back(385.25);  // between the 1 nm targets
  for (const auto* x : {&irregular, &uniform, &single})
    for (auto method : {Interpolation::Auto, Interpolation::Sprague, Interpolation::CubicSpline, Interpolation::Linear})
      for (auto extrapolation : {Extrapolation::Constant, Extrapolation::Zero}) {
        if (method == Interpolation::Sprague && x == &irregular) continue;  // rejected (test below)
        const Eigen::MatrixXd m = interpolation_matrix(*x, q, method, extrapolation);
        ASSERT_EQ(m.rows(), static_cast<Eigen::Index>(q.size()));
        ASSERT_EQ(m.cols(), static_cast<Eigen::Index>(x->size()));
        std::vector<double> unit(x->size(), 0.0);
        for (std::size_t j = 0; j < x->size(); ++j) {
          unit[j] = 1.0;
          const auto column = interpolate(*x, unit, q, method, extrapolation);
          for (std::size_t k = 0; k < q.size(); ++k)
            ASSERT_EQ(m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)), column[k])
                << "x of " << x->size() << ", method " << to_string(method) << ", " << to_string(extrapolation)
                << ", target " << q[k] << " nm, sample " << j;
          unit[j] = 0.0;
        }
      }
}

TEST(Interpolation, AutoPicksSpragueForUniformAndSplineForIrregular) {
  EXPECT_EQ(resolve_interpolation(Interpolation::Auto, grid(380, 780, 10)), Interpolation::Sprague);
  EXPECT_EQ(resolve_interpolation(Interpolation::Auto, std::vector<double>{1, 2, 4, 8, 16, 32}), Interpolation::CubicSpline);
  EXPECT_EQ(resolve_interpolation(Interpolation::Auto, std::vector<double>{1, 2, 4}), Interpolation::Linear);
}

TEST(Interpolation, SpragueOnIrregularGridIsRejected) {
  const std::vector<double> x{1, 2, 4, 8, 16, 32}, y{1, 1, 1, 1, 1, 1}, q{3};
  EXPECT_THROW(interpolate(x, y, q, Interpolation::Sprague, Extrapolation::Constant), InvalidArgument);
}

TEST(SpectralDistribution, RejectsBadGrids) {
  EXPECT_THROW(SpectralDistribution({400, 400}, {1, 2}), InvalidArgument);
  EXPECT_THROW(SpectralDistribution({410, 400}, {1, 2}), InvalidArgument);
  EXPECT_THROW(SpectralDistribution({400, 410}, {1}), InvalidArgument);
  EXPECT_THROW(SpectralDistribution({400, 410}, {1, std::nan("")}), InvalidArgument);
  EXPECT_THROW(SpectralDistribution({}, {}), InvalidArgument);
}

TEST(SpectralDistribution, AlignedKeepsValuesAtCommonWavelengths) {
  const SpectralDistribution sd({380, 390, 400, 410, 420, 430, 440}, {1, 2, 4, 8, 16, 32, 64}, "x");
  const auto aligned = sd.aligned({360, 460, 5});
  EXPECT_EQ(aligned.size(), 21u);
  EXPECT_EQ(aligned(400), 4.0);
  EXPECT_EQ(aligned.values().front(), 1.0);  // constant extrapolation
  EXPECT_EQ(aligned.values().back(), 64.0);
  ASSERT_TRUE(aligned.shape().has_value());
  EXPECT_EQ(aligned.shape()->interval_nm, 5.0);
}

}  // namespace
}  // namespace specshade
