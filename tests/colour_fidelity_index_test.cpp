// CIE 224:2017 colour fidelity index and ANSI/IES TM-30 gamut index against the values of
// the CIE's and the IES's official spreadsheets, as recorded in colour-science's tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/quality/colour_fidelity_index.hpp"
#include "spectral/quality/colour_rendering_index.hpp"

namespace specshade {
namespace {

// The test SPD of colour-science 0.4 colour/quality/tests/test_cfi2017.py (SD_SAMPLE_5NM),
// 380-780 nm at 5 nm.
SpectralDistribution sample_5nm() {
  const std::vector<double> values = {
      0.000, 0.000, 0.001, 0.001, 0.002, 0.005, 0.010, 0.021, 0.042, 0.080, 0.140, 0.225, 0.337, 0.479,
      0.604, 0.633, 0.551, 0.436, 0.346, 0.282, 0.237, 0.213, 0.210, 0.226, 0.260, 0.311, 0.372, 0.436,
      0.499, 0.559, 0.612, 0.658, 0.698, 0.735, 0.771, 0.804, 0.836, 0.868, 0.898, 0.926, 0.952, 0.974,
      0.989, 0.998, 1.000, 0.992, 0.978, 0.957, 0.927, 0.888, 0.844, 0.799, 0.750, 0.698, 0.644, 0.591,
      0.539, 0.488, 0.440, 0.395, 0.354, 0.316, 0.281, 0.249, 0.220, 0.194, 0.171, 0.150, 0.131, 0.115,
      0.100, 0.088, 0.077, 0.067, 0.059, 0.052, 0.046, 0.040, 0.035, 0.031, 0.027};
  return SpectralDistribution(SpectralShape{380, 780, 5}.wavelengths_nm(), values, "CIE 224 sample");
}

// R_f,i of that SPD and of FL1 from the same test file: "Reference data was created using the
// official Excel spreadsheet, published by the CIE" (CIE 224:2017's, rounded to 0.1).
constexpr double kSampleRfi[99] = {
    89.5, 80.5, 81.5, 79.4, 65.9, 79.4, 73.2, 68.5, 95.9, 76.3, 71.9, 71.8, 83.3, 93.0, 89.2, 72.9, 75.1, 85.8,
    75.1, 63.4, 69.4, 71.4, 89.7, 76.8, 67.6, 75.5, 92.7, 87.7, 81.1, 95.0, 83.3, 74.4, 90.4, 80.4, 89.0, 86.9,
    85.0, 95.7, 98.5, 96.3, 98.7, 88.4, 85.2, 99.6, 90.4, 88.6, 94.3, 85.3, 86.4, 90.0, 89.3, 88.0, 83.6, 89.6,
    86.7, 81.4, 80.2, 80.6, 88.5, 89.7, 84.2, 84.2, 79.4, 71.3, 72.8, 65.8, 64.1, 71.7, 77.4, 68.0, 63.2, 87.1,
    62.4, 92.7, 67.3, 67.6, 80.0, 70.4, 89.0, 87.0, 81.5, 94.2, 94.3, 89.4, 79.3, 76.6, 83.7, 87.7, 76.7, 88.6,
    76.2, 68.5, 80.1, 65.3, 74.9, 83.9, 88.6, 84.2, 77.4};
constexpr double kFL1Rfi[99] = {
    85.1, 68.9, 73.9, 79.7, 51.6, 77.8, 52.1, 47.8, 95.3, 68.9, 67.3, 63.6, 71.3, 91.1, 79.0, 63.2, 72.8, 78.4,
    75.2, 60.4, 68.0, 67.3, 88.6, 78.4, 68.7, 75.7, 91.0, 91.5, 78.3, 83.0, 82.3, 78.7, 85.8, 85.6, 92.3, 94.6,
    88.3, 87.8, 97.4, 94.4, 95.4, 93.3, 90.5, 99.5, 88.9, 87.6, 94.3, 77.7, 88.0, 89.6, 91.0, 87.3, 81.3, 83.8,
    85.2, 78.1, 78.2, 79.5, 86.9, 94.4, 87.4, 93.7, 88.6, 77.9, 74.5, 78.2, 77.2, 79.7, 86.3, 76.3, 81.6, 91.0,
    73.3, 98.1, 81.9, 77.4, 86.9, 79.4, 90.2, 91.1, 80.6, 96.6, 95.1, 89.3, 84.2, 72.5, 78.6, 75.5, 74.4, 75.3,
    91.4, 58.2, 74.6, 52.6, 67.0, 76.2, 88.9, 75.2, 55.5};

// Tolerance on the spreadsheet's 0.1-rounded values: 0.15, as colour-science's own test
// (assert_almost_equal(..., 1)); both the 1 nm default and the 5 nm option are checked.
TEST(ColourFidelityIndex, CIE224SampleSpectrum) {
  for (double interval : {1.0, 5.0}) {
    const ColourFidelityIndex cfi = colour_fidelity_index(sample_5nm(), {.interval_nm = interval});
    EXPECT_NEAR(cfi.R_f, 81.6, 0.15) << interval;
    for (int i = 0; i < 99; ++i) EXPECT_NEAR(cfi.R_f_i[i], kSampleRfi[i], 0.15) << "CES" << i + 1 << " at " << interval;
    // colour-science test_cfi2017.py: CCT 3287.5 K, Duv -0.0003 (to 0.0005).
    EXPECT_NEAR(cfi.CCT_K, 3287.5, 1.0);
    EXPECT_NEAR(cfi.Duv, -0.0003, 0.0005);
    EXPECT_EQ(cfi.reference.rfind("Planckian", 0), 0u) << cfi.reference;
  }
}

// FL1 and FL2 (5 nm tables). At 5 nm the spreadsheet's values hold to 0.15. At 1 nm the lamp
// table is interpolated with its own (linear) interpolation, which moves four R_f,i of FL1 by
// up to 0.164 (tolerance 0.2); Sprague interpolation of the same table brings every R_f,i
// within 0.065 of the spreadsheet, which suggests that the spreadsheet resamples 5 nm input
// with Sprague (CIE 167) — checked with tolerance 0.1.
TEST(ColourFidelityIndex, CIE224FluorescentLamps) {
  for (double interval : {1.0, 5.0}) {
    const double tolerance = interval == 1.0 ? 0.2 : 0.15;
    const ColourFidelityIndex f1 = colour_fidelity_index(illuminant("F1"), {.interval_nm = interval});
    EXPECT_NEAR(f1.R_f, 80.6, 0.15) << interval;
    for (int i = 0; i < 99; ++i)
      EXPECT_NEAR(f1.R_f_i[i], kFL1Rfi[i], tolerance) << "CES" << i + 1 << " at " << interval;
    EXPECT_NEAR(colour_fidelity_index(illuminant("F2"), {.interval_nm = interval}).R_f, 70.1, 0.15) << interval;
  }
  const SpectralDistribution f1 = illuminant("F1");
  const ColourFidelityIndex sprague =
      colour_fidelity_index(SpectralDistribution(f1.wavelengths_nm(), f1.values(), "F1", Interpolation::Sprague));
  for (int i = 0; i < 99; ++i) EXPECT_NEAR(sprague.R_f_i[i], kFL1Rfi[i], 0.1) << "CES" << i + 1;
  EXPECT_NE(sprague.method.find("sprague"), std::string::npos) << sprague.method;
}

// colour-science 0.4 colour/quality/tests/test_tm3018.py, "created using the official Excel
// spreadsheet, published by the IES" (TM-30-18 tools): FL2 R_f 70, R_g 86, CCT 4225 K,
// Duv 0.0019, and the per-bin R_f,hj, R_cs,hj (%) and R_hs,hj. Tolerances: 0.51 on the
// integers, 0.0051 on the 2-decimal hue shifts, 0.00006 on Duv, 1 K on the CCT.
TEST(ColourFidelityIndex, TM30FL2) {
  const ColourFidelityIndex fl2 = colour_fidelity_index(illuminant("F2"));
  EXPECT_NEAR(fl2.R_f, 70.0, 0.51);
  EXPECT_NEAR(fl2.R_g, 86.0, 0.51);
  EXPECT_NEAR(fl2.CCT_K, 4225.0, 1.0);
  EXPECT_NEAR(fl2.Duv, 0.0019, 0.00006);
  EXPECT_NE(fl2.reference.find("mix"), std::string::npos) << fl2.reference;
  const double R_f[16] = {60, 61, 53, 68, 80, 88, 77, 73, 76, 62, 70, 77, 81, 71, 64, 65};
  const double R_cs[16] = {-25, -18, -9, 5, 11, 4, -8, -15, -17, -15, -4, 5, 11, 7, -6, -16};
  const double R_hs[16] = {-0.02, 0.14, 0.24, 0.20, 0.09, -0.07, -0.12, -0.08,
                           0.01,  0.17, 0.19, 0.11, -0.08, -0.15, -0.26, -0.17};
  int samples = 0;
  for (int j = 0; j < 16; ++j) {
    EXPECT_NEAR(fl2.hue_bins[j].R_f, R_f[j], 0.51) << "bin " << j + 1;
    EXPECT_NEAR(fl2.hue_bins[j].R_cs_percent, R_cs[j], 0.51) << "bin " << j + 1;
    EXPECT_NEAR(fl2.hue_bins[j].R_hs, R_hs[j], 0.0051) << "bin " << j + 1;
    samples += fl2.hue_bins[j].sample_count;
  }
  EXPECT_EQ(samples, 99);
}

TEST(ColourFidelityIndex, ScaleFactor) {
  // CIE 224:2017: R_f = 10 ln(exp((100 − 6.73 ΔE')/10) + 1); 100 at ΔE' = 0 to within 10 ln(1 + e^-10).
  EXPECT_NEAR(delta_E_to_R_f(0.0), 100.0 + 10.0 * std::log1p(std::exp(-10.0)), 1e-12);
  EXPECT_NEAR(delta_E_to_R_f(4.4410383190), 70.1208254, 1e-6);  // colour-science docstring of tcs_colorimetry_data
  EXPECT_GT(delta_E_to_R_f(50.0), 0.0);
}

TEST(ColourFidelityIndex, ReferenceSelection) {
  // A (2856 K): Planckian; D65: daylight; F11 (4000 K) and F2 (4225 K) at the mixture's ends.
  const ColourFidelityIndex a = colour_fidelity_index(illuminant("A"));
  EXPECT_EQ(a.reference_daylight_fraction, 0.0);
  EXPECT_NEAR(a.R_f, 100.0, 0.05);
  EXPECT_NEAR(a.R_g, 100.0, 0.05);
  const ColourFidelityIndex d65 = colour_fidelity_index(illuminant("D65"));
  EXPECT_EQ(d65.reference_daylight_fraction, 1.0);
  EXPECT_NEAR(d65.R_f, 100.0, 0.05);
  const ColourFidelityIndex f2 = colour_fidelity_index(illuminant("F2"));
  EXPECT_NEAR(f2.reference_daylight_fraction, (f2.CCT_K - 4000.0) / 1000.0, 1e-12);
}

TEST(ColourFidelityIndex, RefusesSpectraItCannotEvaluate) {
  EXPECT_THROW(colour_fidelity_index(SpectralDistribution::constant(0.0, {380, 780, 1})), InvalidArgument);
  EXPECT_THROW(colour_fidelity_index(SpectralDistribution::constant(1.0, {390, 780, 5})), InvalidArgument);
  EXPECT_THROW(colour_fidelity_index(illuminant("F2"), {.interval_nm = 2.0}), InvalidArgument);
  std::vector<double> wl = SpectralShape{380, 780, 5}.wavelengths_nm(), values(wl.size(), 1.0);
  values.back() = -1e-3;
  EXPECT_THROW(colour_fidelity_index(SpectralDistribution(wl, values)), InvalidArgument);
}

// The table of the report: --gtest_also_run_disabled_tests --gtest_filter='*PrintTable'.
TEST(ColourFidelityIndex, DISABLED_PrintTable) {
  std::vector<std::string> names = {"A", "D65"};
  for (int i = 1; i <= 12; ++i) names.push_back("F" + std::to_string(i));
  for (const char* led : {"LED-B1", "LED-B2", "LED-B3", "LED-B4", "LED-B5", "LED-BH1", "LED-RGB1", "LED-V1", "LED-V2"})
    names.emplace_back(led);
  std::printf("%-9s %9s %8s %7s %7s %7s %7s %s\n", "source", "CCT_K", "Duv", "Ra", "R9", "Rf", "Rg", "reference (CIE 224)");
  for (const auto& name : names) {
    const auto sd = illuminant(name);
    const ColourRenderingIndex cri = colour_rendering_index(sd);
    const ColourFidelityIndex cfi = colour_fidelity_index(sd);
    std::printf("%-9s %9.1f %8.5f %7.2f %7.2f %7.2f %7.2f %s | %s\n", name.c_str(), cri.CCT_K, cri.Duv, cri.Ra, cri.R[8],
                cfi.R_f, cfi.R_g, cfi.reference.c_str(), cri.reference.c_str());
  }
}

}  // namespace
}  // namespace specshade
