#pragma once
// The CIE colour rendering index (CIE 13.3-1995, "Method of measuring and specifying colour
// rendering properties of light sources"): how closely 14 test colour samples (TCS01-TCS14,
// data/reflectances/cie_cri_tcs.csv) under the test source match their colours under a
// reference illuminant of the same CCT, after a von Kries adaptation of the test colours.
//
// The computation, with the CIE 1931 2° observer throughout:
//   1. CCT and Duv of the test source from its chromaticity (spectral/colour/cct.hpp).
//   2. Reference illuminant: Planckian below 5000 K, CIE daylight at and above
//      (spectral/quality/reference_illuminant.hpp).
//   3. XYZ of each sample under each source, the source normalised to Y = 100; CIE 1960 UCS
//      (u, v).
//   4. DC, the (u, v) distance between test source and reference; CIE 13.3 asks for
//      DC < 5.4e-3 for the result to be meaningful. It is reported, not enforced.
//   5. Von Kries adaptation in (u, v) (CIE 13.3 §5.5): c = (4 − u − 10 v)/v,
//      d = (1.708 v + 0.404 − 1.481 u)/v, and for sample i under the test source k
//        u'_i = (10.872 + 0.404 (c_r/c_k) c_i − 4 (d_r/d_k) d_i) / D,
//        v'_i = 5.520 / D,  D = 16.518 + 1.481 (c_r/c_k) c_i − (d_r/d_k) d_i.
//   6. CIE 1964 U*V*W*: W* = 25 Y^(1/3) − 17, U* = 13 W* (u − u_r), V* = 13 W* (v − v_r),
//      with the reference's (u_r, v_r) as the white for both sets (the adapted test source
//      lands on it).
//   7. ΔE_i the U*V*W* distance, R_i = 100 − 4.6 ΔE_i; Ra is the mean of R1-R8.
//
// Wavelengths: CIE 13.3 sums at 5 nm over 380-780 nm; that is the default. interval_nm = 1
// sums at 1 nm over the same range (the samples Sprague-interpolated from their 5 nm table).
// The test SPD is sampled on the grid with its own interpolation, the observer and samples
// at their tabulated values (both are tabulated at every 5 nm point). The SPD must span
// 380-780 nm and be non-negative; it is not extended (InvalidArgument otherwise).

#include <Eigen/Core>
#include <array>
#include <string>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

struct ColourRenderingSettings {
  double interval_nm = 5.0;  // 5 (CIE 13.3) or 1
};

inline constexpr double kCRIMaximumDC = 5.4e-3;  // CIE 13.3's tolerance on DC

struct ColourRenderingIndex {
  std::string name;               // of the test SPD
  double CCT_K;                   // of the test source (CIE 1931 2°, Planckian locus in CIE 1960 UCS)
  double Duv;                     // positive above the Planckian locus (ANSI C78.377)
  std::string reference;          // "Planckian 2940.2 K" or "CIE daylight 6430.0 K"
  std::string method;             // standard, observer, grid and interpolation, for a report
  double interval_nm;             // of the summation (380-780 nm)
  double DC;                      // (u, v) distance test - reference
  bool DC_within_tolerance;       // DC < kCRIMaximumDC
  double Ra;                      // general colour rendering index, mean of R[0..7]
  std::array<double, 14> R;       // special indices R1-R14
  std::array<double, 14> delta_E; // U*V*W* differences of TCS01-TCS14
};

// Throws InvalidArgument for an SPD that cannot be evaluated (see above; also a CCT outside
// 1000-25000 K) or an interval other than 1 or 5 nm. Every number of the result is finite.
ColourRenderingIndex colour_rendering_index(const SpectralDistribution& test,
                                            const ColourRenderingSettings& settings = {});

}  // namespace specshade
