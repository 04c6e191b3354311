// Correlated colour temperature against published values and the blackbody itself.
#include <gtest/gtest.h>

#include "spectral/blackbody.hpp"
#include "spectral/colour/cct.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {
namespace {

TEST(CCT, BlackbodyHasItsOwnTemperatureAndZeroDuv) {
  for (double t : {1500.0, 2856.0, 4000.0, 6504.0, 10000.0, 25000.0}) {
    const auto cct = sd_to_CCT(sd_blackbody(t, {360, 830, 1}));
    EXPECT_NEAR(cct.cct_kelvin / t, 1.0, 1e-6) << t;
    EXPECT_NEAR(cct.Duv, 0.0, 1e-7) << t;
  }
}

// CIE 015:2018 Table 5 / ISO/CIE 11664-2: A is a Planckian radiator at 2856 K (on the
// c2 = 1.4388e-2 scale: 2848 K · 1.4388/1.435 = 2855.5 K); D65's CCT is about 6504 K.
TEST(CCT, StandardIlluminants) {
  EXPECT_NEAR(sd_to_CCT(illuminant("A")).cct_kelvin, 2856.0, 1.5);
  EXPECT_NEAR(std::abs(sd_to_CCT(illuminant("A")).Duv), 0.0, 1e-5);
  EXPECT_NEAR(sd_to_CCT(illuminant("D65")).cct_kelvin, 6504.0, 2.0);
  EXPECT_GT(sd_to_CCT(illuminant("D65")).Duv, 0.0);  // daylight lies above the locus (+0.0032)
}

// CIE 015:2018 Table 10.1 lists the CCTs of F1-F12 to 10 K: 6430, 4230, 3450, 2940, 6350,
// 4150, 6500, 5000, 4150, 5000, 4000, 3000 K. Here the lamps' 5 nm tables are interpolated
// linearly to 1 nm over 360-830 nm, which moves F1 and F7 by about 5 K (6425, 6490 K).
TEST(CCT, FluorescentLamps) {
  const std::pair<const char*, double> lamps[] = {{"F1", 6430}, {"F2", 4230}, {"F3", 3450}, {"F4", 2940},
                                                  {"F7", 6500}, {"F11", 4000}, {"F12", 3000}};
  for (const auto& [name, kelvin] : lamps) EXPECT_NEAR(sd_to_CCT(illuminant(name)).cct_kelvin, kelvin, 10.0) << name;
}

TEST(CCT, DuvSignFollowsTheLocus) {
  const Eigen::Vector2d on = planckian_uv(4000.0);
  // Convert (u, v) with an offset in v back to xy: x = 3u / (2u − 8v + 4), y = 2v / (2u − 8v + 4).
  auto to_xy = [](Eigen::Vector2d uv) { const double d = 2 * uv.x() - 8 * uv.y() + 4; return Eigen::Vector2d{3 * uv.x() / d, 2 * uv.y() / d}; };
  EXPECT_GT(xy_to_CCT(to_xy(on + Eigen::Vector2d{0, 0.01})).Duv, 0.0);
  EXPECT_LT(xy_to_CCT(to_xy(on - Eigen::Vector2d{0, 0.01})).Duv, 0.0);
}

}  // namespace
}  // namespace specshade
