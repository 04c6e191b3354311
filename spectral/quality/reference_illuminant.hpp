#pragma once
// What the light-source quality metrics share: the test source tabulated on the computation
// grid (with the checks that make an SPD evaluable), its CIE 1931 2° chromaticity, CCT and
// Duv, and the reference illuminants of CIE 13.3-1995 and CIE 224:2017.
//
// Reference illuminants, by the CCT T of the test source:
//   CIE 13.3-1995: a Planckian radiator below 5000 K, CIE daylight (CIE 015:2018 §4.1.2)
//     at and above 5000 K.
//   CIE 224:2017 (also ANSI/IES TM-30-20): Planckian below 4000 K, CIE daylight above 5000 K,
//     and between them the mixture S = (1 − m) S_P / Y_P + m S_D / Y_D, m = (T − 4000 K)/1000 K,
//     of the two normalised to equal Y. CIE 224 does its colorimetry with the CIE 1964 10°
//     observer (CCT excepted), so Y_P and Y_D are 10° values here.
// Planckian radiators use c2 = 1.4388e-2 m·K (CIE 015); CIE daylight is defined only up to
// 25000 K, so a source of higher CCT (or of a CCT at the 1000 K end of the search) cannot be
// evaluated and throws InvalidArgument.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/cmfs.hpp"
#include "spectral/colour/cct.hpp"
#include "spectral/spectral_distribution.hpp"
#include "spectral/spectral_shape.hpp"

namespace specshade {

// The test source on shape (380-780 nm), from the SPD's own interpolation. Refuses
// (InvalidArgument naming the metric) an SPD that does not span 380-780 nm (it is not
// extended: neither repeated end values nor zeros describe a lamp's emission) and one with a
// negative tabulated value within 380-780 nm; interpolated values below zero (overshoot of
// a non-negative table) are set to 0. A source without luminance is refused by source_CCT.
std::vector<double> tabulate_test_source(const SpectralDistribution& sd, const SpectralShape& shape,
                                         std::string_view metric);

// XYZ = Σ S(λ) x̄(λ) (no normalisation) of power on the grid of cmfs.
Eigen::Vector3d source_XYZ(const MultiSpectralDistributions& cmfs, const std::vector<double>& power);

// CCT and Duv (ANSI C78.377 sign) of the source from its 2° XYZ on the computation grid.
CorrelatedColourTemperature source_CCT(const Eigen::Vector3d& XYZ_2deg, std::string_view metric);

struct ReferenceIlluminant {
  std::vector<double> power;  // on the computation grid, arbitrary scale
  double daylight_fraction;   // 0 Planckian, 1 CIE daylight, between: CIE 224 mixture
  std::string description;    // "Planckian 2940.2 K", "CIE daylight 6430.0 K", "mix ..."
};

// The CIE 13.3-1995 reference at cct_K on shape.
ReferenceIlluminant reference_illuminant_CIE1995(double cct_K, const SpectralShape& shape);
// The CIE 224:2017 / TM-30-20 reference; cmfs_10deg on shape's grid normalises the mixture.
ReferenceIlluminant reference_illuminant_CIE2017(double cct_K, const SpectralShape& shape,
                                                 const MultiSpectralDistributions& cmfs_10deg);

// Observers and sample sets on shape, resampled with their own interpolation once per
// process and shape (thread-safe). path is a dataset path (datasets.hpp).
const MultiSpectralDistributions& cmfs_on_grid(Observer observer, const SpectralShape& shape);
const MultiSpectralDistributions& dataset_on_grid(std::string_view path, const SpectralShape& shape);

}  // namespace specshade
