#include "spectral/tristimulus.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <type_traits>
#include <vector>

#include "spectral/integration/astm_e2022.hpp"
#include "spectral/enum_names.hpp"
#include "spectral/errors.hpp"
#include "spectral/interpolation.hpp"

namespace specshade {

namespace {

bool interval_is(const SpectralShape& shape, double interval_nm) {
  return std::abs(shape.interval_nm - interval_nm) <= 1e-9 * interval_nm;
}

bool is_multiple_of_10(double wavelength_nm) {
  return std::abs(wavelength_nm / 10.0 - std::round(wavelength_nm / 10.0)) <= 1e-9;
}

bool same_wavelengths(const std::vector<double>& a, const std::vector<double>& b) { return a == b; }

// Matrix R (target x source) with values on target = R * values on source, for a table with
// the given interpolation and extrapolation: interpolation_matrix, except that when every
// target is a source wavelength or outside the source range (sub-sampling a finer table) R
// is the selection it equals (every method returns node values exactly), at a fraction of the
// cost.
Eigen::MatrixXd resampling_matrix(const std::vector<double>& source, Interpolation interpolation,
                                  Extrapolation extrapolation, const std::vector<double>& target) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(target.size()), static_cast<Eigen::Index>(source.size()));
  for (std::size_t i = 0; i < target.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    const double q = target[i];
    if (q < source.front() || q > source.back()) {
      if (extrapolation == Extrapolation::Constant) R(row, q < source.front() ? 0 : R.cols() - 1) = 1.0;
      continue;
    }
    const auto it = std::lower_bound(source.begin(), source.end(), q);
    if (it == source.end() || *it != q) return interpolation_matrix(source, target, interpolation, extrapolation);
    R(row, it - source.begin()) = 1.0;
  }
  return R;
}

std::string weights_name(TristimulusMethod method, const SpectralShape& shape) {
  return "tristimulus weights (" + to_string(method) + ", " + shape.to_string() + ")";
}

// ASTM E2022 weights for a 10 nm shape from the CMFs and illuminant aligned to 1 nm.
Eigen::Matrix3Xd weights_ASTME2022(const MultiSpectralDistributions& cmfs, const SpectralDistribution* illuminant,
                                   const SpectralShape& shape) {
  const std::vector<double> wavelengths_1nm = SpectralShape{shape.start_nm, shape.end_nm, 1.0}.wavelengths_nm();
  const Eigen::MatrixXd c = cmfs_at(cmfs, wavelengths_1nm);
  const Eigen::VectorXd S = illuminant_at(illuminant, wavelengths_1nm);
  const auto interval = static_cast<std::size_t>(std::llround(shape.interval_nm));
  return tristimulus_weighting_factors_ASTME2022(c, S, interval).transpose();
}

Eigen::Matrix3Xd checked(Eigen::Matrix3Xd XYZ) {
  if (!XYZ.allFinite()) throw InvalidArgument("tristimulus values: non-finite result (a NaN or Inf among the sample values, or overflow)");
  return XYZ;
}

void check_weights(const TristimulusWeights& weights) {
  if (static_cast<std::size_t>(weights.matrix.cols()) != weights.wavelengths_nm.size())
    throw InvalidArgument(weights.name + ": " + std::to_string(weights.matrix.cols()) + " columns for " +
                          std::to_string(weights.wavelengths_nm.size()) + " wavelengths");
}

constexpr std::array kTristimulusMethodNames{EnumName<TristimulusMethod>{TristimulusMethod::Integration, "integration"},
                                             EnumName<TristimulusMethod>{TristimulusMethod::ASTME308, "astm-e308"}};

}  // namespace

TristimulusMethod parse_tristimulus_method(std::string_view name) {
  return parse_enum(name, kTristimulusMethodNames, "tristimulus method");
}

std::string to_string(TristimulusMethod method) { return enum_name(method, kTristimulusMethodNames); }

