#pragma once
// Planck's law and the CIE illuminant A formula.

#include "spectral/spectral_distribution.hpp"

namespace specshade {

// Second radiation constant c2 = hc/k in m·K. CIE 015 computes Planckian radiators, and
// with them the Planckian locus of correlated colour temperature, with c2 = 1.4388e-2 m·K
// (CIE 015:2004 Appendix E, kept by CIE 015:2018; the value of the ITS-90 temperature scale).
// CODATA 2018's hc/k = 1.438776877e-2 m·K differs in the 5th digit: the white of BB5000 under
// the 2° observer (1 nm, 360-830 nm, Y = 100) has Z 86.25820 with it and 86.25660 with the
// CIE's value. CODATA's is used only on request.
inline constexpr double kPlanckC2_CIE015_mK = 1.4388e-2;
inline constexpr double kPlanckC2_CODATA2018_mK = 1.438776877e-2;
// First radiation constant for spectral radiance c1L = 2hc² in W·m²·sr⁻¹ (CODATA 2018).
inline constexpr double kPlanckC1L_Wm2 = 1.191042972e-16;

// Spectral radiance of a blackbody in W·sr⁻¹·m⁻²·nm⁻¹ (refractive index 1), with second
// radiation constant c2_mK (default: CIE 015's). Finite for every finite input: 0 where the
// exponent overflows or temperature_K <= 0.
double planck_law(double wavelength_nm, double temperature_K, double c2_mK = kPlanckC2_CIE015_mK);

// A blackbody on shape, scaled to 100 at 560 nm (the CIE's relative illuminant convention).
SpectralDistribution sd_blackbody(double temperature_K, const SpectralShape& shape = {300, 830, 1},
                                  double c2_mK = kPlanckC2_CIE015_mK);

// CIE standard illuminant A from its defining formula, ISO/CIE 11664-2:2022 eq. (1):
//   S_A(λ) = 100 (560/λ)⁵ [exp(1.435e7 / (2848·560)) − 1] / [exp(1.435e7 / (2848 λ)) − 1].
SpectralDistribution sd_CIE_illuminant_A(const SpectralShape& shape = {300, 830, 1});

}  // namespace specshade
