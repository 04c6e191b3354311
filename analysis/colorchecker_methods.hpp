#pragma once
// Run time against error of the tristimulus integration methods, on a set of
// reflectances under one light: by default the 24 BabelColor ColorChecker patches, CIE 1931
// 2°, 380-780 nm, against 1 nm brute force.
//
// Reference: XYZ = k Σ S(λ) R(λ) x̄(λ) Δλ on the 1 nm grid (tristimulus_weights(...,
// Integration, 1 nm)), the perfect diffuser at Y = 100, reflectances and light with their own
// interpolation (Sprague for the patches' 10 nm data, linear for the CIE fluorescent lamps).
// L*a*b* relative to that white for every method, ΔE00 (CIEDE2000) per patch.
//
// Every method works on the product S·R at its nodes, on one common scale: XYZ =
// 100 · rule(S R) / Y₁(S), Y₁(S) the luminance of the light by the 1 nm reference (computed in
// the set-up). A method that misjudges the light's own luminance is charged for it — except
// ASTM E308, whose weights fold the light in at 1 nm (as the standard does: its white is the
// 1 nm white exactly) and which is applied to R alone.
//
// Methods (family: parameter):
// - brute force: point sampling every Δλ nm (1, 5, 10, 20);
// - ASTM E2022 (E): the E2022 weighting factors of illuminant E applied to S·R at 10 / 20 nm;
// - ASTM E308: E308 with the light folded in, applied to R at 10 / 20 nm;
// - Gaussian quadrature: Meyer-style Gauss rule of k nodes for w = |x̄| + |ȳ| + |z̄|;
// - hero wavelength: M samples of 4 wavelengths (Wilkie et al. 2014), visible (sech²) or
//   uniform pdf; patch p uses Pcg32(seed, p), so results are deterministic;
// - linear basis: Peercy 1993 with m vectors on the 1 nm grid, trained on the CIE CRI test
//   colour samples TCS01-14 times the light, plus the light itself (the light is known to a
//   renderer, the surfaces are not: a set disjoint from the ColorChecker stands in for them);
//   colour = T · (R_p · ℓ).
//
// Timing: "per-spectrum work" is what a renderer repeats for every spectrum once materials,
// lights and weights are tabulated: for point rules the products S(λ_i) R(λ_i) and the 3 x n
// weighted sum, for E308 the weighted sum of R, for hero wavelengths seeding, drawing the
// wavelengths, their pdfs, the linear look-ups of c̄, S and R in 1 nm tables and the sum, for
// Peercy the m x m product R_p ℓ and T · (R_p ℓ). Everything before (weights, nodes, node
// values of every patch, 1 nm tables, bases, product matrices, Y₁(S)) is the set-up, timed
// separately. Times are steady_clock medians; they depend on the machine and its load.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <limits>
#include <string>
#include <vector>

#include "spectral/cmfs.hpp"
#include "spectral/integration/hero_wavelength.hpp"
#include "spectral/spectral_distribution.hpp"