TristimulusWeights tristimulus_weights(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance,
                                       const SpectralDistribution* illuminant, TristimulusMethod method,
                                       const SpectralShape& shape) {
  shape.validate();
  if (cmfs.channel_count() != 3)
    throw InvalidArgument("tristimulus weights: colour-matching functions '" + cmfs.name() + "' have " +
                          std::to_string(cmfs.channel_count()) + " channels, expected 3");
  if (!luminance.allFinite()) throw InvalidArgument("tristimulus weights: non-finite luminance row");
  // Integration, and ASTM E308-15 at 1 and 5 nm: sums of the 1 nm tables sub-sampled; E308 at
  // 10 and 20 nm uses the ASTM E2022-11 weighting factors.
  if (method == TristimulusMethod::Integration || interval_is(shape, 1.0) || interval_is(shape, 5.0)) {
    TristimulusWeights weights = point_sampling_weights(cmfs, illuminant, shape, weights_name(method, shape));
    normalise(weights, luminance, 100.0);
    return weights;
  }
  const bool at_10nm = interval_is(shape, 10.0), at_20nm = interval_is(shape, 20.0);
  if (!at_10nm && !at_20nm)
    throw InvalidArgument("tristimulus weights: ASTM E308 is defined for 1, 5, 10 and 20 nm intervals, got " +
                          shape.to_string() + " (use the integration method)");
  if (!is_multiple_of_10(shape.start_nm) || !is_multiple_of_10(shape.end_nm))
    throw InvalidArgument("tristimulus weights: ASTM E308 at 10 and 20 nm needs a range starting and ending at "
                          "multiples of 10 nm, got " + shape.to_string() + " (use the integration method)");
  const SpectralShape shape_10nm{shape.start_nm, shape.end_nm, 10.0};
  TristimulusWeights weights{weights_name(method, shape_10nm), shape_10nm, shape_10nm.wavelengths_nm(),
                             weights_ASTME2022(cmfs, illuminant, shape_10nm), 1.0};
  normalise(weights, luminance, 100.0);
  // 20 nm: the E308 interpolation of the sample to 10 nm, folded in. Its rows sum to 1, so k
  // is that of the 10 nm table.
  if (at_20nm) weights.matrix = weights.matrix * interpolation_matrix_ASTME308_20nm_to_10nm(shape.size());
  weights.name = weights_name(method, shape);
  weights.shape = shape;
  weights.wavelengths_nm = shape.wavelengths_nm();
  return weights;
}

TristimulusWeights tristimulus_weights(Observer observer, const SpectralDistribution* illuminant,
                                       TristimulusMethod method, const SpectralShape& shape) {
  return tristimulus_weights(cmfs_XYZ(observer), Eigen::RowVector3d(0.0, 1.0, 0.0), illuminant, method, shape);
}

// W · V one sample at a time: each column of the result is three dot products over the bands,
// summed in an order that depends on neither the number of columns nor their place in the
// block (Eigen's coefficient-based product). A blocked matrix product (GEMM) would treat the
// last columns of a block differently and change the last bit with the block's size, so that
// the same spectrum's XYZ would differ alone, in a batch, or in a chunk of a Dask array.
namespace {

template <class Values>
Eigen::Matrix3Xd per_sample_product(const Eigen::Matrix3Xd& weights, const Values& values) {
  return weights.lazyProduct(values);
}

}  // namespace

Eigen::Vector3d sd_to_XYZ(const SpectralDistribution& sample, const TristimulusWeights& weights) {
  check_weights(weights);
  const std::vector<double>& w = weights.wavelengths_nm;
  const std::vector<double> values = same_wavelengths(sample.wavelengths_nm(), w) ? sample.values() : sample.sample(w);
  const Eigen::Map<const Eigen::VectorXd> v(values.data(), static_cast<Eigen::Index>(values.size()));
  return checked(per_sample_product(weights.matrix, v));
}

Eigen::Matrix3Xd msds_to_XYZ(const MultiSpectralDistributions& samples, const TristimulusWeights& weights) {
  check_weights(weights);
  const std::vector<double>& w = weights.wavelengths_nm;
  if (same_wavelengths(samples.wavelengths_nm(), w)) return checked(per_sample_product(weights.matrix, samples.values()));
  const TristimulusWeights folded =
      tristimulus_weights_on(weights, samples.wavelengths_nm(), samples.interpolation(), samples.extrapolation());
  return checked(per_sample_product(folded.matrix, samples.values()));
}

