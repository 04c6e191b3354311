#pragma once
// The CIE 2017 colour fidelity index R_f (CIE 224:2017, "CIE 2017 Colour Fidelity Index for
// accurate scientific use") and, from the same colorimetry, the ANSI/IES TM-30-20 gamut
// index R_g with its 16 hue bins ("IES Method for Evaluating Light Source Color
// Rendition"). TM-30-18 and -20 adopted CIE 224's R_f unchanged, so R_f here is both.
//
// The computation:
//   1. CCT and Duv of the test source with the CIE 1931 2° observer (spectral/colour/cct.hpp).
//   2. Reference illuminant by CCT: Planckian below 4000 K, CIE daylight above 5000 K, the
//      normalised mixture in between (spectral/quality/reference_illuminant.hpp).
//   3. With the CIE 1964 10° observer: XYZ of the 99 colour evaluation samples (CES01-CES99,
//      data/reflectances/cie224_2017_ces_1nm.csv) under each source, the source's white at
//      Y = 100.
//   4. CIECAM02 (CIE 159:2004) with L_A = 100 cd/m², Y_b = 20, average surround, D = 1, then
//      CAM02-UCS J', a', b' (spectral/colour/cam02_ucs.hpp); ΔE'_i test vs reference.
//   5. R_f,i = 10 ln(exp((100 − c_f ΔE'_i)/10) + 1), c_f = 6.73; R_f the same of the mean ΔE'
//      (CIE 224's rescaling that keeps R_f positive; TM-30-15 used c_f = 7.54, TM-30-18/-20
//      use 6.73 as here).
//   6. TM-30 hue bins: sample i goes to bin floor(h_i / 22.5°) of its reference hue angle;
//      each bin's mean a', b' under test and reference. R_g = 100 · area(test polygon) /
//      area(reference polygon) of the 16 bin means. Per bin: R_f,hj from the bin's mean ΔE',
//      chroma shift R_cs,hj = (Δa' cos θ_j + Δb' sin θ_j)/|ref mean| (as a percentage) and
//      hue shift R_hs,hj = (−Δa' sin θ_j + Δb' cos θ_j)/|ref mean|, θ_j the bin's centre hue.
//
// Wavelengths: CIE 224 computes at 1 nm over 380-780 nm, interpolating the test SPD to 1 nm;
// that is the default (the SPD sampled with its own interpolation, the CES at their 1 nm
// table). interval_nm = 5 sums at 5 nm with the 5 nm CES table instead (what colour-science
// does for 5 nm SPDs). The SPD must span 380-780 nm and be non-negative; it is not extended
// (InvalidArgument otherwise).

#include <Eigen/Core>
#include <array>
#include <string>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

struct ColourFidelitySettings {
  double interval_nm = 1.0;  // 1 (CIE 224) or 5
};

inline constexpr double kCIE2017ScaleFactor = 6.73;  // c_f of CIE 224:2017 and TM-30-18/-20

// R_f from a mean CAM02-UCS difference: 10 ln(exp((100 − c_f ΔE')/10) + 1).
double delta_E_to_R_f(double delta_E, double scale_factor = kCIE2017ScaleFactor);

struct TM30HueBin {
  int sample_count;               // CES whose reference hue falls in the bin
  Eigen::Vector2d ab_test;        // mean a', b' under the test source
  Eigen::Vector2d ab_reference;   // under the reference
  double R_f;                     // local colour fidelity R_f,hj
  double R_cs_percent;            // local chroma shift R_cs,hj
  double R_hs;                    // local hue shift R_hs,hj
};

struct ColourFidelityIndex {
  std::string name;               // of the test SPD
  double CCT_K;                   // of the test source (CIE 1931 2°)
  double Duv;                     // positive above the Planckian locus (ANSI C78.377)
  std::string reference;          // "Planckian 3287.6 K", "CIE daylight 6430.0 K", "mix ..."
  double reference_daylight_fraction;  // 0 Planckian, 1 daylight, m of the mixture between
  std::string method;             // standard, observer, grid and interpolation, for a report
  double interval_nm;             // of the summation (380-780 nm)
  double R_f;                     // CIE 224:2017 = TM-30-20 fidelity index
  std::array<double, 99> R_f_i;   // special indices of CES01-CES99
  std::array<double, 99> delta_E_i;  // CAM02-UCS ΔE' of each CES
  double R_g;                     // TM-30-20 gamut index
  std::array<TM30HueBin, 16> hue_bins;
};

// Throws InvalidArgument for an SPD that cannot be evaluated (see above; also a CCT outside
// 1000-25000 K), an interval other than 1 or 5 nm, or an empty hue bin. Every number of the
// result is finite.
ColourFidelityIndex colour_fidelity_index(const SpectralDistribution& test, const ColourFidelitySettings& settings = {});

}  // namespace specshade
