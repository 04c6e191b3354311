#pragma once
// Hero-wavelength Monte Carlo estimation of tristimulus values (A. Wilkie, S. Nawaz, M. Droske,
// A. Weidlich, J. Hanika, "Hero Wavelength Spectral Sampling", EGSR 2014): each sample
// draws one hero wavelength and C - 1 companions rotated equally over the range in primary
// sample space, u_j = frac(u + j / C), λ_j = F⁻¹(u_j) (pbrt-v4's
// SampledWavelengths::SampleVisible, C = 4; with a uniform pdf this is Wilkie's rotation of
// λ by j Δ / C over the range Δ). Every λ_j has the marginal pdf p, so for M samples
//
//   X̂ = 1 / (C M) Σ_m Σ_j c̄(λ_mj) S(λ_mj) / p(λ_mj)
//
// is an unbiased estimate of ∫ c̄ S dλ over [start_nm, end_nm] (Wilkie et al.'s
// balance-heuristic weights are 1/C here: nothing else depends on λ); its standard deviation
// falls as 1 / √M (the M samples are independent). Pdfs:
// - Uniform: p = 1 / (end - start) (Wilkie et al.).
// - Visible: p ∝ sech²(0.0072 (λ - 538 nm)) (Radziszewski, Boryczko & Alda 2009, "An improved
//   technique for full spectral rendering"; pbrt-v4 VisibleWavelengthsPDF, Mitsuba 3
//   rgb_importance), here truncated to [start, end] and renormalised:
//   F(λ) = (tanh(B (λ - c)) - tanh(B (a - c))) / (tanh(B (b - c)) - tanh(B (a - c))).
//
// c̄ is looked up linearly in its 1 nm table over [start, end] and normalised so that the
// equal-energy spectrum E = 1 has expected luminance 1 (k = 1 / (l · ∫ c̄ dλ), the integral
// of the linearly interpolated table, i.e. its trapezoid sum). The expectation thus differs
// from 1 nm brute force only by the difference between that continuous integral and the
// 1 nm sum (below 1e-4 relative for smooth spectra: hero_wavelength_test).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "spectral/pcg32.hpp"
#include "spectral/spectral_distribution.hpp"
#include "spectral/integration/wavelength_rule.hpp"

namespace specshade {

enum class HeroPdf {
  Uniform,  // Wilkie et al. 2014
  Visible,  // sech² of Radziszewski et al. 2009 / pbrt-v4, truncated to the range
};

struct WavelengthSample {
  double wavelength_nm;
  double pdf;  // per nm
};

class HeroWavelengthSampler {
 public:
  // CMFs of 3 channels with luminance row l (as wavelength_rule.hpp); start and end whole nm,
  // start < end; wavelengths_per_sample C >= 1. Throws InvalidArgument.
  HeroWavelengthSampler(const MultiSpectralDistributions& cmfs, const Eigen::RowVector3d& luminance_row,
                        double start_nm, double end_nm, HeroPdf pdf = HeroPdf::Visible,
                        std::size_t wavelengths_per_sample = 4);

  double start_nm() const { return start_nm_; }
  double end_nm() const { return end_nm_; }
  HeroPdf pdf_kind() const { return pdf_; }
  std::size_t wavelengths_per_sample() const { return wavelengths_per_sample_; }

  // F⁻¹(u) for u in [0, 1) and its pdf p(λ) (per nm; p integrates to 1 over the range).
  WavelengthSample sample(double u) const {
    if (pdf_ == HeroPdf::Uniform) return {start_nm_ + u * (end_nm_ - start_nm_), 1.0 / (end_nm_ - start_nm_)};
    // λ = c + atanh(y) / B with y = t_a + u (t_b - t_a); p = B (1 - y²) / (t_b - t_a).
    // atanh(y) = ½ ln((1 + y) / (1 - y)): |y| <= tanh(B · 292 nm) < 0.98 for 360-830 nm, so the
    // quotient loses nothing, and one log is cheaper than std::atanh.
    const double y = tanh_start_ + u * (tanh_end_ - tanh_start_);
    const double atanh_y = 0.5 * std::log((1.0 + y) / (1.0 - y));
    const double wavelength_nm = std::clamp(kVisibleCentre_nm + atanh_y / kVisibleB, start_nm_, end_nm_);
    return {wavelength_nm, kVisibleB * (1.0 - y * y) / (tanh_end_ - tanh_start_)};
  }
  // p(λ), 0 outside [start, end].
  double pdf(double wavelength_nm) const;

  // Normalised c̄(λ) (E = 1 → luminance 1 per unit of ∫ dλ), linear in the 1 nm table, 0 outside.
  Eigen::Vector3d cmfs(double wavelength_nm) const {
    const double x = wavelength_nm - start_nm_;
    if (!(x >= 0.0) || x > end_nm_ - start_nm_) return Eigen::Vector3d::Zero();
    const std::size_t last = table_.size() / 3 - 1;
    const std::size_t j = std::min(static_cast<std::size_t>(x), last - 1);
    const double f = x - static_cast<double>(j);
    const double* a = table_.data() + 3 * j;
    return {a[0] + f * (a[3] - a[0]), a[1] + f * (a[4] - a[1]), a[2] + f * (a[5] - a[2])};
  }

  // The estimator X̂ above over `samples` hero samples, drawing one rng.uniform() per sample.
  // spectrum_at(λ) returns S(λ) for any λ in the range.
  template <class SpectrumAt>
  Eigen::Vector3d estimate(Pcg32& rng, std::size_t samples, SpectrumAt&& spectrum_at) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const double step = 1.0 / static_cast<double>(wavelengths_per_sample_);
    for (std::size_t m = 0; m < samples; ++m) {
      const double u = rng.uniform();
      for (std::size_t j = 0; j < wavelengths_per_sample_; ++j) {
        double u_j = u + static_cast<double>(j) * step;
        if (u_j >= 1.0) u_j -= 1.0;
        const WavelengthSample s = sample(u_j);
        sum += cmfs(s.wavelength_nm) * (spectrum_at(s.wavelength_nm) / s.pdf);
      }
    }
    return sum / static_cast<double>(wavelengths_per_sample_ * samples);
  }

 private:
  static constexpr double kVisibleB = 0.0072;           // 1/nm
  static constexpr double kVisibleCentre_nm = 538.0;
  double start_nm_, end_nm_;
  HeroPdf pdf_;
  std::size_t wavelengths_per_sample_;
  double tanh_start_ = 0.0, tanh_end_ = 0.0;
  std::vector<double> table_;  // normalised c̄ at start, start + 1, ..., end nm: 3 values each
};

// The same estimate as a random rule (tristimulus_weights.hpp): the C·M wavelengths drawn by `samples` hero
// samples from rng (the draws of estimate()) with weights c̄(λ) / (p(λ) C M), sorted by
// wavelength, so that integrate(rule, S at the nodes) == estimate(rng, samples, S) up to
// rounding. samples >= 1.
TristimulusWeights hero_wavelength_rule(const HeroWavelengthSampler& sampler, Pcg32& rng, std::size_t samples);
// With a fresh Pcg32(seed): deterministic for a seed.
TristimulusWeights hero_wavelength_rule(const HeroWavelengthSampler& sampler, std::uint64_t seed, std::size_t samples);

}  // namespace specshade