TristimulusWeights tristimulus_weights_on(const TristimulusWeights& weights, const std::vector<double>& wavelengths_nm,
                                          Interpolation interpolation, Extrapolation extrapolation) {
  check_weights(weights);
  if (same_wavelengths(wavelengths_nm, weights.wavelengths_nm)) return weights;
  if (wavelengths_nm.empty()) throw InvalidArgument("samples: no wavelengths");
  for (std::size_t i = 0; i < wavelengths_nm.size(); ++i) {
    if (!std::isfinite(wavelengths_nm[i]))
      throw InvalidArgument("samples: non-finite wavelength at index " + std::to_string(i));
    if (i > 0 && !(wavelengths_nm[i] > wavelengths_nm[i - 1]))
      throw InvalidArgument("samples: wavelengths must be strictly increasing, got " + std::to_string(wavelengths_nm[i - 1]) +
                            " then " + std::to_string(wavelengths_nm[i]) + " nm");
  }
  // Resampling is linear: W · (M · V) = (W · M) · V with M the interpolation matrix.
  TristimulusWeights folded{weights.name + " on the samples' wavelengths", spanning_shape(wavelengths_nm), wavelengths_nm,
                            weights.matrix * resampling_matrix(wavelengths_nm, interpolation, extrapolation,
                                                               weights.wavelengths_nm),
                            weights.k};
  return folded;
}

Eigen::Matrix3Xd XYZ_from_sampled(const Eigen::Ref<const Eigen::MatrixXd>& values_on_shape,
                                  const TristimulusWeights& weights) {
  check_weights(weights);
  if (values_on_shape.rows() != weights.matrix.cols())
    throw InvalidArgument("tristimulus values: " + std::to_string(values_on_shape.rows()) + " values per sample for " +
                          std::to_string(weights.matrix.cols()) + " wavelengths of " + weights.name);
  // A NaN or Inf in the input makes its column non-finite, which checked() reports: one pass
  // over the 3 x N result instead of a second pass over the bands x N input.
  return checked(per_sample_product(weights.matrix, values_on_shape));
}

namespace {

// Spectra per block of XYZ_from_packed: float input is widened to double this many at a
// time (512 x 81 bands = 330 kB, within a core's L2 cache, so the widened block is read
// back from the cache). The product costs the same per spectrum whatever the block size.
constexpr std::size_t kPackedBlockSpectra = 512;

template <class Value>
void packed_to_XYZ(std::span<const Value> values, const TristimulusWeights& weights, std::span<double> XYZ) {
  check_weights(weights);
  const std::size_t bands = weights.wavelengths_nm.size();
  if (bands == 0 || values.size() % bands != 0)
    throw InvalidArgument("tristimulus values: " + std::to_string(values.size()) + " values are not whole spectra of " +
                          std::to_string(bands) + " wavelengths of " + weights.name);
  const std::size_t count = values.size() / bands;
  if (XYZ.size() != 3 * count)
    throw InvalidArgument("tristimulus values: room for " + std::to_string(XYZ.size()) + " values, " +
                          std::to_string(3 * count) + " needed for " + std::to_string(count) + " spectra");
  const auto rows = static_cast<Eigen::Index>(bands);
  Eigen::MatrixXd widened;
  for (std::size_t first = 0; first < count; first += kPackedBlockSpectra) {
    const auto n = static_cast<Eigen::Index>(std::min(kPackedBlockSpectra, count - first));
    // C order (..., bands) is column-major bands x spectra: one column per spectrum.
    const Eigen::Map<const Eigen::Matrix<Value, Eigen::Dynamic, Eigen::Dynamic>> block(values.data() + first * bands, rows, n);
    Eigen::Map<Eigen::Matrix3Xd> out(XYZ.data() + 3 * first, 3, n);
    if constexpr (std::is_same_v<Value, double>) {
      out = checked(per_sample_product(weights.matrix, Eigen::Ref<const Eigen::MatrixXd>(block)));
    } else {
      widened = block.template cast<double>();
      out = checked(per_sample_product(weights.matrix, Eigen::Ref<const Eigen::MatrixXd>(widened)));
    }
  }
}

}  // namespace

void XYZ_from_packed(std::span<const float> values, const TristimulusWeights& weights, std::span<double> XYZ) {
  packed_to_XYZ(values, weights, XYZ);
}

void XYZ_from_packed(std::span<const double> values, const TristimulusWeights& weights, std::span<double> XYZ) {
  packed_to_XYZ(values, weights, XYZ);
}

}  // namespace specshade
