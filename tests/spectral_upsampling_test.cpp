// Spectral upsampling (spectral/upsampling/): round trips RGB -> spectrum -> RGB in the
// convention of upsampling_space.hpp (issue 14), bounds, the near-black infrared check, the
// coverage of the wide-gamut cubes, and the published properties of the baselines.

#include "spectral/upsampling/upsampling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "spectral/colour/colour_difference.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/errors.hpp"
#include "spectral/upsampling/jakob2019.hpp"
#include "spectral/upsampling/mallett2019.hpp"
#include "spectral/upsampling/smits1999.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace specshade {
namespace {


Eigen::VectorXd jakob_values(const Eigen::Vector3d& c) {
  const std::vector<double> nodes = kUpsamplingShape.wavelengths_nm();
  std::vector<double> v(nodes.size());
  jakob2019_evaluate(c, nodes, v);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::VectorXd values_of(const SpectralDistribution& sd) {
  return Eigen::Map<const Eigen::VectorXd>(sd.values().data(), static_cast<Eigen::Index>(sd.size()));
}

// ΔE00 between rgb and the colour of reflectance, both in space's convention.
double round_trip_dE00(const UpsamplingSpace& space, const Eigen::Vector3d& rgb, const Eigen::VectorXd& reflectance) {
  const Eigen::Vector3d target = space.Lab_of_XYZ(space.XYZ_of_RGB(rgb));
  const Eigen::Vector3d back = space.Lab_of_XYZ(space.XYZ_of_reflectance(reflectance));
  return delta_E_CIE2000(target, back);
}

std::vector<Eigen::Vector3d> cube_grid(int n) {
  std::vector<Eigen::Vector3d> grid;
  for (int r = 0; r < n; ++r)
    for (int g = 0; g < n; ++g)
      for (int b = 0; b < n; ++b) grid.emplace_back(r / double(n - 1), g / double(n - 1), b / double(n - 1));
  return grid;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const std::size_t at = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * double(v.size())) - 1));
  return v[at];
}

