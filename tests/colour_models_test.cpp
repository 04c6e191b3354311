#include "spectral/colour/colour_models.hpp"

#include <gtest/gtest.h>

#include "expect_eigen.hpp"

#include <cmath>
#include <vector>

#include "spectral/errors.hpp"

namespace specshade {
namespace {

using test_support::expect_near3;

void expect_near2(const Eigen::Vector2d& actual, const Eigen::Vector2d& expected, double tolerance) {
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

// colour-science's XYZ_to_Lab test colours (colour/models/tests/test_cie_lab.py).
const Eigen::Vector3d kXYZ_1(0.20654008, 0.12197225, 0.05136952);
const Eigen::Vector3d kXYZ_2(0.14222010, 0.23042768, 0.10495772);
const Eigen::Vector3d kXYZ_3(0.07818780, 0.06157201, 0.28099326);

TEST(ColourModels, XYZToLabMatchesColourScienceUnderD65) {
  // colour-science test_cie_lab.py, default illuminant D65 xy (0.3127, 0.3290) at Y = 1.
  const Eigen::Vector3d white = xy_to_XYZ(D65_xy());
  expect_near3(XYZ_to_Lab(kXYZ_1, white), Eigen::Vector3d(41.52787529, 52.63858304, 26.92317922), 1e-7);
  expect_near3(XYZ_to_Lab(kXYZ_2, white), Eigen::Vector3d(55.11636304, -41.08791787, 30.91825778), 1e-7);
  expect_near3(XYZ_to_Lab(kXYZ_3, white), Eigen::Vector3d(29.80565520, 20.01830466, -48.34913874), 1e-7);
}

TEST(ColourModels, XYZToLabMatchesColourScienceUnderAAndD50) {
  // colour-science test_cie_lab.py: illuminant A xy (0.44757, 0.40745), D50 xy (0.34570, 0.35850).
  expect_near3(XYZ_to_Lab(kXYZ_1, xy_to_XYZ(Eigen::Vector2d(0.44757, 0.40745))),
               Eigen::Vector3d(41.52787529, 38.48089305, -5.73295122), 1e-7);
  expect_near3(XYZ_to_Lab(kXYZ_1, xy_to_XYZ(Eigen::Vector2d(0.34570, 0.35850))),
               Eigen::Vector3d(41.52787529, 51.19354174, 19.91843098), 1e-7);
}

TEST(ColourModels, LabToXYZMatchesColourScience) {
  // colour-science test_cie_lab.py, TestLab_to_XYZ.
  const Eigen::Vector3d d65 = xy_to_XYZ(D65_xy());
  expect_near3(Lab_to_XYZ(Eigen::Vector3d(41.52787529, 52.63858304, 26.92317922), d65), kXYZ_1, 1e-8);
  expect_near3(Lab_to_XYZ(Eigen::Vector3d(55.11636304, -41.08791787, 30.91825778), d65), kXYZ_2, 1e-8);
  expect_near3(Lab_to_XYZ(Eigen::Vector3d(29.80565520, 20.01830466, -48.34913874), d65), kXYZ_3, 1e-8);
  expect_near3(Lab_to_XYZ(Eigen::Vector3d(41.52787529, 38.48089305, -5.73295122),
                          xy_to_XYZ(Eigen::Vector2d(0.44757, 0.40745))),
               kXYZ_1, 1e-8);
}

TEST(ColourModels, LabUsesExactCIEConstants) {
  // CIE 015:2018: epsilon = 216/24389, kappa = 24389/27 (not the rounded 0.008856 / 903.3).
  EXPECT_DOUBLE_EQ(kCIE_epsilon, 0.008856451679035631);
  EXPECT_DOUBLE_EQ(kCIE_kappa, 903.2962962962963);
  // Both branches of f meet at t = epsilon where L* = kappa * epsilon = 8.
  const Eigen::Vector3d white(0.95047, 1.0, 1.08883);
  const double L_at_epsilon = XYZ_to_Lab(Eigen::Vector3d(0.5, kCIE_epsilon, 0.5), white).x();
  EXPECT_NEAR(L_at_epsilon, 8.0, 1e-12);
  const double L_just_above = XYZ_to_Lab(Eigen::Vector3d(0.5, kCIE_epsilon * (1.0 + 1e-12), 0.5), white).x();
  EXPECT_NEAR(L_just_above, 8.0, 1e-9);
  // Linear segment: L* = kappa Y / Yn below epsilon.
  EXPECT_NEAR(XYZ_to_Lab(Eigen::Vector3d(0.004, 0.005, 0.006), white).x(), kCIE_kappa * 0.005, 1e-12);
}

TEST(ColourModels, LabOfTheWhiteIsExactly100_0_0) {
  for (const Eigen::Vector3d& white : {Eigen::Vector3d(0.95047, 1.0, 1.08883), Eigen::Vector3d(96.422, 100.0, 82.521),
                                       xy_to_XYZ(Eigen::Vector2d(0.44757, 0.40745), 1.0)}) {
    const Eigen::Vector3d Lab = XYZ_to_Lab(white, white);
    EXPECT_EQ(Lab.x(), 100.0);
    EXPECT_EQ(Lab.y(), 0.0);
    EXPECT_EQ(Lab.z(), 0.0);
  }
  // And black to L* = 0 (linear segment: 116 * 16/116 - 16).
  expect_near3(XYZ_to_Lab(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.95047, 1.0, 1.08883)), Eigen::Vector3d::Zero(),
               1e-12);
}

TEST(ColourModels, LabOfNegativeYUsesTheLinearSegment) {
  const Eigen::Vector3d white(0.95047, 1.0, 1.08883);
  const Eigen::Vector3d XYZ(-0.02, -0.01, 0.03);
  const Eigen::Vector3d Lab = XYZ_to_Lab(XYZ, white);
  ASSERT_TRUE(Lab.allFinite());
  EXPECT_NEAR(Lab.x(), kCIE_kappa * -0.01, 1e-12);  // L* = kappa Y / Yn, negative
  // a* = 500 (f(X/Xn) - f(Y/Yn)) with both on the linear segment = 500 kappa/116 (X/Xn - Y/Yn).
  EXPECT_NEAR(Lab.y(), 500.0 * kCIE_kappa / 116.0 * (-0.02 / 0.95047 + 0.01), 1e-10);
  expect_near3(Lab_to_XYZ(Lab, white), XYZ, 1e-15);
}

TEST(ColourModels, LabRoundTrips) {
  const Eigen::Vector3d white(95.047, 100.0, 108.883);
  const std::vector<Eigen::Vector3d> colours = {
      {20.654008, 12.197225, 5.136952}, {0.1, 0.2, 0.3},       {95.047, 100.0, 108.883}, {150.0, 120.0, 10.0},
      {0.0, 0.0, 0.0},                  {-1.0, -0.5, -2.0},    {0.5, 0.885645, 0.9},      {60.0, 0.0, 80.0}};
  for (const Eigen::Vector3d& XYZ : colours) {
    const Eigen::Vector3d back = Lab_to_XYZ(XYZ_to_Lab(XYZ, white), white);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], XYZ[i], 1e-12 * std::max(1.0, std::abs(XYZ[i])));
  }
}

