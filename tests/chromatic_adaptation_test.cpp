#include "spectral/colour/chromatic_adaptation.hpp"

#include <gtest/gtest.h>

#include "expect_eigen.hpp"

#include <Eigen/LU>

#include "spectral/errors.hpp"

namespace specshade {
namespace {

using test_support::expect_matrix_near;
using test_support::expect_near3;

// Lindbloom's reference whites (brucelindbloom.com, "Chromatic Adaptation").
const Eigen::Vector3d kD65_Lindbloom(0.95047, 1.0, 1.08883);
const Eigen::Vector3d kD50_Lindbloom(0.96422, 1.0, 0.82521);
// colour-science's whites in its matrix_chromatic_adaptation_VonKries tests (xy at Y = 1).
const Eigen::Vector3d kD65_cs(0.95045593, 1.0, 1.08905775);
const Eigen::Vector3d kD50_cs(0.96429568, 1.0, 0.82510460);

constexpr ChromaticAdaptation kAll[] = {ChromaticAdaptation::None, ChromaticAdaptation::XYZScaling,
                                        ChromaticAdaptation::VonKries, ChromaticAdaptation::Bradford,
                                        ChromaticAdaptation::CAT02};

TEST(ChromaticAdaptation, BradfordD65ToD50MatchesLindbloom) {
  // Lindbloom, "Chromatic Adaptation", Bradford D65 -> D50.
  Eigen::Matrix3d expected;
  expected << 1.0478112, 0.0228866, -0.0501270,
              0.0295424, 0.9904844, -0.0170491,
             -0.0092345, 0.0150436, 0.7521316;
  expect_matrix_near(chromatic_adaptation_matrix(kD65_Lindbloom, kD50_Lindbloom, ChromaticAdaptation::Bradford),
                     expected, 1e-6);
}

TEST(ChromaticAdaptation, MatricesMatchColourScience) {
  // colour-science colour/adaptation/tests/test_vonkries.py, D65 -> D50.
  Eigen::Matrix3d cat02, bradford, von_kries, xyz_scaling;
  cat02 << 1.04257389, 0.03089108, -0.05281257,
           0.02219345, 1.00185663, -0.02107375,
          -0.00116488, -0.00342053, 0.76178907;
  bradford << 1.04792979, 0.02294687, -0.05019227,
              0.02962781, 0.99043443, -0.01707380,
             -0.00924304, 0.01505519, 0.75187428;
  von_kries << 1.01611856, 0.05535971, -0.05219186,
               0.00608087, 0.99555604, -0.00122642,
               0.00000000, 0.00000000, 0.75763163;
  xyz_scaling << 1.01456117, 0.0, 0.0,
                 0.0, 1.0, 0.0,
                 0.0, 0.0, 0.75763163;
  expect_matrix_near(chromatic_adaptation_matrix(kD65_cs, kD50_cs, ChromaticAdaptation::CAT02), cat02, 1e-7);
  expect_matrix_near(chromatic_adaptation_matrix(kD65_cs, kD50_cs, ChromaticAdaptation::Bradford), bradford, 1e-7);
  expect_matrix_near(chromatic_adaptation_matrix(kD65_cs, kD50_cs, ChromaticAdaptation::VonKries), von_kries, 1e-7);
  expect_matrix_near(chromatic_adaptation_matrix(kD65_cs, kD50_cs, ChromaticAdaptation::XYZScaling), xyz_scaling,
                     1e-7);
}

TEST(ChromaticAdaptation, AdaptMatchesColourScience) {
  // colour-science test_vonkries.py, chromatic_adaptation_VonKries of XYZ (0.20654008, 0.12197225, 0.05136952).
  const Eigen::Vector3d XYZ(0.20654008, 0.12197225, 0.05136952);
  expect_near3(adapt(XYZ, kD65_cs, kD50_cs, ChromaticAdaptation::CAT02),
               Eigen::Vector3d(0.21638819, 0.12570000, 0.03847494), 1e-8);
  expect_near3(adapt(XYZ, kD65_cs, kD50_cs, ChromaticAdaptation::Bradford),
               Eigen::Vector3d(0.21666003, 0.12604777, 0.03855068), 1e-8);
  expect_near3(adapt(XYZ, kD65_cs, kD50_cs, ChromaticAdaptation::VonKries),
               Eigen::Vector3d(0.21394049, 0.12262315, 0.03891917), 1e-8);
  expect_near3(adapt(XYZ, kD65_cs, kD50_cs, ChromaticAdaptation::XYZScaling),
               Eigen::Vector3d(0.20954755, 0.12197225, 0.03891917), 1e-8);
  // CAT02 towards illuminant A (1.09846607, 1, 0.35582280).
  expect_near3(adapt(Eigen::Vector3d(0.14222010, 0.23042768, 0.10495772), kD65_cs,
                     Eigen::Vector3d(1.09846607, 1.0, 0.35582280), ChromaticAdaptation::CAT02),
               Eigen::Vector3d(0.18673833, 0.23111171, 0.03285972), 1e-8);
}

TEST(ChromaticAdaptation, ConeMatricesAreThePublishedOnes) {
  // CIE 159:2004 M_CAT02, first row; Lindbloom's Bradford and Von Kries, first rows.
  const Eigen::Matrix3d cat02 = chromatic_adaptation_cone_matrix(ChromaticAdaptation::CAT02);
  EXPECT_EQ(cat02(0, 0), 0.7328);
  EXPECT_EQ(cat02(0, 1), 0.4296);
  EXPECT_EQ(cat02(0, 2), -0.1624);
  EXPECT_EQ(chromatic_adaptation_cone_matrix(ChromaticAdaptation::Bradford)(1, 1), 1.7135);
  EXPECT_EQ(chromatic_adaptation_cone_matrix(ChromaticAdaptation::VonKries)(2, 2), 0.91822);
  EXPECT_TRUE(chromatic_adaptation_cone_matrix(ChromaticAdaptation::XYZScaling).isIdentity(0.0));
  // Von Kries (Hunt-Pointer-Estevez normalised to D65) maps D65 (0.95047, 1, 1.08883) to (1, 1, 1)
  // approximately (Z row: 0.91822 * 1.08883 = 0.99979).
  expect_near3(chromatic_adaptation_cone_matrix(ChromaticAdaptation::VonKries) * kD65_Lindbloom,
               Eigen::Vector3d(1.0, 1.0, 1.0), 5e-4);
}

TEST(ChromaticAdaptation, MapsSourceWhiteToTargetWhite) {
  const Eigen::Vector3d illuminant_A(109.850, 100.0, 35.585);
  const Eigen::Vector3d d65(95.047, 100.0, 108.883);
  for (ChromaticAdaptation method : kAll) {
    if (method == ChromaticAdaptation::None) continue;
    const Eigen::Vector3d adapted = adapt(illuminant_A, illuminant_A, d65, method);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(adapted[i], d65[i], 1e-13 * d65[i]) << to_string(method);
    const Eigen::Vector3d back = adapt(d65, d65, illuminant_A, method);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], illuminant_A[i], 1e-13 * illuminant_A[i]) << to_string(method);
  }
}

