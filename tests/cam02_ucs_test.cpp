// CIECAM02 and CAM02-UCS against published worked examples.
#include <gtest/gtest.h>

#include <cmath>

#include "spectral/colour/cam02_ucs.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

// CIE 159:2004 worked example (sample in a Y_w = 90 white, L_A = 200 and 20 cd/m², Y_b = 18,
// average surround, D from L_A), as reproduced to 4 decimals in the test data of
// github.com/DrosteEffect/CIECAM02 (test_CIECAM02.m, "values taken from CIE 159:2004
// Section 9") and igd-geo/pcolor CAMWorkedExample.java. Tolerance: half a unit of the 4th
// decimal, plus 1e-4 for the source's own rounding.
TEST(Cam02, CIE159WorkedExample) {
  CIECAM02ViewingConditions conditions;
  conditions.XYZ_w = {98.88, 90.00, 32.03};
  conditions.Y_b = 18.0;
  conditions.surround = kSurroundAverage;
  const Eigen::Vector3d XYZ{19.31, 23.93, 10.14};
  struct Case {
    double L_A, J, Q, C, M, s, H, h;
  };
  for (const Case& c : {Case{200.0, 48.0314, 183.1240, 38.7789, 38.7789, 46.0177, 240.8885, 191.0452},
                        Case{20.0, 47.6856, 113.8401, 36.0527, 29.7580, 51.1275, 232.6630, 185.3445}}) {
    conditions.L_A_cdm2 = c.L_A;
    const CIECAM02Appearance a = CIECAM02(conditions).appearance(XYZ);
    constexpr double tol = 1.5e-4;
    EXPECT_NEAR(a.J, c.J, tol) << c.L_A;
    EXPECT_NEAR(a.Q, c.Q, tol) << c.L_A;
    EXPECT_NEAR(a.C, c.C, tol) << c.L_A;
    EXPECT_NEAR(a.M, c.M, tol) << c.L_A;
    EXPECT_NEAR(a.s, c.s, tol) << c.L_A;
    EXPECT_NEAR(a.H, c.H, tol) << c.L_A;
    EXPECT_NEAR(a.h_deg, c.h, tol) << c.L_A;
  }
}

// colour-science 0.4 docstring of colour.XYZ_to_CIECAM02 (and its test_ciecam02.py):
// XYZ = (19.01, 20.00, 21.78), XYZ_w = (95.05, 100.00, 108.88), L_A = 318.31, Y_b = 20,
// average surround -> J = 41.7310911, C = 0.1047077, h = 219.0484326, s = 2.3603053,
// Q = 195.3713259, M = 0.1088421, H = 278.0607358. Tolerance 1e-6 (the docstring's 7 digits).
TEST(Cam02, ColourScienceExample) {
  CIECAM02ViewingConditions conditions;
  conditions.XYZ_w = {95.05, 100.00, 108.88};
  conditions.L_A_cdm2 = 318.31;
  conditions.Y_b = 20.0;
  const CIECAM02Appearance a = CIECAM02(conditions).appearance({19.01, 20.00, 21.78});
  EXPECT_NEAR(a.J, 41.7310911, 1e-6);
  EXPECT_NEAR(a.C, 0.1047077, 1e-6);
  EXPECT_NEAR(a.h_deg, 219.0484326, 1e-6);
  EXPECT_NEAR(a.s, 2.3603053, 1e-6);
  EXPECT_NEAR(a.Q, 195.3713259, 1e-6);
  EXPECT_NEAR(a.M, 0.1088421, 1e-6);
  EXPECT_NEAR(a.H, 278.0607358, 1e-6);
}

// colour-science 0.4 test_cam02_ucs.py / delta_E docstrings: JMh (41.73109113, 0.10884218,
// 219.04843266) is (54.90433134, -0.08442362, -0.06848314) in CAM02-UCS and (54.90433134,
// -0.08450395, -0.06854831) in CAM02-LCD. Tolerance 1e-8 (the published digits).
TEST(Cam02, UniformColourSpaces) {
  const Eigen::Vector3d ucs = JMh_to_CAM02UCS(41.73109113, 0.10884218, 219.04843266);
  EXPECT_NEAR(ucs.x(), 54.90433134, 1e-8);
  EXPECT_NEAR(ucs.y(), -0.08442362, 1e-8);
  EXPECT_NEAR(ucs.z(), -0.06848314, 1e-8);
  const Eigen::Vector3d lcd = JMh_to_CAM02UCS(41.73109113, 0.10884218, 219.04843266, kCAM02LCD);
  EXPECT_NEAR(lcd.y(), -0.08450395, 1e-8);
  EXPECT_NEAR(lcd.z(), -0.06854831, 1e-8);
  EXPECT_NEAR(delta_E_CAM02UCS(ucs, ucs), 0.0, 0.0);
  // ΔE' weights lightness by 1/K_L.
  EXPECT_NEAR(delta_E_CAM02UCS({50, 0, 0}, {50.77, 0, 0}, kCAM02LCD), 1.0, 1e-12);
}

TEST(Cam02, WhiteIsAchromaticAtFullLightness) {
  CIECAM02ViewingConditions conditions;  // CIE 224 defaults: L_A = 100, Y_b = 20, average
  conditions.D = 1.0;
  const CIECAM02 model(conditions);
  const CIECAM02Appearance white = model.appearance(conditions.XYZ_w);
  EXPECT_NEAR(white.J, 100.0, 1e-9);
  // Complete adaptation leaves the white nearly achromatic: the rows of CIE 159's HPE matrix
  // sum to 1.00001, 1, 1, not exactly 1, which gives the white a chroma of 0.0065.
  EXPECT_LT(white.C, 0.01);
}

TEST(Cam02, ExtremeStimuliStayFinite) {
  const CIECAM02 model(CIECAM02ViewingConditions{});
  for (const Eigen::Vector3d& XYZ : {Eigen::Vector3d{0, 0, 0}, Eigen::Vector3d{-1.0, 2.0, 50.0},
                                    Eigen::Vector3d{60.0, 1.0, 0.0}, Eigen::Vector3d{1e4, 1e4, 1e4}}) {
    const CIECAM02Appearance a = model.appearance(XYZ);
    for (double v : {a.J, a.C, a.h_deg, a.H, a.Q, a.M, a.s}) EXPECT_TRUE(std::isfinite(v)) << XYZ.transpose();
  }
  EXPECT_THROW(model.appearance({NAN, 1, 1}), InvalidArgument);
  CIECAM02ViewingConditions bad;
  bad.L_A_cdm2 = 0.0;
  EXPECT_THROW(CIECAM02{bad}, InvalidArgument);
}

}  // namespace
}  // namespace specshade
