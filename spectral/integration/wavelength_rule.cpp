#include "spectral/integration/wavelength_rule.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>

#include "spectral/integration/astm_e2022.hpp"
#include "spectral/errors.hpp"
#include "spectral/integration/gauss_quadrature.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {

namespace {

// Fixed notation without trailing zeros: "380", "0.5", never an exponent.
std::string format_nm_fixed(double value) {
  std::string s = fmt::format("{:f}", value);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

void check_cmfs(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance_row, const std::string& who) {
  if (cmfs.channel_count() != 3)
    throw InvalidArgument(who + ": colour-matching functions '" + cmfs.name() + "' have " +
                          std::to_string(cmfs.channel_count()) + " channels, expected 3");
  if (!luminance_row.allFinite()) throw InvalidArgument(who + ": non-finite luminance row");
}

void check_range(double start_nm, double end_nm, const std::string& who) {
  if (!std::isfinite(start_nm) || !std::isfinite(end_nm) || !(start_nm < end_nm))
    throw InvalidArgument(who + ": range [" + format_nm_fixed(start_nm) + ", " + format_nm_fixed(end_nm) +
                          "] nm is not finite and increasing");
}

bool is_whole(double value) { return std::abs(value - std::round(value)) <= 1e-9; }

void check_whole_nm(double start_nm, double end_nm, const std::string& who) {
  check_range(start_nm, end_nm, who);
  if (!is_whole(start_nm) || !is_whole(end_nm))
    throw InvalidArgument(who + ": range [" + format_nm_fixed(start_nm) + ", " + format_nm_fixed(end_nm) +
                          "] nm must start and end on whole nanometres (the 1 nm tables)");
}

std::vector<double> wavelengths_1nm(double start_nm, double end_nm) {
  return SpectralShape{std::round(start_nm), std::round(end_nm), 1.0}.wavelengths_nm();
}

}  // namespace

Eigen::Vector3d integrate(const TristimulusWeights& rule, std::span<const double> values_at_nodes) {
  if (values_at_nodes.size() != rule.wavelengths_nm.size() ||
      static_cast<std::size_t>(rule.matrix.cols()) != rule.wavelengths_nm.size())
    throw InvalidArgument("integrate '" + rule.name + "': " + std::to_string(values_at_nodes.size()) + " values for " +
                          std::to_string(rule.wavelengths_nm.size()) + " nodes (" +
                          std::to_string(rule.matrix.cols()) + " weight columns)");
  const Eigen::Map<const Eigen::VectorXd> v(values_at_nodes.data(), static_cast<Eigen::Index>(values_at_nodes.size()));
  return rule.matrix * v;
}

Eigen::Vector3d integrate(const TristimulusWeights& rule, const SpectralDistribution& spectrum) {
  return integrate(rule, spectrum.sample(rule.wavelengths_nm));
}

Eigen::MatrixXd cmfs_1nm(const MultiSpectralDistributions& cmfs, double start_nm, double end_nm) {
  check_whole_nm(start_nm, end_nm, "cmfs_1nm");
  return cmfs_at(cmfs, wavelengths_1nm(start_nm, end_nm));
}

TristimulusWeights brute_force_rule(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance_row,
                                double start_nm, double end_nm, double interval_nm) {
  const std::string who = "brute_force_rule";
  check_cmfs(cmfs, luminance_row, who);
  check_range(start_nm, end_nm, who);
  const SpectralShape shape{start_nm, end_nm, interval_nm};
  TristimulusWeights rule =
      point_sampling_weights(cmfs, nullptr, shape, "brute force " + format_nm_fixed(interval_nm) + " nm");
  normalise(rule, luminance_row, 1.0);
  return rule;
}

TristimulusWeights astm_e2022_rule(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance_row,
                               double start_nm, double end_nm, double interval_nm,
                               const SpectralDistribution* illuminant) {
  const std::string who = "astm_e2022_rule";
  check_cmfs(cmfs, luminance_row, who);
  check_whole_nm(start_nm, end_nm, who);
  const double width_nm = std::round(end_nm) - std::round(start_nm);
  if (!std::isfinite(interval_nm) || !is_whole(interval_nm) || interval_nm < 2.0 ||
      !is_whole(width_nm / std::round(interval_nm)))
    throw InvalidArgument(who + ": interval " + format_nm_fixed(interval_nm) + " nm must be a whole number >= 2 dividing " +
                          format_nm_fixed(width_nm) + " nm");
  const auto interval = static_cast<std::size_t>(std::llround(interval_nm));
  const Eigen::MatrixXd c = cmfs_1nm(cmfs, start_nm, end_nm);
  const Eigen::VectorXd S = illuminant_at(illuminant, wavelengths_1nm(start_nm, end_nm));
  TristimulusWeights rule;
  rule.name = "ASTM E2022 " + format_nm_fixed(interval_nm) + " nm";
  if (illuminant != nullptr) rule.name.append(" (" + illuminant->name() + ")");
  rule.shape = SpectralShape{std::round(start_nm), std::round(end_nm), std::round(interval_nm)};
  rule.wavelengths_nm = rule.shape.wavelengths_nm();
  rule.matrix = tristimulus_weighting_factors_ASTME2022(c, S, interval).transpose();
  normalise(rule, luminance_row, 1.0);
  return rule;
}

TristimulusWeights astm_e308_rule(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance_row,
                              const SpectralDistribution& illuminant, double start_nm, double end_nm,
                              double interval_nm) {
  check_range(start_nm, end_nm, "astm_e308_rule");
  const SpectralShape shape{start_nm, end_nm, interval_nm};
  TristimulusWeights rule = tristimulus_weights(cmfs, luminance_row, &illuminant, TristimulusMethod::ASTME308, shape);
  rule.name = "ASTM E308 " + format_nm_fixed(interval_nm) + " nm";
  rule.matrix /= 100.0;  // E308's perfect diffuser Y = 100 -> luminance 1
  rule.k /= 100.0;
  return rule;
}

TristimulusWeights gaussian_quadrature_rule(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance_row,
                                        double start_nm, double end_nm, std::size_t k, QuadratureWeight weight) {
  const std::string who = "gaussian_quadrature_rule";
  check_cmfs(cmfs, luminance_row, who);
  check_whole_nm(start_nm, end_nm, who);
  const std::vector<double> grid = wavelengths_1nm(start_nm, end_nm);
  const Eigen::MatrixXd c = cmfs_1nm(cmfs, start_nm, end_nm);
  // w(λ_j) on the 1 nm grid: the measure of the quadrature.
  std::vector<double> w(grid.size());
  for (std::size_t j = 0; j < grid.size(); ++j) {
    const auto row = static_cast<Eigen::Index>(j);
    w[j] = weight == QuadratureWeight::SumOfAbsoluteChannels ? c.row(row).cwiseAbs().sum()
                                                             : std::abs(luminance_row.dot(c.row(row)));
  }
  const QuadratureRule quadrature = gauss_quadrature_discrete(grid, w, k);

  TristimulusWeights rule;
  rule.name = "Gauss k=" + std::to_string(k);
  rule.wavelengths_nm = quadrature.nodes;
  rule.shape = spanning_shape(rule.wavelengths_nm);
  Eigen::Matrix3Xd W(3, static_cast<Eigen::Index>(k));
  for (std::size_t i = 0; i < k; ++i) {
    // c̄ and w at the node, linear in the 1 nm tables (the continuous extension of the measure).
    const double x = quadrature.nodes[i] - grid.front();
    const auto j0 = std::min(static_cast<std::size_t>(std::floor(x)), grid.size() - 2);
    const double f = x - static_cast<double>(j0);
    const auto r0 = static_cast<Eigen::Index>(j0);
    const Eigen::RowVector3d c_node = (1.0 - f) * c.row(r0) + f * c.row(r0 + 1);
    const double w_node = (1.0 - f) * w[j0] + f * w[j0 + 1];
    if (!(w_node > 0.0))
      throw InvalidArgument(who + ": the weight function vanishes at the node " + format_nm_fixed(quadrature.nodes[i]) + " nm");
    W.col(static_cast<Eigen::Index>(i)) = quadrature.weights[i] * c_node.transpose() / w_node;  // × Δλ = 1 nm
  }
  rule.matrix = W;
  normalise(rule, luminance_row, 1.0);
  return rule;
}

}  // namespace specshade