TEST(ChromaticAdaptation, InverseAndIdentityProperties) {
  for (ChromaticAdaptation method : kAll) {
    const Eigen::Matrix3d forward = chromatic_adaptation_matrix(kD65_Lindbloom, kD50_Lindbloom, method);
    const Eigen::Matrix3d backward = chromatic_adaptation_matrix(kD50_Lindbloom, kD65_Lindbloom, method);
    EXPECT_TRUE((forward * backward).isIdentity(1e-14)) << to_string(method);
    EXPECT_TRUE(chromatic_adaptation_matrix(kD65_Lindbloom, kD65_Lindbloom, method).isIdentity(0.0));
    // Only the ratio of the whites matters: scaling both by 100 changes nothing.
    EXPECT_TRUE(chromatic_adaptation_matrix(100.0 * kD65_Lindbloom, 100.0 * kD50_Lindbloom, method)
                    .isApprox(forward, 1e-14));
  }
  EXPECT_TRUE(chromatic_adaptation_matrix(kD65_Lindbloom, kD50_Lindbloom, ChromaticAdaptation::None).isIdentity(0.0));
  // The methods differ from each other.
  EXPECT_FALSE(chromatic_adaptation_matrix(kD65_Lindbloom, kD50_Lindbloom, ChromaticAdaptation::Bradford)
                   .isApprox(chromatic_adaptation_matrix(kD65_Lindbloom, kD50_Lindbloom, ChromaticAdaptation::CAT02),
                             1e-4));
}

TEST(ChromaticAdaptation, ParsesNamesAndRoundTripsToString) {
  EXPECT_EQ(parse_chromatic_adaptation("none"), ChromaticAdaptation::None);
  EXPECT_EQ(parse_chromatic_adaptation("xyz-scaling"), ChromaticAdaptation::XYZScaling);
  EXPECT_EQ(parse_chromatic_adaptation("von-kries"), ChromaticAdaptation::VonKries);
  EXPECT_EQ(parse_chromatic_adaptation("bradford"), ChromaticAdaptation::Bradford);
  EXPECT_EQ(parse_chromatic_adaptation("cat02"), ChromaticAdaptation::CAT02);
  for (ChromaticAdaptation method : kAll) EXPECT_EQ(parse_chromatic_adaptation(to_string(method)), method);
  EXPECT_THROW(parse_chromatic_adaptation("Bradford"), InvalidArgument);
  EXPECT_THROW(parse_chromatic_adaptation("cat16"), InvalidArgument);
  try {
    parse_chromatic_adaptation("vonkries");
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("von-kries"), std::string::npos) << e.what();
  }
}

TEST(ChromaticAdaptation, RejectsDegenerateWhites) {
  const Eigen::Vector3d nan_white(NAN, 1.0, 1.0);
  EXPECT_THROW(chromatic_adaptation_matrix(nan_white, kD50_Lindbloom, ChromaticAdaptation::Bradford), InvalidArgument);
  EXPECT_THROW(chromatic_adaptation_matrix(Eigen::Vector3d::Zero(), kD50_Lindbloom, ChromaticAdaptation::Bradford),
               InvalidArgument);
  EXPECT_THROW(adapt(Eigen::Vector3d(INFINITY, 0, 0), kD65_Lindbloom, kD50_Lindbloom, ChromaticAdaptation::CAT02),
               InvalidArgument);
}

}  // namespace
}  // namespace specshade
