#include "spectral/integration/hero_wavelength.hpp"

#include <numeric>
#include <string>

#include "spectral/errors.hpp"

namespace specshade {

HeroWavelengthSampler::HeroWavelengthSampler(const MultiSpectralDistributions& cmfs,
                                             const Eigen::RowVector3d& luminance_row, double start_nm, double end_nm,
                                             HeroPdf pdf, std::size_t wavelengths_per_sample)
    : start_nm_(start_nm), end_nm_(end_nm), pdf_(pdf), wavelengths_per_sample_(wavelengths_per_sample) {
  if (wavelengths_per_sample < 1) throw InvalidArgument("HeroWavelengthSampler: at least one wavelength per sample");
  if (cmfs.channel_count() != 3)
    throw InvalidArgument("HeroWavelengthSampler: colour-matching functions '" + cmfs.name() + "' have " +
                          std::to_string(cmfs.channel_count()) + " channels, expected 3");
  if (!luminance_row.allFinite()) throw InvalidArgument("HeroWavelengthSampler: non-finite luminance row");
  const Eigen::MatrixXd c = cmfs_1nm(cmfs, start_nm, end_nm);  // checks the range
  start_nm_ = std::round(start_nm);
  end_nm_ = std::round(end_nm);
  // k = 1 / (l · ∫ c̄ dλ), the integral of the linear interpolant: the trapezoid sum.
  const Eigen::RowVector3d integral =
      c.colwise().sum() - 0.5 * (c.row(0) + c.row(c.rows() - 1));
  const double white = luminance_row.dot(integral);
  if (!std::isfinite(white) || !(white > 0.0))
    throw InvalidArgument("HeroWavelengthSampler: the luminance of E over the range is " + std::to_string(white) +
                          " (not positive)");
  table_.resize(static_cast<std::size_t>(3 * c.rows()));
  for (Eigen::Index j = 0; j < c.rows(); ++j)
    for (Eigen::Index ch = 0; ch < 3; ++ch) table_[static_cast<std::size_t>(3 * j + ch)] = c(j, ch) / white;
  tanh_start_ = std::tanh(kVisibleB * (start_nm_ - kVisibleCentre_nm));
  tanh_end_ = std::tanh(kVisibleB * (end_nm_ - kVisibleCentre_nm));
}

double HeroWavelengthSampler::pdf(double wavelength_nm) const {
  if (!(wavelength_nm >= start_nm_ && wavelength_nm <= end_nm_)) return 0.0;
  if (pdf_ == HeroPdf::Uniform) return 1.0 / (end_nm_ - start_nm_);
  const double sech = 1.0 / std::cosh(kVisibleB * (wavelength_nm - kVisibleCentre_nm));
  return kVisibleB * sech * sech / (tanh_end_ - tanh_start_);
}

TristimulusWeights hero_wavelength_rule(const HeroWavelengthSampler& sampler, Pcg32& rng, std::size_t samples) {
  if (samples < 1) throw InvalidArgument("hero_wavelength_rule: at least one sample");
  const std::size_t C = sampler.wavelengths_per_sample();
  const std::size_t n = C * samples;
  const double scale = 1.0 / static_cast<double>(n);
  const double step = 1.0 / static_cast<double>(C);
  std::vector<double> wavelengths(n);
  Eigen::Matrix3Xd W(3, static_cast<Eigen::Index>(n));
  for (std::size_t m = 0; m < samples; ++m) {
    const double u = rng.uniform();
    for (std::size_t j = 0; j < C; ++j) {
      double u_j = u + static_cast<double>(j) * step;  // as estimate()
      if (u_j >= 1.0) u_j -= 1.0;
      const WavelengthSample s = sampler.sample(u_j);
      wavelengths[m * C + j] = s.wavelength_nm;
      W.col(static_cast<Eigen::Index>(m * C + j)) = sampler.cmfs(s.wavelength_nm) * (scale / s.pdf);
    }
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return wavelengths[a] < wavelengths[b]; });
  TristimulusWeights rule;
  rule.name = "hero x" + std::to_string(samples) + " (" + std::to_string(n) + " wavelengths)";
  rule.wavelengths_nm.resize(n);
  rule.matrix.resize(3, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    rule.wavelengths_nm[i] = wavelengths[order[i]];
    rule.matrix.col(static_cast<Eigen::Index>(i)) = W.col(static_cast<Eigen::Index>(order[i]));
  }
  rule.shape = spanning_shape(rule.wavelengths_nm);
  return rule;
}

TristimulusWeights hero_wavelength_rule(const HeroWavelengthSampler& sampler, std::uint64_t seed, std::size_t samples) {
  Pcg32 rng(seed);
  return hero_wavelength_rule(sampler, rng, samples);
}

}  // namespace specshade
