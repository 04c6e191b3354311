#pragma once
// Tristimulus values of spectral distributions (CIE 015:2018 §7; ASTM E308-15; ASTM E2022-11),
// matching colour-science 0.4.6 (sd_to_XYZ_integration, sd_to_XYZ_ASTME308).
//
// Every method is linear in the sample, so it is written once as a table of weights W
// (3 x bands) on a spectral shape: tristimulus = W · (sample values on the shape). Computing W
// can be expensive (ASTM E2022 at 10 / 20 nm); build a TristimulusWeights once per (CMFs,
// illuminant, method, shape) and keep it: every conversion below only aligns the sample and
// multiplies. (tristimulus_cache.hpp keeps them for callers whose settings come per call.)
//
// Methods:
// - Integration: CMFs and illuminant aligned to the shape, each with its own interpolation and
//   extrapolation (zero outside the CIE CMF tables, constant for illuminants), W = k S c̄ Δλ.
// - ASTME308: 1 and 5 nm intervals use the 1 nm tables sub-sampled, i.e. Integration on the
//   shape. 10 and 20 nm intervals use the ASTM E2022 Lagrange weighting factors computed from
//   the CMFs and illuminant aligned to 1 nm over [shape.start, shape.end]; at 20 nm the E308
//   20 -> 10 nm interpolation of the sample is folded in (W20 = W10 · M). Other intervals, and
//   10 / 20 nm shapes whose ends are not multiples of 10 nm (E308 defines no behaviour there),
//   throw InvalidArgument. (colour-science computes the same table when given CMFs over the
//   shape; given CMFs over its practice range 360-780 nm and a sample over less, it builds the
//   table over 360-780 nm and adds the outer weights to the ends instead, which differs by
//   ~1e-3 in XYZ because the Lagrange end intervals move.)
//
// Normalisation (k folded into the matrix; luminance l is the row giving luminance from the
// CMF channels, (0, 1, 0) for x̄ȳz̄):
// - with an illuminant S (reflective / transmissive samples): k = 100 / (l · Σ S c̄ Δλ), so
//   the perfect reflecting diffuser R ≡ 1 has luminance 100 exactly (CIE 015:2018 §7);
// - emissive (illuminant == nullptr): the same with S ≡ 1 (colour-science's default
//   illuminant E): k = 100 / (l · Σ c̄ Δλ), so an equal-energy spectrum of value 1 has
//   luminance 100. Scale the result for absolute photometric units (Km = 683 lm/W).
// For E2022 weights k refers to the unnormalised E2022 table (which has no Δλ).
//
// Samples are aligned to the whole shape with their own interpolation and extrapolation.
// For a sample with constant extrapolation (the default) over a shorter range than the shape,
// this is exactly ASTM E308's end adjustment (the weights of wavelengths outside the sample's
// range added to the weights of its first / last wavelength).

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/cmfs.hpp"
#include "spectral/integration/tristimulus_weights.hpp"
#include "spectral/spectral_distribution.hpp"
#include "spectral/spectral_shape.hpp"

namespace specshade {

enum class TristimulusMethod {
  Integration,  // summation of S c̄ R Δλ on the shape
  ASTME308,     // ASTM E308-15 (E2022 weighting factors at 10 and 20 nm)
};

// "integration" / "astm-e308". Throws InvalidArgument.
TristimulusMethod parse_tristimulus_method(std::string_view name);
std::string to_string(TristimulusMethod method);

// Weights (tristimulus_weights.hpp) on the wavelengths of shape for any 3-channel
// colour-matching functions (x̄ȳz̄, CIE 1931 r̄ḡb̄, ...) with luminance row l (Y = l · (c1, c2,
// c3); (0, 1, 0) for XYZ, (0.17697, 0.81240, 0.01063) / 0.17697 for CIE 1931 RGB).
// illuminant == nullptr means emissive. Throws InvalidArgument for CMFs without 3 channels, an
// invalid shape, an unsupported E308 interval, or when l · Σ S c̄ is not > 0.
TristimulusWeights tristimulus_weights(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance,
                                       const SpectralDistribution* illuminant, TristimulusMethod method,
                                       const SpectralShape& shape);
// XYZ weights of a CIE standard observer.
TristimulusWeights tristimulus_weights(Observer observer, const SpectralDistribution* illuminant,
                                       TristimulusMethod method, const SpectralShape& shape);

// Tristimulus values of one sample: the sample aligned to weights.wavelengths_nm (its own
// interpolation and extrapolation), then weights.matrix · values.
Eigen::Vector3d sd_to_XYZ(const SpectralDistribution& sample, const TristimulusWeights& weights);

// Tristimulus values of every channel of samples (3 x channel_count): the resampling of their
// common grid to weights.wavelengths_nm is folded into the weights, then one matrix product. Equal to
// sd_to_XYZ of each channel up to rounding.
Eigen::Matrix3Xd msds_to_XYZ(const MultiSpectralDistributions& samples, const TristimulusWeights& weights);

// Fast path for samples already on weights.wavelengths_nm: one column per sample (nodes x N).
// Throws InvalidArgument for a wrong row count or non-finite values.
Eigen::Matrix3Xd XYZ_from_sampled(const Eigen::Ref<const Eigen::MatrixXd>& values_on_shape,
                                  const TristimulusWeights& weights);

// The weights moved onto samples tabulated at wavelengths_nm (strictly increasing) with the
// given interpolation and extrapolation: W · M, M the resampling of those wavelengths onto
// weights.wavelengths_nm, so that tristimulus = result.matrix · (values at wavelengths_nm).
// This is the matrix msds_to_XYZ multiplies by (weights itself when the wavelengths are the
// weights' own): converting with it gives msds_to_XYZ's result to the last bit. Throws
// InvalidArgument for wavelengths that are empty, not finite or not strictly increasing.
TristimulusWeights tristimulus_weights_on(const TristimulusWeights& weights, const std::vector<double>& wavelengths_nm,
                                          Interpolation interpolation = Interpolation::Auto,
                                          Extrapolation extrapolation = Extrapolation::Constant);

// Spectra packed one after another in memory (C order (..., bands), numpy's: spectrum i at
// values[i * bands .. (i + 1) * bands), bands = weights.wavelengths_nm.size()), on the weights'
// wavelengths; their tristimulus values into XYZ (3 per spectrum, in the same order). float
// values are widened to double a block of spectra at a time (no copy of the whole input).
// Each spectrum's result is XYZ_from_sampled's for its column, whatever the count and the
// block it falls in. One thread; callers split large arrays between threads themselves.
// Throws InvalidArgument when values.size() is not a multiple of bands, XYZ.size() is not
// 3 per spectrum, or a result is non-finite (a NaN or Inf among the values).
void XYZ_from_packed(std::span<const float> values, const TristimulusWeights& weights, std::span<double> XYZ);
void XYZ_from_packed(std::span<const double> values, const TristimulusWeights& weights, std::span<double> XYZ);

}  // namespace specshade
