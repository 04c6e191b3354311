// Illuminants: tables against their defining formulas, D-series at any CCT, names.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "spectral/blackbody.hpp"
#include "spectral/daylight.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {
namespace {

// The CIE A table (ISO/CIE 11664-2:2022 Table A.1, 6 significant digits) follows the
// formula of its eq. (1) to rounding: 4.8e-6 relative (data provenance, "Sanity checks").
TEST(Illuminants, ATableMatchesItsFormula) {
  const auto table = illuminant("A");
  const auto formula = sd_CIE_illuminant_A({300, 830, 1});
  ASSERT_EQ(table.size(), formula.size());
  for (std::size_t i = 0; i < table.size(); ++i)
    EXPECT_NEAR(table.values()[i] / formula.values()[i], 1.0, 5e-6) << table.wavelengths_nm()[i];
}

// D65, D50, D55, D75 recomputed from S0, S1, S2 with M1, M2 rounded to 3 decimals (CIE
// practice) reproduce the CIE tables on the 5 nm points to the tables' last digit: the data
// provenance states <= 0.0008; measured here 0.00085 for D65 (3-decimal rounding of M1, M2).
TEST(Illuminants, DaylightFormulaReproducesCIETables) {
  for (const auto& [name, nominal] : {std::pair{"D50", 5000.0}, {"D55", 5500.0}, {"D65", 6500.0}, {"D75", 7500.0}}) {
    const auto table = illuminant(name);
    const auto computed = sd_CIE_illuminant_D_series(CCT_to_xy_CIE_D(nominal_daylight_CCT(nominal)), true);
    double worst = 0;
    for (double w = 300; w <= 780; w += 5) worst = std::max(worst, std::abs(table(w) - computed(w)));
    EXPECT_LE(worst, 0.001) << name;
  }
}

TEST(Illuminants, DaylightIs100At560nm) {
  for (double cct : {4000.0, 5003.0, 6504.0, 9300.0, 25000.0})
    EXPECT_NEAR(sd_CIE_illuminant_D_series(CCT_to_xy_CIE_D(cct))(560.0), 100.0, 1e-12);
  EXPECT_THROW(CCT_to_xy_CIE_D(3999.0), InvalidArgument);
  EXPECT_THROW(CCT_to_xy_CIE_D(25001.0), InvalidArgument);
}

// CIE 015:2018 eq. 4.7: at T = 6504 K, x_D = 0.3127 (4 decimals of the D65 white).
TEST(Illuminants, DaylightChromaticity) {
  const auto xy = CCT_to_xy_CIE_D(nominal_daylight_CCT(6500));
  EXPECT_NEAR(xy.x(), 0.3127, 5e-5);
  EXPECT_NEAR(xy.y(), 0.3291, 5e-5);
}

TEST(Illuminants, NamesResolve) {
  for (const auto& name : illuminant_names()) EXPECT_NO_THROW(illuminant(name)) << name;
  EXPECT_EQ(illuminant("F11").size(), 81u);         // 380-780 nm at 5 nm
  EXPECT_EQ(illuminant("F11-1nm").size(), 401u);    // 380-780 nm at 1 nm
  EXPECT_EQ(illuminant("FL3.15").size(), 81u);
  EXPECT_EQ(illuminant("fl3.15").values(), illuminant("FL3.15").values());
  EXPECT_EQ(illuminant("LED-B3").size(), 401u);
  EXPECT_EQ(illuminant("led-b3").values(), illuminant("LED-B3").values());
  EXPECT_DOUBLE_EQ(illuminant("E")(555.0), 100.0);
  EXPECT_NEAR(illuminant("D4000")(560.0), 100.0, 1e-12);
  EXPECT_NEAR(illuminant("D10000")(560.0), 100.0, 1e-12);
  EXPECT_NEAR(illuminant("BB2856")(560.0), 100.0, 1e-12);
  for (const char* bad : {"D65x", "D400", "D123456", "F13", "LED-B9", "", "FL13", "FL3.16"})
    EXPECT_THROW(illuminant(bad), InvalidArgument) << bad;
  // Names in any case; colour-science's FL1..FL12 are F1..F12 (FL3.x stay their own series).
  EXPECT_EQ(illuminant("d65").values(), illuminant("D65").values());
  EXPECT_EQ(illuminant("f2-1NM").values(), illuminant("F2-1nm").values());
  EXPECT_EQ(illuminant("FL2").values(), illuminant("F2").values());
  EXPECT_EQ(illuminant("fl11").values(), illuminant("F11").values());
  EXPECT_EQ(illuminant("FL12-1nm").values(), illuminant("F12-1nm").values());
  EXPECT_NE(illuminant("FL3.1").values(), illuminant("F3").values());
  try {
    illuminant("D6S");
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown illuminant 'D6S' (did you mean 'D65'?)"), std::string::npos) << e.what();
  }
}

// Wien's displacement law: the blackbody peak is at b / T with b = 2.897771955e-3 m·K (CODATA
// 2018). Checked on a 0.01 nm search around the prediction.
// The white of a named illuminant: the perfect diffuser's XYZ (Y = 100), 2° observer.
Eigen::Vector3d white_point(const std::string& name, TristimulusMethod method, const SpectralShape& shape) {
  const SpectralDistribution light = illuminant(name);
  const TristimulusWeights w = tristimulus_weights(Observer::CIE1931_2deg, &light, method, shape);
  return sd_to_XYZ(SpectralDistribution::constant(1.0, shape, "perfect diffuser"), w);
}

// Planck's law with CIE 015's c2 = 1.4388e-2 m·K: the white of BB5000 (1 nm sums over
// 360-830 nm) is X 98.14953, Z 86.25660 — the CIE value; recomputed independently in this
// session (Python, the data/cmfs table, 1/(λ⁵ (exp(c2/λT) − 1)) summed at 1 nm). CODATA 2018's
// hc/k, on request (BB5000-CODATA), gives Z 86.25820.
TEST(Illuminants, BlackbodyWhiteUsesTheCIESecondRadiationConstant) {
  const SpectralShape shape{360, 830, 1};
  const Eigen::Vector3d cie = white_point("BB5000", TristimulusMethod::Integration, shape);
  EXPECT_NEAR(cie.x(), 98.14953, 5e-6);
  EXPECT_NEAR(cie.z(), 86.25660, 5e-6);
  const Eigen::Vector3d codata = white_point("BB5000-CODATA", TristimulusMethod::Integration, shape);
  EXPECT_NEAR(codata.z(), 86.25820, 5e-6);
  EXPECT_EQ(kPlanckC2_CIE015_mK, 1.4388e-2);
  // c2 enters only as c2 / (λT): CODATA's at T is CIE's at T · c2_CIE / c2_CODATA.
  const double T = 5000.0 * kPlanckC2_CIE015_mK / kPlanckC2_CODATA2018_mK;
  EXPECT_NEAR(planck_law(555.0, T), planck_law(555.0, 5000.0, kPlanckC2_CODATA2018_mK), 1e-12 * planck_law(555.0, T));
}

// CIE daylight with M1 and M2 rounded to three decimals (CIE 015:2018 §4.1.2), the default:
// whites at 5 nm over 360-780 nm (ASTM E308 at 5 nm sums the 5 nm nodes), recomputed
// independently in this session in Python from data/illuminants/cie_daylight_components.csv.
// Unrounded M would give Z 60.98477 (D4000), 116.05915 (D7000), 194.55282 (D25000).
TEST(Illuminants, DaylightRoundsM1AndM2AsCIE015Does) {
  const SpectralShape shape{360, 780, 5};
  for (const auto& [name, X, Z] : {std::tuple{"D4000", 99.65634, 60.97053}, std::tuple{"D7000", 94.96623, 116.04544},
                                   std::tuple{"D25000", 98.07995, 194.55636}}) {
    const Eigen::Vector3d white = white_point(name, TristimulusMethod::ASTME308, shape);
    EXPECT_NEAR(white.x(), X, 6e-6) << name;
    EXPECT_NEAR(white.z(), Z, 6e-6) << name;
  }
  const Eigen::Vector2d xy = CCT_to_xy_CIE_D(4000.0);
  EXPECT_EQ(sd_CIE_illuminant_D_series(xy).values(), sd_CIE_illuminant_D_series(xy, true).values());
  EXPECT_NE(sd_CIE_illuminant_D_series(xy).values(), sd_CIE_illuminant_D_series(xy, false).values());
}

TEST(Illuminants, BlackbodyObeysWiensLaw) {
  for (double t : {3000.0, 5000.0, 6500.0}) {
    const double predicted_nm = 2.897771955e-3 / t * 1e9;
    double best = 0, best_nm = 0;
    for (double w = predicted_nm - 5; w <= predicted_nm + 5; w += 0.01)
      if (planck_law(w, t) > best) best = planck_law(w, t), best_nm = w;
    EXPECT_NEAR(best_nm, predicted_nm, 0.02) << t;
  }
  EXPECT_EQ(planck_law(500, 0), 0.0);
  EXPECT_EQ(planck_law(300, 1.0), 0.0);  // exponent overflow: defined as 0, not NaN
}

}  // namespace
}  // namespace specshade