TEST(ColourModels, LabRejectsInvalidWhiteAndNonFiniteInput) {
  EXPECT_THROW(XYZ_to_Lab(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(0.95, 0.0, 1.08)), InvalidArgument);
  EXPECT_THROW(XYZ_to_Lab(Eigen::Vector3d(NAN, 0.5, 0.5), Eigen::Vector3d(0.95, 1.0, 1.08)), InvalidArgument);
  EXPECT_THROW(Lab_to_XYZ(Eigen::Vector3d(50, INFINITY, 0), Eigen::Vector3d(0.95, 1.0, 1.08)), InvalidArgument);
}

TEST(ColourModels, LabToLCHabMatchesColourScience) {
  // colour-science colour/models/tests/test_common.py, Jab_to_JCh / JCh_to_Jab.
  expect_near3(Lab_to_LCHab(Eigen::Vector3d(41.52787529, 52.63858304, 26.92317922)),
               Eigen::Vector3d(41.52787529, 59.12425901, 27.08848784), 1e-7);
  expect_near3(Lab_to_LCHab(Eigen::Vector3d(55.11636304, -41.08791787, 30.91825778)),
               Eigen::Vector3d(55.11636304, 51.42135412, 143.03889556), 1e-7);
  expect_near3(Lab_to_LCHab(Eigen::Vector3d(29.80565520, 20.01830466, -48.34913874)),
               Eigen::Vector3d(29.80565520, 52.32945383, 292.49133666), 1e-7);
  expect_near3(LCHab_to_Lab(Eigen::Vector3d(29.80565520, 52.32945383, 292.49133666)),
               Eigen::Vector3d(29.80565520, 20.01830466, -48.34913874), 1e-7);
}

