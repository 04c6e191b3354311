#pragma once
// Point rules for tristimulus integration: tristimulus = W · S(λ_i), a 3 x n weight matrix on
// n wavelengths (TristimulusWeights, tristimulus_weights.hpp). Builders for brute-force point
// sampling, the ASTM E2022 / E308 weighting factors and Gaussian quadrature in the style of
// Meyer 1988 (G. W. Meyer, "Wavelength selection for synthetic image generation", CVGIP 41,
// 1988); hero_wavelength.hpp makes random ones. Unlike tristimulus_weights() (tristimulus.hpp)
// the nodes need not be a uniform grid, and most rules here leave the illuminant out, so they
// apply to any product of spectra evaluated at the nodes (a reflectance times a light, a
// Fresnel term, ...). A rule's shape is its uniform grid, or for quadrature the shape spanning
// its nodes.
//
// Every builder takes the colour-matching functions as a MultiSpectralDistributions of 3
// channels (x̄ȳz̄ from cmfs_XYZ(), CIE 1931 r̄ḡb̄ from cmfs_CIE1931_RGB(), ...), the range
// [start_nm, end_nm] and the luminance row l of those channels ((0, 1, 0) for x̄ȳz̄;
// (0.17697, 0.81240, 0.01063) for CIE 1931 RGB). Normalisation:
// - without an illuminant, l · W · (1, ..., 1) = 1: the equal-energy spectrum E of value 1
//   has luminance 1 (CIE 015:2018 §7 with S ≡ 1, k = 1 / (l · Σ c̄ Δλ));
// - with an illuminant folded in (ASTM E308 proper), the perfect reflecting diffuser R ≡ 1 has
//   luminance 1 (k = 1 / (l · Σ S c̄ Δλ)); multiply by 100 for E308's scale.
// CMFs are looked up with their own interpolation (zero outside their tables), the 1 nm
// tables they are resampled to for E2022 and quadrature over [start_nm, end_nm].

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "spectral/integration/tristimulus_weights.hpp"
#include "spectral/spectral_distribution.hpp"

namespace specshade {

// rule.matrix · values for the values of a spectrum at rule.wavelengths_nm. Throws
// InvalidArgument for a wrong count.
Eigen::Vector3d integrate(const TristimulusWeights& rule, std::span<const double> values_at_nodes);
// The spectrum looked up at the nodes with its own interpolation and extrapolation.
Eigen::Vector3d integrate(const TristimulusWeights& rule, const SpectralDistribution& spectrum);

// Point sampling: nodes start, start + Δλ, ..., end; weights c̄(λ_i) Δλ, normalised (E = 1 has
// luminance 1), the rules "brute force 1 / 5 / 10 / 20 nm". interval_nm must divide
// end - start (to 1e-9 nm).
TristimulusWeights brute_force_rule(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance_row,
                                    double start_nm, double end_nm, double interval_nm);

// ASTM E2022-11 tristimulus weighting factors for measurements every interval_nm over
// [start_nm, end_nm] (3-point Lagrange in the end intervals, 4-point inside), computed from
// the CMFs at 1 nm and the illuminant at 1 nm: illuminant == nullptr uses E (S ≡ 1), so the
// rule integrates any product of spectra measured at the nodes; with an illuminant it is the
// E2022 table of that illuminant (normalised with R ≡ 1 → luminance 1). start and end whole
// nm, interval_nm a whole number ≥ 2 dividing end - start, at least 3 nodes. At 20 nm this
// is E2022's own 20 nm table (not E308's 20 → 10 nm interpolation: see astm_e308_rule).
TristimulusWeights astm_e2022_rule(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance_row,
                                   double start_nm, double end_nm, double interval_nm,
                                   const SpectralDistribution* illuminant = nullptr);

// ASTM E308-15 with the illuminant folded in, as tristimulus_weights(..., ASTME308, shape)
// computes it: 1 and 5 nm sums, E2022 factors at 10 nm, at 20 nm the E308 20 → 10 nm
// interpolation of the reflectance folded into the 10 nm factors. Apply it to reflectance
// (or transmittance) values at the nodes; R ≡ 1 gives luminance 1. start and end multiples of
// 10 nm for 10 and 20 nm intervals.
TristimulusWeights astm_e308_rule(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance_row,
                                  const SpectralDistribution& illuminant, double start_nm, double end_nm,
                                  double interval_nm);

// The positive weight function w(λ) of the quadrature.
enum class QuadratureWeight {
  SumOfAbsoluteChannels,  // w = |c̄₁| + |c̄₂| + |c̄₃| (default): covers z̄ below 480 nm where ȳ is ~0
  AbsoluteLuminance,      // w = |l · c̄| (ȳ for x̄ȳz̄): nodes where the eye is most sensitive
};

// Gaussian quadrature in the style of Meyer 1988: the k-point Gauss rule (nodes λ_i, weights
// q_i) of the discrete measure Σ_j w(λ_j) δ(λ − λ_j) on the 1 nm wavelengths of
// [start_nm, end_nm] (gauss_quadrature.hpp: Lanczos + Golub-Welsch), and channel weights
// q_i c̄(λ_i) / w(λ_i) Δλ (Δλ = 1 nm), c̄ and w interpolated linearly in their 1 nm tables,
// normalised so that E = 1 has luminance 1. For every spectrum S with c̄ S / w a polynomial of
// degree ≤ 2k − 1 the rule equals 1 nm brute force up to that normalisation; in particular,
// with SumOfAbsoluteChannels and non-negative CMFs (x̄ȳz̄), (1, 1, 1) · tristimulus is exact
// for every polynomial S of degree ≤ 2k − 1. start and end whole nm, 1 ≤ k ≤ end - start + 1.
TristimulusWeights gaussian_quadrature_rule(const MultiSpectralDistributions& cmfs,
                                            const Eigen::RowVector3d& luminance_row,
                                            double start_nm, double end_nm, std::size_t k,
                                            QuadratureWeight weight = QuadratureWeight::SumOfAbsoluteChannels);

// The 1 nm tables the E2022 and quadrature builders use: rows start, start + 1, ..., end;
// columns the 3 channels. start and end whole nm (else InvalidArgument).
Eigen::MatrixXd cmfs_1nm(const MultiSpectralDistributions& cmfs, double start_nm, double end_nm);

}  // namespace specshade
