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
    EXPECT_NEAR(space.white_XYZ.y(), 1.0, 1e-15) << name;
    const Eigen::Vector3d white = space.RGB_of_reflectance(Eigen::VectorXd::Ones(471));
    EXPECT_NEAR((white - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff(), 0.0, 1e-12) << name;
    // The integrated white is within 1e-3 in xy of the space's nominal white (D65 at 5 nm
    // interpolated to 1 nm is (0.31272, 0.32903); CIE 015:2018 Table 11.3 gives 0.31272, 0.32903).
    const Eigen::Vector2d xy = XYZ_to_xy(space.white_XYZ);
    EXPECT_NEAR((xy - space.rgb_space->white_xy).norm(), 0.0, 1e-3) << name;
  }
  EXPECT_THROW(upsampling_space("adobe-rgb"), InvalidArgument);
}

TEST(SpectralUpsampling, SigmoidIsBoundedAndStable) {
  EXPECT_DOUBLE_EQ(jakob2019_sigmoid(0.0), 0.5);
  // S(-x) = 1 - S(x) (eq. (3) is odd about 1/2); S(-1e4) = 1 / (2 s (s + 1e4)) ≈ 2.5e-9.
  EXPECT_NEAR(jakob2019_sigmoid(-3.0), 1.0 - jakob2019_sigmoid(3.0), 1e-15);
  EXPECT_NEAR(jakob2019_sigmoid(-1e4), 2.5e-9, 1e-15);
  EXPECT_GT(jakob2019_sigmoid(-1e8), 0.0);
  EXPECT_LE(jakob2019_sigmoid(1e8), 1.0);
}

// The 33³ grid of the whole sRGB cube (black and white included): table lookup alone, and
// with the Newton refinement (issue 14's goal: max ΔE00 <= 1e-3 with refinement).
TEST(SpectralUpsampling, Jakob2019RoundTripsTheSrgbCube) {
  const auto start = std::chrono::steady_clock::now();
  const Jakob2019Table& table = jakob2019_table("srgb");
  const double generation_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const UpsamplingSpace& space = table.space();
  std::vector<double> interpolated, refined;
  double min_R = 1.0, max_R = 0.0;
  for (const Eigen::Vector3d& rgb : cube_grid(33)) {
    const Eigen::Vector3d c = table.coefficients(rgb);
    interpolated.push_back(round_trip_dE00(space, rgb, jakob_values(c)));
    const Eigen::VectorXd R = jakob_values(jakob2019_refine(space, rgb, c).coefficients);
    refined.push_back(round_trip_dE00(space, rgb, R));
    min_R = std::min(min_R, R.minCoeff());
    max_R = std::max(max_R, R.maxCoeff());
  }
  std::printf("jakob2019 srgb res %d (generated in %.2f s; worst node fit dE76 %.3g): 33^3 grid dE00 "
              "interpolated max %.4g p99 %.4g; refined max %.3g p99 %.3g\n",
              table.options().resolution, generation_s, table.max_node_delta_E76(),
              *std::max_element(interpolated.begin(), interpolated.end()), percentile(interpolated, 0.99),
              *std::max_element(refined.begin(), refined.end()), percentile(refined, 0.99));
  EXPECT_LE(*std::max_element(refined.begin(), refined.end()), 1e-3);
  EXPECT_GE(min_R, 0.0);
  EXPECT_LE(max_R, 1.0);
}

}  // namespace
}  // namespace specshade
