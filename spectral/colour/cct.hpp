#pragma once
// Correlated colour temperature: the temperature of the blackbody whose chromaticity is
// nearest in the CIE 1960 UCS (u, v) diagram (CIE 015:2018 §9.5), found by direct
// minimisation against a Planckian locus integrated from the observer's own CMFs (so it
// agrees with the Ohno 2013 / Robertson 1968 methods to their interpolation error, without
// their tables).

#include <Eigen/Core>

#include "spectral/cmfs.hpp"
#include "spectral/spectral_distribution.hpp"

namespace specshade {

struct CorrelatedColourTemperature {
  double cct_kelvin;  // within [1000, 100000] K; clamped to the ends outside
  double Duv;         // signed distance from the locus in (u, v); positive above it
};

// CIE 1960 UCS chromaticity of the blackbody at temperature_K (360-830 nm, 1 nm).
Eigen::Vector2d planckian_uv(double temperature_K, Observer observer = Observer::CIE1931_2deg);

// CCT and Duv of a chromaticity (CIE 1931 x, y).
CorrelatedColourTemperature xy_to_CCT(const Eigen::Vector2d& xy, Observer observer = Observer::CIE1931_2deg);

// CCT and Duv of an emissive spectrum.
CorrelatedColourTemperature sd_to_CCT(const SpectralDistribution& sd, Observer observer = Observer::CIE1931_2deg);

}  // namespace specshade
