#pragma once
// The computations of the validation atlas (PAPER.md §5, "what the paper leaves open"): how
// large the error of the paper's assumptions is for real lights and measured metals.
//
// 1. Metal Fresnel atlas — assumption 3 of §4, F(λ, θ) ≈ F(λ, 0), and its alternatives,
//    against the exact conductor Fresnel term of the measured n + ik, as a function of the
//    angle θ of eq. (10) (cos θ = V·H).
// 2. ColorChecker white-light error — the white-light assumption of §2 (C_s white, i.e. the
//    light is E in CIE RGB) when the real light is I, without and with chromatic adaptation.
//
// Colorimetry shared by both (stated once here):
// - CIE 1931 2° observer, TristimulusMethod::Integration (the plain sum S c̄ R Δλ);
// - metal atlas on 360–780 nm at 5 nm (the native interval of the CIE r̄ḡb̄ table, which is
//   zero below 380 nm, and of the CIE F-lamp tables; 1 nm illuminants such as A and LED-B3
//   are sub-sampled); ColorChecker on 380–780 nm at 5 nm (the BabelColor data, 380–730 nm
//   at 10 nm, are aligned with their own Sprague interpolation and constant extrapolation);
// - XYZ normalised so that the perfect reflector under the illuminant has Y = 100
//   (CIE 015:2018 §7); CIELAB relative to that perfect reflector; differences in CIEDE2000.
//
// Every result is finite; unknown metal or illuminant names throw InvalidArgument (listing
// the valid names).

#include <string>
#include <vector>

namespace specshade {

// ---- 1. Metal Fresnel atlas -------------------------------------------------------------

// One metal under one illuminant with one approximation of F(λ, θ): ΔE00 per angle between
// the exact colour, XYZ of F_conductor(λ, θ; n + ik) I(λ), and the approximation's colour.
//
// Approximations ("approximation" field):
// - "normal-incidence": F(λ, θ) ≈ F(λ, 0) = R(λ), the paper's assumption 3 (constant in θ);
// - "eq19":   Cook-Torrance eq. (19) with the real index n = (1 + √R)/(1 − √R) from R(λ);
// - "schlick": spectral Schlick, F = R + (1 − R)(1 − cos θ)⁵ per wavelength;
// - "schlick-rgb": Schlick applied to colours, C = C_0 + (C_s − C_0)(1 − cos θ)⁵ with
//   C_0 = ∫ r̄ R I dλ, C_s = ∫ r̄ I dλ in CIE 1931 RGB (the same Integration weights on the same
//   grid, normalised with the CIE RGB luminance row so that C_s has Y = 100, i.e. on the scale
//   of the XYZ route), then XYZ = M C with the cie-rgb matrix of colour_space.hpp. At θ = 0 it
//   differs from the exact colour only by the r̄ḡb̄ ↔ x̄ȳz̄ table mismatch (~1e-4 relative),
//   and at 90° it would give the perfect reflector exactly as the spectral forms do.
struct FresnelAngleCurve {
  std::string metal, illuminant, approximation;
  std::vector<double> angle_deg, delta_E00;  // θ = 0, step, ... <= 89°
  double max_delta_E00 = 0;                  // over angle_deg
  double delta_E00_at_80deg = 0;             // evaluated at exactly 80°, whatever the step
};

// The approximations in the order they appear for each (metal, illuminant).
std::vector<std::string> fresnel_atlas_approximations();
// Au, Cu, Ag, Al, Pt, Cr, Ni, Ti, Fe, W, mcpeak2015/Cu.
std::vector<std::string> default_atlas_metals();
// E, D65, D50, A, F2, F11, LED-B3.
std::vector<std::string> default_atlas_illuminants();

// One curve per (metal, illuminant, approximation), in that nesting order (metal outermost).
// step_deg must be finite and in (0, 89] (else InvalidArgument). Each metal's spectra F(λ, θ)
// are computed once per angle and reused for every illuminant; each illuminant's weights
// once for all metals.
std::vector<FresnelAngleCurve> metal_fresnel_atlas(const std::vector<std::string>& metals = default_atlas_metals(),
                                                   const std::vector<std::string>& illuminants =
                                                       default_atlas_illuminants(),
                                                   double step_deg = 1.0);

// "Au under D65, normal-incidence: max ΔE00 = 12.3 at 89°, ΔE00 at 80° = 5.67 (90 angles)".
std::string describe(const FresnelAngleCurve& curve);

// Long-form CSV, one row per angle: metal,illuminant,approximation,angle_deg,delta_E00.
std::string to_csv(const std::vector<FresnelAngleCurve>& curves);

// ---- 2. ColorChecker white-light error --------------------------------------------------

// One ColorChecker patch under the real light I, rendered with the white-light assumption
// (the object's colour taken under E, for which C_s is white in CIE RGB):
// - delta_E00_unadapted: the patch under I against the patch under E, both XYZ with the
//   perfect reflector at Y = 100 under its own light, both Lab relative to E's white — what
//   the renderer shows against the truth, with no adaptation;
// - delta_E00_adapted: the patch under I adapted from I's white to E's white (CAT02) against
//   the patch under E — the error left after white balancing (colour inconstancy).
struct WhiteLightError {
  std::string patch, illuminant;
  double delta_E00_unadapted = 0, delta_E00_adapted = 0;
};

// 24 rows per illuminant, in chart order, illuminants in the given order. BabelColor average
// ColorChecker ("reflectances/colorchecker_babelcolor_avg.csv"), Integration on 380–780 nm at
// 5 nm.
std::vector<WhiteLightError> colorchecker_white_light_errors(const std::vector<std::string>& illuminants);

// "white_9.5 under A: ΔE00 = 31.2 unadapted, 0.85 adapted (CAT02)".
std::string describe(const WhiteLightError& error);

// Per-illuminant statistics of colorchecker_white_light_errors' rows (illuminants in order of
// first appearance).
struct WhiteLightSummary {
  std::string illuminant;
  int patches = 0;
  double mean_unadapted = 0, max_unadapted = 0, mean_adapted = 0, max_adapted = 0;
};
std::vector<WhiteLightSummary> summarise(const std::vector<WhiteLightError>& errors);
std::string describe(const WhiteLightSummary& summary);

// CSV: patch,illuminant,delta_E00_unadapted,delta_E00_adapted.
std::string to_csv(const std::vector<WhiteLightError>& errors);

}  // namespace specshade
