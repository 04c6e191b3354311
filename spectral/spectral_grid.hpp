#pragma once
// The two representations the paper's models are evaluated in, and the integration that
// links them (PAPER.md §2: R = ∫ r̄ S dλ, G = ∫ ḡ S dλ, B = ∫ b̄ S dλ).
//
// - RGB: Eigen::Array3d, colours in the CIE 1931 RGB system.
// - Spectrum: the values of S(λ) on the wavelengths of a SpectralGrid, stored inline (no heap
//   allocation per pixel) for up to kMaxBands bands.
//
// Scale: a grid integrates with weights on its wavelengths (tristimulus_weights.hpp), the
// r̄ḡb̄ table times Δλ or any point rule, scaled so that the equal-energy spectrum E of value 1
// has luminance Y = 1 (Y = 0.17697 R + 0.81240 G +
// 0.01063 B, the CIE 1931 RGB luminance). Light spectra are normalised to Y = 1 in scenes, so
// normalised colours C̄ of the paper's eq. (4) are these values directly.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "spectral/integration/tristimulus_weights.hpp"
#include "spectral/spectral_distribution.hpp"
#include "spectral/spectral_shape.hpp"

namespace specshade {

inline constexpr int kMaxBands = 512;
using RGB = Eigen::Array3d;
using Spectrum = Eigen::Array<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxBands, 1>;

class SpectralGrid {
 public:
  // Uniform sampling with the r̄ḡb̄ table × Δλ (point sampling, the brute force). Throws
  // InvalidArgument for an invalid shape or more than kMaxBands wavelengths.
  explicit SpectralGrid(const SpectralShape& shape = {380.0, 780.0, 5.0});

  // Any point rule of r̄ḡb̄ weights: RGB = rule.matrix · S(λ_i) (Gaussian quadrature, ASTM
  // E2022 weights, ...); the weights are rescaled so that E = 1 has Y = 1, rule.name describes
  // the grid in messages. Throws InvalidArgument for no or more than kMaxBands wavelengths,
  // non-increasing or non-finite wavelengths, a weight matrix of another width, or weights
  // giving E no luminance.
  explicit SpectralGrid(TristimulusWeights rule);

  // The uniform shape, or for a point rule the shape spanning its wavelengths (interval: their
  // mean spacing); name() describes the grid either way.
  const SpectralShape& shape() const { return weights_.shape; }
  const std::string& name() const { return weights_.name; }
  int size() const { return static_cast<int>(weights_.wavelengths_nm.size()); }
  const std::vector<double>& wavelengths_nm() const { return weights_.wavelengths_nm; }

  // sd on this grid, with its own interpolation and extrapolation.
  Spectrum sample(const SpectralDistribution& sd) const;
  Spectrum constant(double value) const { return Spectrum::Constant(size(), value); }

  // ∫ c̄ S dλ for the CIE 1931 r̄ḡb̄, on the scale above.
  RGB integrate(const Spectrum& S) const { return (weights_.matrix * S.matrix()).array(); }
  double luminance(const Spectrum& S) const { return (luminance_row_ * S.matrix()).value(); }
  const Eigen::Matrix<double, 3, Eigen::Dynamic>& to_CIE_RGB() const { return weights_.matrix; }
  const TristimulusWeights& weights() const { return weights_; }

 private:
  void normalise();

  TristimulusWeights weights_;  // r̄ḡb̄ weights on the grid's wavelengths
  Eigen::RowVectorXd luminance_row_;
};

// Luminance of a CIE 1931 RGB colour: Y = 0.17697 R + 0.81240 G + 0.01063 B.
double CIE_RGB_luminance(const RGB& rgb);

}  // namespace specshade
