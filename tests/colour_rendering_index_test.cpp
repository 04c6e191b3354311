// CIE 13.3-1995 colour rendering index against published and independently computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "spectral/blackbody.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/quality/colour_rendering_index.hpp"

namespace specshade {
namespace {

struct Lamp {
  const char* name;
  double Ra_independent;  // ../shared/data/README.md "Sanity checks", 1 decimal
  double CCT_K;           // same table, to 1 K
  int Ra_CIE015;          // CIE 015:2018 Table 10.x, rounded
};

// F1-F12 (5 nm tables): the independent CIE 13.3 computation of the reference data's
// README (from cri_tcs.csv, fluorescent_F.csv, the daylight basis; 5 nm, Planckian or D
// reference, von Kries, U*V*W*) and CIE 015's published Ra. Tolerances: 0.051 on the
// 1-decimal Ra (its rounding), 0.55 on the integers, 2.5 K on the CCT (the README's CCT
// integrates at 1 nm, here CIE 13.3's 5 nm sum gives the chromaticity: F1 6428.2 K, F5
// 6345.3 K). F5 and F6 lie 0.0075 and 0.0060 from the locus (README's Duv column): their DC
// exceeds CIE 13.3's 5.4e-3, which the result reports.
constexpr Lamp kLamps[] = {
    {"F1", 75.8, 6430, 76},  {"F2", 64.2, 4225, 64},  {"F3", 56.7, 3446, 57},  {"F4", 51.4, 2938, 51},
    {"F5", 71.7, 6347, 72},  {"F6", 59.0, 4149, 59},  {"F7", 90.2, 6496, 90},  {"F8", 95.5, 4998, 95},
    {"F9", 90.3, 4149, 90},  {"F10", 81.0, 4999, 81}, {"F11", 82.8, 3999, 83}, {"F12", 83.1, 3000, 83},
};

TEST(ColourRenderingIndex, FluorescentLamps) {
  for (const Lamp& lamp : kLamps) {
    const ColourRenderingIndex cri = colour_rendering_index(illuminant(lamp.name));
    EXPECT_NEAR(cri.Ra, lamp.Ra_independent, 0.051) << lamp.name;
    EXPECT_NEAR(cri.Ra, lamp.Ra_CIE015, 0.55) << lamp.name;
    EXPECT_NEAR(cri.CCT_K, lamp.CCT_K, 2.5) << lamp.name;
    const bool far = std::string(lamp.name) == "F5" || std::string(lamp.name) == "F6";
    EXPECT_EQ(cri.DC_within_tolerance, !far) << lamp.name << " DC " << cri.DC;
    EXPECT_EQ(cri.DC_within_tolerance, cri.DC < kCRIMaximumDC) << lamp.name;
  }
}

// colour-science 0.3.16 colour/quality/tests/test_cri.py: FL1 Ra 75.852827992149358 and
// R1-R14 (its Q_as), FL2 Ra 64.233724121664778; same TCS and lamp tables. colour-science
// integrates with its ASTM E308 default (the 5 nm tables interpolated to 1 nm) and finds the
// CCT by Robertson (1968), not by CIE 13.3's plain 5 nm sums: measured differences are 0.030
// (FL1 Ra), 0.077 (FL2 Ra) and at most 0.15 (R9). Tolerances 0.1 on Ra, 0.2 on R_i.
TEST(ColourRenderingIndex, ColourScienceFL1SpecialIndices) {
  const ColourRenderingIndex f1 = colour_rendering_index(illuminant("F1"));
  EXPECT_NEAR(f1.Ra, 75.852827992149358, 0.1);
  const double R[14] = {69.196992839933557, 83.650754065677816, 92.136090764490675, 72.665649420972784,
                        73.890734513517486, 79.619188860052745, 82.272569853644669, 53.390643618905109,
                        -47.284477750225903, 61.568336431199967, 67.522241168172485, 74.890093866757994,
                        72.771930354944615, 94.884867470552663};
  for (int i = 0; i < 14; ++i) EXPECT_NEAR(f1.R[i], R[i], 0.2) << "R" << i + 1;
  EXPECT_NEAR(colour_rendering_index(illuminant("F2")).Ra, 64.233724121664778, 0.1);
}

// The reference data's README: illuminant A gives Ra = 100.00 and D65 99.99 (2 decimals;
// here D65's reference is the CIE daylight of its CCT with M1, M2 rounded as the D65 table
// was made, Ra 99.9999). Tolerance 0.011.
TEST(ColourRenderingIndex, ReferenceLikeSources) {
  const ColourRenderingIndex a = colour_rendering_index(illuminant("A"));
  EXPECT_NEAR(a.Ra, 100.0, 0.011);
  EXPECT_EQ(a.reference.rfind("Planckian", 0), 0u) << a.reference;
  const ColourRenderingIndex d65 = colour_rendering_index(illuminant("D65"));
  EXPECT_NEAR(d65.Ra, 100.0, 0.011);
  EXPECT_EQ(d65.reference.rfind("CIE daylight", 0), 0u) << d65.reference;
  // A blackbody is its own reference, up to the CCT found from 5 nm sums on a locus
  // integrated at 1 nm (DC 7e-7, R_i within 0.002 of 100).
  const ColourRenderingIndex bb = colour_rendering_index(sd_blackbody(3000.0, {360, 830, 1}));
  EXPECT_NEAR(bb.CCT_K, 3000.0, 0.1);
  for (double r : bb.R) EXPECT_NEAR(r, 100.0, 0.002);
  EXPECT_NEAR(bb.DC, 0.0, 1e-6);
}

TEST(ColourRenderingIndex, ReportsMethodAndInterval) {
  const ColourRenderingIndex five = colour_rendering_index(illuminant("LED-B3"));
  EXPECT_EQ(five.interval_nm, 5.0);
  EXPECT_NE(five.method.find("380-780 nm at 5 nm"), std::string::npos) << five.method;
  const ColourRenderingIndex one = colour_rendering_index(illuminant("LED-B3"), {.interval_nm = 1.0});
  EXPECT_NE(one.method.find("at 1 nm"), std::string::npos) << one.method;
  // A smooth LED spectrum: summing at 1 or 5 nm changes Ra by little.
  EXPECT_NEAR(one.Ra, five.Ra, 0.5);
  EXPECT_NEAR(one.CCT_K, five.CCT_K, 5.0);
}

TEST(ColourRenderingIndex, LEDIlluminantsAreFinite) {
  for (const char* name : {"LED-B1", "LED-B2", "LED-B3", "LED-B4", "LED-B5", "LED-BH1", "LED-RGB1", "LED-V1", "LED-V2"}) {
    const ColourRenderingIndex cri = colour_rendering_index(illuminant(name));
    EXPECT_TRUE(std::isfinite(cri.Ra)) << name;
    EXPECT_GT(cri.Ra, 0.0) << name;
    EXPECT_LE(cri.Ra, 100.0) << name;
  }
}

TEST(ColourRenderingIndex, RefusesSpectraItCannotEvaluate) {
  const SpectralShape full{380, 780, 5};
  EXPECT_THROW(colour_rendering_index(SpectralDistribution::constant(0.0, full)), InvalidArgument);
  EXPECT_THROW(colour_rendering_index(SpectralDistribution::constant(1.0, {400, 700, 5})), InvalidArgument);
  std::vector<double> wl = full.wavelengths_nm(), values(wl.size(), 1.0);
  values[10] = -0.5;
  EXPECT_THROW(colour_rendering_index(SpectralDistribution(wl, values)), InvalidArgument);
  EXPECT_THROW(colour_rendering_index(illuminant("F1"), {.interval_nm = 10.0}), InvalidArgument);
  // Monochromatic light: CCT far outside the reference range, or a hard edge: no NaN escapes.
  std::vector<double> line(wl.size(), 0.0);
  line[40] = 1.0;  // 580 nm
  try {
    const ColourRenderingIndex cri = colour_rendering_index(SpectralDistribution(wl, line, "line", Interpolation::Linear));
    EXPECT_TRUE(std::isfinite(cri.Ra));
  } catch (const InvalidArgument&) {
  }
}

}  // namespace
}  // namespace specshade
