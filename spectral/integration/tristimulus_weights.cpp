#include "spectral/integration/tristimulus_weights.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/errors.hpp"
#include "spectral/interpolation.hpp"

namespace specshade {

Eigen::MatrixXd cmfs_at(const MultiSpectralDistributions& cmfs, std::span<const double> nodes) {
  const auto& w = cmfs.wavelengths_nm();
  const Eigen::MatrixXd& table = cmfs.values();
  Eigen::MatrixXd values = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(nodes.size()), table.cols());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    const double q = nodes[i];
    if (q < w.front() || q > w.back()) {
      if (cmfs.extrapolation() == Extrapolation::Constant) values.row(row) = table.row(q < w.front() ? 0 : table.rows() - 1);
      continue;
    }
    const auto it = std::lower_bound(w.begin(), w.end(), q);
    if (it == w.end() || *it != q)
      return interpolation_matrix(w, nodes, cmfs.interpolation(), cmfs.extrapolation()) * table;
    values.row(row) = table.row(it - w.begin());
  }
  return values;
}

Eigen::VectorXd illuminant_at(const SpectralDistribution* illuminant, std::span<const double> nodes) {
  if (illuminant == nullptr) return Eigen::VectorXd::Ones(static_cast<Eigen::Index>(nodes.size()));
  const auto values = illuminant->sample(nodes);
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

TristimulusWeights point_sampling_weights(const MultiSpectralDistributions& cmfs, const SpectralDistribution* illuminant,
                                          const SpectralShape& shape, std::string name) {
  shape.validate();
  TristimulusWeights weights{std::move(name), shape, shape.wavelengths_nm(), {}, 1.0};
  const Eigen::MatrixXd c = cmfs_at(cmfs, weights.wavelengths_nm);
  const Eigen::VectorXd S = illuminant_at(illuminant, weights.wavelengths_nm);
  weights.matrix = (S.asDiagonal() * c).transpose() * shape.interval_nm;
  return weights;
}

void normalise(TristimulusWeights& weights, const Eigen::RowVector3d& luminance_row, double white_luminance) {
  const double white = luminance_row * weights.matrix.rowwise().sum();
  if (!std::isfinite(white) || !(white > 0.0))
    throw InvalidArgument(weights.name + ": the white (l · Σ W = " + std::to_string(white) + ") over " +
                          weights.shape.to_string() +
                          " has no positive luminance, so no normalisation exists (nodes outside the "
                          "colour-matching functions?)");
  // A white of luminance 1 divides by the white's luminance, which keeps E = 1 at 1 to the
  // last bit; other targets multiply by k = target / white.
  if (white_luminance == 1.0) {
    weights.matrix /= white;
    weights.k /= white;
  } else {
    const double k = white_luminance / white;
    weights.matrix *= k;
    weights.k *= k;
  }
  if (!weights.matrix.allFinite())
    throw InvalidArgument(weights.name + ": non-finite weights over " + weights.shape.to_string());
}

SpectralShape spanning_shape(const std::vector<double>& nodes) {
  if (nodes.empty()) throw InvalidArgument("spanning_shape: no wavelength nodes");
  const double span = nodes.back() - nodes.front();
  const std::size_t n = nodes.size();
  return {nodes.front(), nodes.back(), n > 1 ? span / static_cast<double>(n - 1) : 1.0};
}

}  // namespace specshade
