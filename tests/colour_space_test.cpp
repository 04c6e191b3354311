#include "spectral/colour/colour_space.hpp"

#include <gtest/gtest.h>

#include "expect_eigen.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "spectral/colour/colour_models.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

using test_support::expect_matrix_near;
using test_support::expect_near3;

TEST(ColourSpace, RegistryHasTheDocumentedNames) {
  const std::vector<std::string> expected = {"cie-rgb", "srgb",       "rec709", "display-p3",
                                             "rec2020", "acescg",     "aces2065-1", "xyz"};
  const std::vector<std::string> names = rgb_colour_space_names();
  EXPECT_EQ(names, expected);
  for (const std::string& name : names) EXPECT_EQ(rgb_colour_space(name).name, name);
  EXPECT_THROW(rgb_colour_space("sRGB"), InvalidArgument);
  try {
    rgb_colour_space("adobe-rgb");
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("rec2020"), std::string::npos) << e.what();
  }
  // The registry returns the same object every time.
  EXPECT_EQ(&rgb_colour_space("srgb"), &rgb_colour_space("srgb"));
}

TEST(ColourSpace, SRGBMatchesIEC61966) {
  // IEC 61966-2-1:1999, the published 4-decimal RGB -> XYZ matrix.
  Eigen::Matrix3d published;
  published << 0.4124, 0.3576, 0.1805,
               0.2126, 0.7152, 0.0722,
               0.0193, 0.1192, 0.9505;
  const RGBColourSpace& srgb = rgb_colour_space("srgb");
  expect_matrix_near(srgb.RGB_to_XYZ, published, 1e-4);
  EXPECT_EQ(srgb.white_xy, Eigen::Vector2d(0.3127, 0.3290));
  EXPECT_EQ(srgb.primary_red_xy, Eigen::Vector2d(0.64, 0.33));
  // rec709 shares primaries, white and matrices.
  const RGBColourSpace& rec709 = rgb_colour_space("rec709");
  EXPECT_EQ(rec709.RGB_to_XYZ, srgb.RGB_to_XYZ);
  EXPECT_EQ(rec709.XYZ_to_RGB, srgb.XYZ_to_RGB);
}

TEST(ColourSpace, ACESMatchPublishedMatrices) {
  // Academy TB-2014-004 / SMPTE ST 2065-1: AP0 -> XYZ.
  Eigen::Matrix3d ap0;
  ap0 << 0.9525523959, 0.0000000000, 0.0000936786,
         0.3439664498, 0.7281660966, -0.0721325464,
         0.0000000000, 0.0000000000, 1.0088251844;
  expect_matrix_near(rgb_colour_space("aces2065-1").RGB_to_XYZ, ap0, 1e-8);
  // Academy TB-2014-004: XYZ -> AP0.
  Eigen::Matrix3d ap0_inverse;
  ap0_inverse << 1.0498110175, 0.0000000000, -0.0000974845,
                -0.4959030231, 1.3733130458, 0.0982400361,
                 0.0000000000, 0.0000000000, 0.9912520182;
  expect_matrix_near(rgb_colour_space("aces2065-1").XYZ_to_RGB, ap0_inverse, 1e-8);
  // Academy S-2014-004 (ACEScg): AP1 -> XYZ.
  Eigen::Matrix3d ap1;
  ap1 << 0.6624541811, 0.1340042065, 0.1561876870,
         0.2722287168, 0.6740817658, 0.0536895174,
        -0.0055746495, 0.0040607335, 1.0103391003;
  expect_matrix_near(rgb_colour_space("acescg").RGB_to_XYZ, ap1, 1e-8);
}

TEST(ColourSpace, MatchCSSColour4Matrices) {
  // W3C CSS Color Module Level 4, §"Sample code for color conversions" (D65 = (0.3127, 0.3290)):
  // full-precision RGB -> XYZ matrices computed the same way (Lindbloom's method = RP 177).
  Eigen::Matrix3d srgb, p3, rec2020;
  srgb << 0.4123907992659593, 0.357584339383878, 0.1804807884018343,
          0.2126390058715102, 0.715168678767756, 0.0721923153607337,
          0.0193308187155918, 0.119194779794626, 0.9505321522496607;
  p3 << 0.4865709486482162, 0.26566769316909306, 0.1982172852343625,
        0.2289745640697488, 0.6917385218365064, 0.079286914093745,
        0.0, 0.04511338185890264, 1.043944368900976;
  rec2020 << 0.6369580483012914, 0.14461690358620832, 0.1688809751641721,
             0.2627002120112671, 0.6779980715188708, 0.05930171646986196,
             0.0, 0.028072693049087428, 1.060985057710791;
  expect_matrix_near(rgb_colour_space("srgb").RGB_to_XYZ, srgb, 1e-13);
  expect_matrix_near(rgb_colour_space("display-p3").RGB_to_XYZ, p3, 1e-13);
  expect_matrix_near(rgb_colour_space("rec2020").RGB_to_XYZ, rec2020, 1e-13);
  // ITU-R BT.2020-2 luminance coefficients: Y = 0.2627 R + 0.6780 G + 0.0593 B.
  EXPECT_NEAR(rgb_colour_space("rec2020").RGB_to_XYZ(1, 0), 0.2627, 5e-5);
  EXPECT_NEAR(rgb_colour_space("rec2020").RGB_to_XYZ(1, 1), 0.6780, 5e-5);
  EXPECT_NEAR(rgb_colour_space("rec2020").RGB_to_XYZ(1, 2), 0.0593, 5e-5);
}