TEST(ColourModels, LCHabHueIsInZeroTo360) {
  // Achromatic, including negative zeros: h = +0.
  for (const Eigen::Vector3d& Lab : {Eigen::Vector3d(50, 0.0, 0.0), Eigen::Vector3d(50, -0.0, -0.0),
                                     Eigen::Vector3d(50, -0.0, 0.0), Eigen::Vector3d(50, 1.0, -0.0)}) {
    const double h = Lab_to_LCHab(Lab).z();
    EXPECT_EQ(h, 0.0);
    EXPECT_FALSE(std::signbit(h));
  }
  // A hue just below 0 wraps to just below 360, never to 360 itself.
  const double h_tiny = Lab_to_LCHab(Eigen::Vector3d(50, 1.0, -1e-17)).z();
  EXPECT_GE(h_tiny, 0.0);
  EXPECT_LT(h_tiny, 360.0);
  EXPECT_NEAR(Lab_to_LCHab(Eigen::Vector3d(50, 0.0, -3.0)).z(), 270.0, 1e-12);
  EXPECT_NEAR(Lab_to_LCHab(Eigen::Vector3d(50, -3.0, 0.0)).z(), 180.0, 1e-12);
}

TEST(ColourModels, LCHabRoundTrips) {
  for (double h = -720.0; h <= 720.0; h += 17.5) {
    const Eigen::Vector3d LCh(40.0, 33.0, h);
    const Eigen::Vector3d back = Lab_to_LCHab(LCHab_to_Lab(LCh));
    EXPECT_NEAR(back.y(), 33.0, 1e-12);
    const double expected_h = std::fmod(std::fmod(h, 360.0) + 360.0, 360.0);
    EXPECT_NEAR(std::remainder(back.z() - expected_h, 360.0), 0.0, 1e-10) << h;
    EXPECT_GE(back.z(), 0.0);
    EXPECT_LT(back.z(), 360.0);
  }
}

TEST(ColourModels, XYZToxyYMatchesColourScience) {
  // colour-science colour/models/tests/test_cie_xyy.py.
  expect_near3(XYZ_to_xyY(kXYZ_1), Eigen::Vector3d(0.54369557, 0.32107944, 0.12197225), 1e-8);
  expect_near3(XYZ_to_xyY(kXYZ_2), Eigen::Vector3d(0.29777735, 0.48246446, 0.23042768), 1e-8);
  expect_near3(xyY_to_XYZ(Eigen::Vector3d(0.54369557, 0.32107944, 0.12197225)), kXYZ_1, 1e-8);
}

TEST(ColourModels, BlackChromaticityIsTheDocumentedFallback) {
  const Eigen::Vector3d black = Eigen::Vector3d::Zero();
  expect_near2(XYZ_to_xy(black), Eigen::Vector2d(0.3127, 0.3290), 0.0);
  const Eigen::Vector2d e(1.0 / 3.0, 1.0 / 3.0);
  expect_near2(XYZ_to_xy(black, e), e, 0.0);
  expect_near3(XYZ_to_xyY(black, e), Eigen::Vector3d(1.0 / 3.0, 1.0 / 3.0, 0.0), 0.0);
  // X + Y + Z = 0 without being black is reported the same way.
  expect_near2(XYZ_to_xy(Eigen::Vector3d(1.0, -1.0, 0.0), e), e, 0.0);
  // uv of black: the fallback's uv.
  expect_near2(XYZ_to_UCS_uv(black), xy_to_UCS_uv(D65_xy()), 0.0);
  expect_near2(XYZ_to_Luv_uv(black, e), xy_to_Luv_uv(e), 0.0);
}