TEST(SpectralUpsampling, ConventionWhiteIsExactlyOneOneOne) {
  for (const std::string& name : upsampling_space_names()) {
    const UpsamplingSpace& space = upsampling_space(name);
    EXPECT_NEAR(space.white_XYZ.y(), 1.0, 1e-14) << name;
    const Eigen::Vector3d white = space.RGB_of_reflectance(Eigen::VectorXd::Ones(471));
    EXPECT_NEAR((white - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff(), 0.0, 1e-12) << name;
    // The integrated white is near the space's nominal white: CIE 015:2018 Table 11.3 gives
    // D65 (0.31272, 0.32903) for the 2° observer; ACEScg's daylight spectrum lands within
    // 2e-4 of the ACES white (0.32168, 0.33767).
    const Eigen::Vector2d xy = XYZ_to_xy(space.white_XYZ);
    if (name == "acescg")
      EXPECT_NEAR((xy - space.rgb_space->white_xy).norm(), 0.0, 2e-4) << name;
    else
      EXPECT_NEAR((xy - Eigen::Vector2d(0.31272, 0.32903)).norm(), 0.0, 1e-5) << name;
  }
  EXPECT_THROW(upsampling_space("adobe-rgb"), InvalidArgument);
}

TEST(SpectralUpsampling, SigmoidIsBoundedAndStable) {
  EXPECT_DOUBLE_EQ(jakob2019_sigmoid(0.0), 0.5);
  // S(-x) = 1 - S(x) (S - 1/2 is odd); S(-1e4) = 1 / (2 s (s + 1e4)) ≈ 2.5e-9.
  EXPECT_NEAR(jakob2019_sigmoid(-3.0), 1.0 - jakob2019_sigmoid(3.0), 1e-15);
  EXPECT_NEAR(jakob2019_sigmoid(-1e4), 2.5e-9, 1e-15);
  EXPECT_GT(jakob2019_sigmoid(-1e8), 0.0);
  EXPECT_LE(jakob2019_sigmoid(1e8), 1.0);
}

// The 33³ grid of the whole sRGB cube (black and white included): table lookup alone, and
// with the Newton refinement (issue 14's goal: max ΔE00 <= 1e-3 with refinement), and the
// infrared regulariser's cost on that grid (the same refinement without it).
TEST(SpectralUpsampling, Jakob2019RoundTripsTheSrgbCube) {
  const auto start = std::chrono::steady_clock::now();
  const Jakob2019Table& table = jakob2019_table("srgb");
  const double generation_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const UpsamplingSpace& space = table.space();
  std::vector<double> interpolated, refined, unregularised;
  double min_R = 1.0, max_R = 0.0;
  for (const Eigen::Vector3d& rgb : cube_grid(33)) {
    const Eigen::Vector3d c = table.coefficients(rgb);
    interpolated.push_back(round_trip_dE00(space, rgb, jakob_values(c)));
    const Eigen::VectorXd R = jakob_values(jakob2019_coefficients(rgb, "srgb"));
    refined.push_back(round_trip_dE00(space, rgb, R));
    unregularised.push_back(round_trip_dE00(space, rgb, jakob_values(jakob2019_refine_from_table(table, rgb, 0.0).coefficients)));
    min_R = std::min(min_R, R.minCoeff());
    max_R = std::max(max_R, R.maxCoeff());
  }
  const double max_refined = *std::max_element(refined.begin(), refined.end());
  std::printf("jakob2019 srgb res %d (table ready in %.2f s; worst unbounded node fit dE76 %.3g): 33^3 grid dE00 "
              "interpolated max %.4g p99 %.4g; refined max %.3g p99 %.3g; refined without the infrared "
              "regulariser max %.3g p99 %.3g\n",
              table.options().resolution, generation_s, table.max_node_delta_E76(),
              *std::max_element(interpolated.begin(), interpolated.end()), percentile(interpolated, 0.99), max_refined,
              percentile(refined, 0.99), *std::max_element(unregularised.begin(), unregularised.end()),
              percentile(unregularised, 0.99));
  EXPECT_LE(max_refined, 1e-3);
  EXPECT_LE(*std::max_element(unregularised.begin(), unregularised.end()), 1e-3);
  // Interpolation alone does not reach the goal (why the refinement exists).
  EXPECT_GT(*std::max_element(interpolated.begin(), interpolated.end()), 1e-3);
  EXPECT_GE(min_R, 0.0);
  EXPECT_LE(max_R, 1.0);
}

// Issue 14: for inputs with every channel <= 0.05, R above 730 nm stays <= 2 × its maximum over
// 400-700 nm. Without the regulariser the exact fit breaks this (by 30 × near (0.015, 0.01,
// 0.01)); with it the bound holds at a colour error measured here.
TEST(SpectralUpsampling, Jakob2019NearBlackInfraredStaysBounded) {
  const Jakob2019Table& table = jakob2019_table("srgb");
  const UpsamplingSpace& space = table.space();
  auto infrared_ratio = [](const SpectralDistribution& sd) {
    double visible = 0.0, infrared = 0.0;
    for (std::size_t i = 0; i < sd.size(); ++i) {
      const double nm = sd.wavelengths_nm()[i];
      if (nm >= 400.0 && nm <= 700.0) visible = std::max(visible, sd.values()[i]);
      if (nm > 730.0) infrared = std::max(infrared, sd.values()[i]);
    }
    return infrared / visible;
  };
  double worst_ratio = 0.0, worst_unregularised_ratio = 0.0, max_cost = 0.0;
  std::vector<double> costs;
  Eigen::Vector3d worst_cost_rgb = Eigen::Vector3d::Zero();
  const int n = 11;
  for (int r = 0; r < n; ++r)
    for (int g = 0; g < n; ++g)
      for (int b = 0; b < n; ++b) {
        const Eigen::Vector3d rgb = 0.05 * Eigen::Vector3d(r, g, b) / double(n - 1);
        if (rgb.maxCoeff() == 0.0) continue;
        const SpectralDistribution sd = rgb_to_spectrum(rgb, "srgb", UpsamplingMethod::Jakob2019);
        worst_ratio = std::max(worst_ratio, infrared_ratio(sd));
        const double cost = round_trip_dE00(space, rgb, values_of(sd));
        costs.push_back(cost);
        if (cost > max_cost) {
          max_cost = cost;
          worst_cost_rgb = rgb;
        }
        const Eigen::Vector3d exact = jakob2019_refine_from_table(table, rgb, 0.0).coefficients;
        const std::vector<double> nodes = kUpsamplingShape.wavelengths_nm();
        std::vector<double> v(nodes.size());
        jakob2019_evaluate(exact, nodes, v);
        worst_unregularised_ratio = std::max(worst_unregularised_ratio, infrared_ratio(SpectralDistribution(nodes, v)));
      }
  const double bound_share =
      double(std::count_if(costs.begin(), costs.end(), [](double d) { return d > 1e-3; })) / double(costs.size());
  std::printf("near-black 11^3 grid over [0, 0.05]^3: max R(>730 nm) / max R(400-700 nm) %.3f with the regulariser, "
              "%.3g without; its cost: dE00 max %.3g at (%.3f, %.3f, %.3f), p99 %.3g, %.1f %% of inputs above 1e-3\n",
              worst_ratio, worst_unregularised_ratio, max_cost, worst_cost_rgb[0], worst_cost_rgb[1], worst_cost_rgb[2],
              percentile(costs, 0.99), 100.0 * bound_share);
  EXPECT_LE(worst_ratio, 2.0);
  EXPECT_GT(worst_unregularised_ratio, 2.0);  // the problem the regulariser solves exists
}

// The share of the Rec.2020, ACEScg and Display P3 cubes (17³ grids) that bounded reflectances
// of this family reach within ΔE00 1e-3 (issue 14: "report the share"). Values measured with
// this implementation (printed: rec2020 85.89 %, acescg 76.31 %, display-p3 98.31 %, with the
// default table); asserted with a margin of about 1 %.
TEST(SpectralUpsampling, Jakob2019WideGamutCoverage) {
  struct Expected {
    const char* space;
    double minimum_share;
  };
  for (const Expected& e : {Expected{"rec2020", 0.85}, Expected{"acescg", 0.755},
                            Expected{"display-p3", 0.97}}) {
    const UpsamplingSpace& space = upsampling_space(e.space);
    std::size_t reached = 0, total = 0;
    double worst = 0.0;
    for (const Eigen::Vector3d& rgb : cube_grid(17)) {
      const double d = round_trip_dE00(space, rgb, jakob_values(jakob2019_coefficients(rgb, e.space)));
      reached += d <= 1e-3 ? 1 : 0;
      ++total;
      worst = std::max(worst, d);
    }
    const double share = double(reached) / double(total);
    std::printf("jakob2019 %s: %.2f %% of the 17^3 grid within dE00 1e-3 (worst %.3g)\n", e.space, 100.0 * share, worst);
    EXPECT_GE(share, e.minimum_share) << e.space;
  }
}

TEST(SpectralUpsampling, Jakob2019RefinementReachesAKnownHardInput) {
  // pbrt-v4's table misses Rec.2020 (0.786, 0.103, 0.124) by 0.02-0.03 in linear RGB (issue 14).
  const UpsamplingSpace& space = upsampling_space("rec2020");
  const Eigen::Vector3d rgb(0.786, 0.103, 0.124);
  const Eigen::VectorXd R = jakob_values(jakob2019_coefficients(rgb, "rec2020"));
  const Eigen::Vector3d back = space.RGB_of_reflectance(R);
  std::printf("rec2020 (0.786, 0.103, 0.124) -> (%.6f, %.6f, %.6f), dE00 %.3g\n", back[0], back[1], back[2],
              round_trip_dE00(space, rgb, R));
  EXPECT_LE((back - rgb).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(SpectralUpsampling, Mallett2019BasisSumsToOneAndWhiteIsOne) {
  const MultiSpectralDistributions& basis = mallett2019_basis();
  ASSERT_EQ(basis.channel_count(), 3u);
  EXPECT_EQ(basis.wavelengths_nm().front(), 380.0);
  EXPECT_EQ(basis.wavelengths_nm().back(), 780.0);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < basis.values().rows(); ++i) worst = std::max(worst, std::abs(basis.values().row(i).sum() - 1.0));
  // Mallett & Yuksel 2019: the three bases sum to 1. As published (colour-science's table,
  // every digit) they do to 1e-5: the largest deviation is -9.98e-6 at 780 nm.
  EXPECT_LE(worst, 1e-5);
  EXPECT_GE(basis.values().minCoeff(), 0.0);
  EXPECT_LE(basis.values().maxCoeff(), 1.0);
  const SpectralDistribution white = mallett2019_spectrum(Eigen::Vector3d::Ones());
  for (double v : white.values()) EXPECT_NEAR(v, 1.0, 1e-5);
  // Linear in RGB: (0.2, 0.5, 0.7) is 0.2 red + 0.5 green + 0.7 blue.
  const SpectralDistribution mix = mallett2019_spectrum(Eigen::Vector3d(0.2, 0.5, 0.7));
  const SpectralDistribution red = mallett2019_spectrum(Eigen::Vector3d(1, 0, 0));
  const SpectralDistribution green = mallett2019_spectrum(Eigen::Vector3d(0, 1, 0));
  const SpectralDistribution blue = mallett2019_spectrum(Eigen::Vector3d(0, 0, 1));
  for (std::size_t i = 0; i < mix.size(); ++i)
    EXPECT_NEAR(mix.values()[i], 0.2 * red.values()[i] + 0.5 * green.values()[i] + 0.7 * blue.values()[i], 1e-12);
  // Its round trip in this project's convention (the bases were fitted elsewhere): printed.
  const UpsamplingSpace& space = upsampling_space("srgb");
  std::vector<double> dE;
  for (const Eigen::Vector3d& rgb : cube_grid(9)) dE.push_back(round_trip_dE00(space, rgb, values_of(mallett2019_spectrum(rgb))));
  std::printf("mallett2019 round trip, 9^3 sRGB grid: dE00 max %.3g p99 %.3g\n",
              *std::max_element(dE.begin(), dE.end()), percentile(dE, 0.99));
  // Measured 0.0668 (the bases were optimised at 5 nm over 380-780 nm, not in this convention).
  EXPECT_LE(*std::max_element(dE.begin(), dE.end()), 0.08);
}

TEST(SpectralUpsampling, Smits1999WhiteIsOneAndGreyIsScaledWhite) {
  const MultiSpectralDistributions& basis = smits1999_basis();
  ASSERT_EQ(basis.channel_count(), 7u);
  ASSERT_EQ(basis.size(), 10u);
  // Smits 1999 Table 1: the white basis is 1 to within 8e-4 (0.9992 at 531 nm).
  const SpectralDistribution white = smits1999_spectrum(Eigen::Vector3d::Ones());
  for (double v : white.values()) {
    EXPECT_GE(v, 0.9992 - 1e-12);
    EXPECT_LE(v, 1.0);
  }
  const SpectralDistribution grey = smits1999_spectrum(Eigen::Vector3d::Constant(0.5));
  for (std::size_t i = 0; i < grey.size(); ++i) EXPECT_NEAR(grey.values()[i], 0.5 * white.values()[i], 1e-15);
  // A primary is its basis: red (1, 0, 0) is red (1.0149 at 644-720 nm, 0 at 455-569 nm).
  const SpectralDistribution red = smits1999_spectrum(Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(red(700.0), 1.0149, 1e-12);
  EXPECT_NEAR(red(500.0), 0.0, 1e-12);
  // Yellow (1, 1, 0): the yellow basis (0.0001 at 380 nm; 1.0000 at 531.1 and 568.9 nm).
  const SpectralDistribution yellow = smits1999_spectrum(Eigen::Vector3d(1, 1, 0));
  EXPECT_NEAR(yellow(380.0), 0.0001, 1e-12);
  EXPECT_NEAR(yellow(550.0), 1.0, 1e-12);
}

TEST(SpectralUpsampling, MethodNamesAndErrors) {
  EXPECT_EQ(parse_upsampling_method("jakob2019"), UpsamplingMethod::Jakob2019);
  EXPECT_EQ(parse_upsampling_method("Mallett2019"), UpsamplingMethod::Mallett2019);
  EXPECT_EQ(parse_upsampling_method("SMITS1999"), UpsamplingMethod::Smits1999);
  EXPECT_EQ(to_string(UpsamplingMethod::Jakob2019), "jakob2019");
  EXPECT_EQ(to_string(UpsamplingMethod::Mallett2019), "mallett2019");
  EXPECT_EQ(to_string(UpsamplingMethod::Smits1999), "smits1999");
  EXPECT_EQ(upsampling_method_names(), "jakob2019, mallett2019 or smits1999");
  EXPECT_THROW(parse_upsampling_method("pbrt"), InvalidArgument);
  for (const UpsamplingMethod m : {UpsamplingMethod::Jakob2019, UpsamplingMethod::Mallett2019, UpsamplingMethod::Smits1999}) {
    EXPECT_THROW(rgb_to_spectrum(Eigen::Vector3d(0.5, 1.01, 0.5), "srgb", m), InvalidArgument);
    EXPECT_THROW(rgb_to_spectrum(Eigen::Vector3d(-0.01, 0.5, 0.5), "srgb", m), InvalidArgument);
    EXPECT_THROW(rgb_to_spectrum(Eigen::Vector3d(std::nan(""), 0.5, 0.5), "srgb", m), InvalidArgument);
    EXPECT_THROW(rgb_to_spectrum(Eigen::Vector3d(0.5, 0.5, 0.5), "adobe-rgb", m), InvalidArgument);
  }
  EXPECT_THROW(rgb_to_spectrum(Eigen::Vector3d(0.5, 0.5, 0.5), "rec2020", UpsamplingMethod::Mallett2019), InvalidArgument);
  EXPECT_THROW(rgb_to_spectrum(Eigen::Vector3d(0.5, 0.5, 0.5), "acescg", UpsamplingMethod::Smits1999), InvalidArgument);
  Jakob2019Options tiny;
  tiny.resolution = 2;
  EXPECT_THROW(Jakob2019Table(upsampling_space("srgb"), tiny), InvalidArgument);
}

TEST(SpectralUpsampling, BatchFormLabelsAndShape) {
  const std::vector<Eigen::Vector3d> rgb{{0.25, 0.5, 0.75}, {1, 0, 0}};
  const MultiSpectralDistributions spectra = rgb_to_spectra(rgb, "srgb", UpsamplingMethod::Jakob2019);
  ASSERT_EQ(spectra.channel_count(), 2u);
  EXPECT_EQ(spectra.labels()[0], "0.25,0.5,0.75");
  EXPECT_EQ(spectra.labels()[1], "1,0,0");
  EXPECT_EQ(spectra.size(), 471u);
  EXPECT_EQ(spectra.wavelengths_nm().front(), 360.0);
  EXPECT_EQ(spectra.wavelengths_nm().back(), 830.0);
  const SpectralDistribution one = rgb_to_spectrum(rgb[0], "srgb", UpsamplingMethod::Jakob2019);
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(spectra.values()(static_cast<Eigen::Index>(i), 0), one.values()[i]);
  const MultiSpectralDistributions named = rgb_to_spectra(rgb, "srgb", UpsamplingMethod::Smits1999, {"a", "b"});
  EXPECT_EQ(named.labels(), (std::vector<std::string>{"a", "b"}));
  EXPECT_THROW(rgb_to_spectra(rgb, "srgb", UpsamplingMethod::Smits1999, {"a"}), InvalidArgument);
  EXPECT_THROW(rgb_to_spectra({}, "srgb", UpsamplingMethod::Smits1999), InvalidArgument);
}

}  // namespace
}  // namespace specshade