TEST(ColourSpace, CIERGBUsesTheExactCIE1931Matrix) {
  // CIE 1931 (Fairman, Brill & Hemmendinger 1997): XYZ = M RGB.
  Eigen::Matrix3d M;
  M << 0.49, 0.31, 0.20,
       0.17697, 0.81240, 0.01063,
       0.00, 0.01, 0.99;
  const RGBColourSpace& cie = rgb_colour_space("cie-rgb");
  EXPECT_EQ(cie.RGB_to_XYZ, M);
  EXPECT_TRUE((cie.RGB_to_XYZ * cie.XYZ_to_RGB).isIdentity(1e-14));
  // Equal RGB is equal-energy white E at Y = 1.
  expect_near3(cie.RGB_to_XYZ * Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones(), 1e-15);
  EXPECT_NEAR(cie.white_xy.x(), 1.0 / 3.0, 1e-16);
  EXPECT_NEAR(cie.white_xy.y(), 1.0 / 3.0, 1e-16);
}

TEST(ColourSpace, CIERGBPrimariesAgreeWithTheExactMatrix) {
  // The normalised primary matrix of the cie-rgb primaries and white E reproduces the CIE
  // matrix to ~1e-4 relative (the matrix is printed to 5 decimals).
  const RGBColourSpace& cie = rgb_colour_space("cie-rgb");
  const Eigen::Matrix3d npm =
      normalised_primary_matrix(cie.primary_red_xy, cie.primary_green_xy, cie.primary_blue_xy, cie.white_xy);
  const Eigen::Matrix3d scaled_exact = cie.RGB_to_XYZ;
  const double relative = (npm - scaled_exact).cwiseAbs().maxCoeff() / scaled_exact.cwiseAbs().maxCoeff();
  EXPECT_LT(relative, 1e-4) << "npm:\n" << npm << "\nexact:\n" << scaled_exact;
  // Column-wise: each primary's chromaticity matches that of the exact matrix's column to 1e-4.
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector3d column = cie.RGB_to_XYZ.col(c);
    const Eigen::Vector2d xy = XYZ_to_xy(column);
    const Eigen::Vector2d primary = c == 0 ? cie.primary_red_xy : c == 1 ? cie.primary_green_xy : cie.primary_blue_xy;
    EXPECT_NEAR(xy.x(), primary.x(), 1e-4) << c;
    EXPECT_NEAR(xy.y(), primary.y(), 1e-4) << c;
  }
}

TEST(ColourSpace, WhiteMapsToOnes) {
  for (const std::string& name : rgb_colour_space_names()) {
    const RGBColourSpace& space = rgb_colour_space(name);
    expect_near3(XYZ_to_RGB(xy_to_XYZ(space.white_xy, 1.0), space), Eigen::Vector3d::Ones(), 1e-12);
    // Row sums of RGB_to_XYZ are the white's XYZ; Y row sums to 1.
    EXPECT_NEAR(space.RGB_to_XYZ.row(1).sum(), 1.0, 1e-14) << name;
  }
}

TEST(ColourSpace, RoundTripsXYZToRGBToXYZ) {
  const std::vector<Eigen::Vector3d> colours = {
      {0.20654008, 0.12197225, 0.05136952}, {0.95047, 1.0, 1.08883}, {0.0, 0.0, 0.0}, {0.5, 0.2, 0.9}, {-0.1, 0.05, 0.3}};
  for (const std::string& name : rgb_colour_space_names()) {
    const RGBColourSpace& space = rgb_colour_space(name);
    for (const Eigen::Vector3d& XYZ : colours) {
      expect_near3(RGB_to_XYZ(XYZ_to_RGB(XYZ, space), space), XYZ, 1e-12);
      const Eigen::Vector3d illuminant_A(1.09850, 1.0, 0.35585);
      for (ChromaticAdaptation method : {ChromaticAdaptation::Bradford, ChromaticAdaptation::CAT02}) {
        const Eigen::Vector3d RGB = XYZ_to_RGB(XYZ, space, illuminant_A, method);
        expect_near3(RGB_to_XYZ(RGB, space, illuminant_A, method), XYZ, 1e-12);
      }
    }
    EXPECT_TRUE((space.RGB_to_XYZ * space.XYZ_to_RGB).isIdentity(1e-12)) << name;
  }
  EXPECT_TRUE(rgb_colour_space("xyz").RGB_to_XYZ.isIdentity(0.0));
}