TEST(ColourModels, xyYWithZeroyKeepsY) {
  // colour-science's convention: X = Z = 0 when y = 0.
  expect_near3(xyY_to_XYZ(Eigen::Vector3d(0.3, 0.0, 0.5)), Eigen::Vector3d(0.0, 0.5, 0.0), 0.0);
}

TEST(ColourModels, xyRoundTrips) {
  for (const Eigen::Vector3d& XYZ : {kXYZ_1, kXYZ_2, kXYZ_3, Eigen::Vector3d(95.047, 100.0, 108.883)}) {
    const Eigen::Vector3d back = xy_to_XYZ(XYZ_to_xy(XYZ), XYZ.y());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], XYZ[i], 1e-14 * std::max(1.0, XYZ[i]));
  }
  expect_near3(xy_to_XYZ(D65_xy()), Eigen::Vector3d(0.3127 / 0.3290, 1.0, (1.0 - 0.3127 - 0.3290) / 0.3290), 1e-15);
}

TEST(ColourModels, UCSMatchesColourScience) {
  // colour-science test_cie_ucs.py (UCS_to_uv of the 8-decimal XYZ_to_UCS results) and
  // test_cie_luv.py (Luv_to_uv); 1e-7 is colour-science's TOLERANCE_ABSOLUTE_TESTS.
  expect_near2(XYZ_to_UCS_uv(kXYZ_1), Eigen::Vector2d(0.37720213, 0.33413508), 1e-7);
  expect_near2(XYZ_to_UCS_uv(kXYZ_2), Eigen::Vector2d(0.14536327, 0.35328046), 1e-7);
  expect_near2(XYZ_to_Luv_uv(kXYZ_1), Eigen::Vector2d(0.37720213, 0.50120264), 1e-7);
  expect_near2(XYZ_to_Luv_uv(kXYZ_2), Eigen::Vector2d(0.14536327, 0.52992069), 1e-7);
  // colour-science UCS_uv_to_xy / Luv_uv_to_xy docstrings.
  expect_near2(UCS_uv_to_xy(Eigen::Vector2d(0.37720213, 0.33413508)), Eigen::Vector2d(0.5436955, 0.3210794), 1e-7);
  expect_near2(Luv_uv_to_xy(Eigen::Vector2d(0.37720213, 0.50120264)), Eigen::Vector2d(0.5436955, 0.3210794), 1e-7);
}

TEST(ColourModels, UCSHelpersAreConsistent) {
  for (const Eigen::Vector3d& XYZ : {kXYZ_1, kXYZ_2, kXYZ_3}) {
    const Eigen::Vector2d xy = XYZ_to_xy(XYZ);
    expect_near2(xy_to_UCS_uv(xy), XYZ_to_UCS_uv(XYZ), 1e-15);
    expect_near2(xy_to_Luv_uv(xy), XYZ_to_Luv_uv(XYZ), 1e-15);
    expect_near2(UCS_uv_to_xy(xy_to_UCS_uv(xy)), xy, 1e-15);
    expect_near2(Luv_uv_to_xy(xy_to_Luv_uv(xy)), xy, 1e-15);
    // u = u', v = 2/3 v'.
    EXPECT_NEAR(XYZ_to_UCS_uv(XYZ).y(), 2.0 / 3.0 * XYZ_to_Luv_uv(XYZ).y(), 1e-15);
  }
  // The point at infinity of the projection throws rather than returning Inf.
  EXPECT_THROW(xy_to_UCS_uv(Eigen::Vector2d(1.5, 0.0)), InvalidArgument);
  EXPECT_THROW(UCS_uv_to_xy(Eigen::Vector2d(0.0, 0.5)), InvalidArgument);
  EXPECT_THROW(Luv_uv_to_xy(Eigen::Vector2d(0.0, 0.75)), InvalidArgument);
}

}  // namespace
}  // namespace specshade