namespace specshade {

// RGBShortcut occurs only for scenes (scene_methods.hpp); ExactPath is, for spectra, the 1 nm
// reference folded onto the data's own wavelengths, for scenes the exact evaluation path.
enum class MethodFamily { BruteForce, ASTME2022, ASTME308, GaussianQuadrature, HeroWavelength, LinearBasis, RGBShortcut, ExactPath };

// "brute force", "ASTM E2022 (E)", "ASTM E308", "Gaussian quadrature", "hero wavelength", "linear basis",
// "RGB shortcut", "exact path".
std::string to_string(MethodFamily family);

struct IntegrationMethod {
  MethodFamily family = MethodFamily::BruteForce;
  std::size_t parameter = 1;            // interval nm, k, samples M or components m
  HeroPdf hero_pdf = HeroPdf::Visible;  // HeroWavelength only
};

// "brute force 5 nm", "ASTM E308 10 nm", "Gauss k=8", "hero visible x16", "Peercy m=6", ...
std::string method_name(const IntegrationMethod& method);

// The methods the study compares, in this order: brute force 1, 5, 10, 20 nm; ASTM E2022 (E) 10, 20 nm;
// ASTM E308 10, 20 nm; Gauss k = 3, 4, 6, 8, 12, 16; hero visible and hero uniform M = 1, 4,
// 16, 64; Peercy m = 3, 4, 6, 8, 12; exact (the 1 nm reference folded onto the data's grid).
std::vector<IntegrationMethod> studied_integration_methods();

struct MethodSettings {
  Observer observer = Observer::CIE1931_2deg;
  double start_nm = 380.0;
  double end_nm = 780.0;
  std::uint64_t hero_seed = 2014;
  std::string basis_training_dataset = "reflectances/cie_cri_tcs.csv";  // times the light, plus the light
  std::size_t timing_runs = 7;    // per-spectrum time: median of this many runs (0: not timed, NaN)
  double min_run_seconds = 2e-3;  // each run repeats the whole set until it lasts this long
  std::size_t setup_runs = 3;     // set-up time: median of this many preparations (>= 1)
};

// One method prepared for one light and one set of reflectances (the set-up done).
class PreparedMethod {
 public:
  virtual ~PreparedMethod() = default;
  // The per-spectrum work for every reflectance: XYZ (Y = 100 for the perfect diffuser by the
  // 1 nm reference) into XYZ, which must hold spectrum_count() entries.
  virtual void compute(std::span<Eigen::Vector3d> XYZ) const = 0;
  virtual std::size_t spectrum_count() const = 0;
  // Wavelengths (or basis coefficients, for Peercy) handled per spectrum.
  virtual std::size_t wavelength_count() const = 0;
};

// Throws InvalidArgument for an unsupported parameter (e.g. E308 at 7 nm, Peercy m = 0).
std::unique_ptr<PreparedMethod> prepare_method(const IntegrationMethod& method, const SpectralDistribution& light,
                                               const MultiSpectralDistributions& reflectances,
                                               const MethodSettings& settings = {});

struct ReferenceColours {
  Eigen::Matrix3Xd XYZ;       // 3 x reflectances, 1 nm brute force, perfect diffuser Y = 100
  Eigen::Vector3d white_XYZ;  // the perfect diffuser
};
ReferenceColours reference_colours(const SpectralDistribution& light, const MultiSpectralDistributions& reflectances,
                                   const MethodSettings& settings = {});

struct MethodRow {
  std::string name;
  MethodFamily family = MethodFamily::BruteForce;
  std::size_t parameter = 0;
  std::size_t wavelengths = 0;   // per spectrum (coefficients for Peercy)
  double ns_per_spectrum = 0.0;  // median time per output colour (a patch; for scenes a pixel); NaN when not timed
  double ns_min = 0.0, ns_max = 0.0;  // the fastest and the slowest timed run (the spread beside the median)
  double setup_ns = 0.0;         // median time of prepare_method (the whole set)
  // Scenes: the CPU time of the shading threads per pixel (median): the work, which a
  // competing process does not inflate as it does the wall time above. NaN elsewhere.
  double cpu_ns_per_item = std::numeric_limits<double>::quiet_NaN();
  double cpu_ns_min = std::numeric_limits<double>::quiet_NaN();  // its spread over the runs
  double cpu_ns_max = std::numeric_limits<double>::quiet_NaN();
  double delta_E00_mean = 0.0;   // against the 1 nm reference, over the reflectances
  double delta_E00_p95 = 0.0;    // numpy's linear percentile (error_statistics.hpp)
  double delta_E00_max = 0.0;
};

// Every method on the reflectances under light, rows in the order of methods.
std::vector<MethodRow> evaluate_methods(const SpectralDistribution& light, const MultiSpectralDistributions& reflectances,
                                        std::span<const IntegrationMethod> methods, const MethodSettings& settings = {});
// studied_integration_methods() on the BabelColor ColorChecker (reflectances/colorchecker_babelcolor_avg.csv).
std::vector<MethodRow> evaluate_colorchecker_methods(const SpectralDistribution& light,
                                                     const MethodSettings& settings = {});

// The fastest row (least ns_per_spectrum; ties: smaller max ΔE00, then first) whose
// delta_E00_max <= max_delta_E00, or nullopt when none is. Rows with a non-finite time or
// error are skipped. Throws InvalidArgument for a negative or non-finite tolerance.
std::optional<MethodRow> fastest_within_tolerance(std::span<const MethodRow> rows, double max_delta_E00);

// The other rows meeting the tolerance whose time is tied with best's (timing_spread.hpp: the
// medians closer than the larger spread): where there are any, the runs cannot tell which of
// them is the fastest.
std::vector<MethodRow> tied_within_tolerance(std::span<const MethodRow> rows, const MethodRow& best, double max_delta_E00);

// A fixed-width text table of the rows, one line each, with a header line.
std::string format_method_table(std::span<const MethodRow> rows);

}  // namespace specshade