TEST(ColourSpace, AdaptationMapsTheIlluminantWhiteToOnes) {
  // A D50-relative white viewed in sRGB (D65) with adaptation is RGB (1, 1, 1) whatever its scale.
  const RGBColourSpace& srgb = rgb_colour_space("srgb");
  const Eigen::Vector3d d50(96.422, 100.0, 82.521);
  for (ChromaticAdaptation method : {ChromaticAdaptation::XYZScaling, ChromaticAdaptation::VonKries,
                                     ChromaticAdaptation::Bradford, ChromaticAdaptation::CAT02}) {
    expect_near3(XYZ_to_RGB(d50 / 100.0, srgb, d50, method), Eigen::Vector3d::Ones(), 1e-12);
    expect_near3(XYZ_to_RGB(d50, srgb, d50, method), Eigen::Vector3d::Constant(100.0), 1e-10);
  }
  // Without adaptation the D50 white is not neutral in sRGB.
  EXPECT_GT((XYZ_to_RGB(d50 / 100.0, srgb) - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff(), 0.05);
  // Adapting from the space's own white changes nothing.
  const Eigen::Vector3d XYZ(0.3, 0.2, 0.1);
  expect_near3(XYZ_to_RGB(XYZ, srgb, xy_to_XYZ(srgb.white_xy, 2.0), ChromaticAdaptation::Bradford),
               XYZ_to_RGB(XYZ, srgb), 1e-15);
  EXPECT_THROW(XYZ_to_RGB(XYZ, srgb, Eigen::Vector3d(0.9, 0.0, 0.8), ChromaticAdaptation::Bradford), InvalidArgument);
}

TEST(ColourSpace, NormalisedPrimaryMatrixValidates) {
  // Collinear primaries.
  EXPECT_THROW(normalised_primary_matrix(Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.2, 0.2),
                                         Eigen::Vector2d(0.3, 0.3), Eigen::Vector2d(0.3127, 0.3290)),
               InvalidArgument);
  EXPECT_THROW(normalised_primary_matrix(Eigen::Vector2d(0.64, 0.33), Eigen::Vector2d(0.30, 0.60),
                                         Eigen::Vector2d(0.15, 0.06), Eigen::Vector2d(0.3127, 0.0)),
               InvalidArgument);
  const RGBColourSpace custom = make_rgb_colour_space("custom", Eigen::Vector2d(0.64, 0.33), Eigen::Vector2d(0.30, 0.60),
                                                      Eigen::Vector2d(0.15, 0.06), Eigen::Vector2d(0.3127, 0.3290));
  EXPECT_EQ(custom.name, "custom");
  EXPECT_TRUE(custom.RGB_to_XYZ.isApprox(rgb_colour_space("srgb").RGB_to_XYZ, 1e-15));
}

TEST(ColourSpace, SRGBTransferFunction) {
  // IEC 61966-2-1:1999 piecewise definition, values at the break points and at 0, 1.
  EXPECT_EQ(srgb_encode(0.0), 0.0);
  EXPECT_NEAR(srgb_encode(1.0), 1.0, 1e-15);
  EXPECT_NEAR(srgb_encode(0.0031308), 12.92 * 0.0031308, 1e-15);
  EXPECT_NEAR(srgb_encode(0.18), 1.055 * std::pow(0.18, 1.0 / 2.4) - 0.055, 1e-15);
  EXPECT_NEAR(srgb_decode(0.04045), 0.04045 / 12.92, 1e-17);
  EXPECT_NEAR(srgb_decode(0.5), std::pow((0.5 + 0.055) / 1.055, 2.4), 1e-15);
  EXPECT_NEAR(srgb_decode(1.0), 1.0, 1e-15);
  // Negative values follow the linear segment.
  EXPECT_NEAR(srgb_encode(-0.01), -0.1292, 1e-15);
  EXPECT_NEAR(srgb_decode(-0.1292), -0.01, 1e-15);
  // Round trips and monotonicity.
  double previous = -INFINITY;
  for (double v = -0.1; v <= 1.5; v += 0.001) {
    EXPECT_NEAR(srgb_decode(srgb_encode(v)), v, 1e-14) << v;
    EXPECT_GT(srgb_encode(v), previous);
    previous = srgb_encode(v);
  }
  EXPECT_THROW(srgb_encode(NAN), InvalidArgument);
  EXPECT_THROW(srgb_decode(INFINITY), InvalidArgument);
  EXPECT_THROW(srgb_decode(1e300), InvalidArgument);
}

}  // namespace
}  // namespace specshade
