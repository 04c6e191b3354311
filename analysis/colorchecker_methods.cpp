#include "analysis/colorchecker_methods.hpp"

#include "analysis/timing_spread.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "analysis/error_statistics.hpp"
#include "spectral/colour/colour_difference.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/integration/linear_basis.hpp"
#include "spectral/pcg32.hpp"
#include "spectral/tristimulus.hpp"
#include "spectral/integration/wavelength_rule.hpp"

namespace specshade {

namespace {

using Clock = std::chrono::steady_clock;

const Eigen::RowVector3d kLuminanceXYZ(0.0, 1.0, 0.0);

Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<double> grid_1nm(const MethodSettings& settings) {
  return SpectralShape{settings.start_nm, settings.end_nm, 1.0}.wavelengths_nm();
}

// Y₁(S) = Σ ȳ S / Σ ȳ on the 1 nm grid: the luminance of the light by the reference, on the
// scale of the rules (E = 1 has luminance 1).
double light_luminance_1nm(const SpectralDistribution& light, const MultiSpectralDistributions& cmfs,
                           const MethodSettings& settings) {
  const Eigen::VectorXd y = cmfs_1nm(cmfs, settings.start_nm, settings.end_nm).col(1);
  const Eigen::VectorXd S = to_vector(light.sample(grid_1nm(settings)));
  const double Y = y.dot(S) / y.sum();
  if (!std::isfinite(Y) || !(Y > 0.0))
    throw InvalidArgument("light '" + light.name() + "' has no positive luminance over the range");
  return Y;
}

// Patch values at nodes (nodes x patches), each with its own interpolation and extrapolation.
Eigen::MatrixXd reflectances_at(const MultiSpectralDistributions& reflectances, const std::vector<double>& nodes) {
  return reflectances.resampled(nodes).values();
}

// A point rule: XYZ_p = Σ_i W_i R_p(λ_i) [S(λ_i)], the scale folded into W.
class PointRuleMethod final : public PreparedMethod {
 public:
  PointRuleMethod(const TristimulusWeights& rule, double scale, const MultiSpectralDistributions& reflectances,
                  const SpectralDistribution* light)
      : W_(rule.matrix * scale), R_(reflectances_at(reflectances, rule.wavelengths_nm)) {
    if (light != nullptr) S_ = to_vector(light->sample(rule.wavelengths_nm));
  }
  void compute(std::span<Eigen::Vector3d> XYZ) const override {
    const Eigen::Index n = W_.cols();
    const double* w = W_.data();
    const double* s = S_.size() > 0 ? S_.data() : nullptr;
    for (Eigen::Index p = 0; p < R_.cols(); ++p) {
      const double* r = R_.col(p).data();
      double X = 0.0, Y = 0.0, Z = 0.0;
      if (s != nullptr) {
        for (Eigen::Index i = 0; i < n; ++i) {
          const double v = r[i] * s[i];
          X += w[3 * i] * v;
          Y += w[3 * i + 1] * v;
          Z += w[3 * i + 2] * v;
        }
      } else {
        for (Eigen::Index i = 0; i < n; ++i) {
          X += w[3 * i] * r[i];
          Y += w[3 * i + 1] * r[i];
          Z += w[3 * i + 2] * r[i];
        }
      }
      XYZ[static_cast<std::size_t>(p)] = Eigen::Vector3d(X, Y, Z);
    }
  }
  std::size_t spectrum_count() const override { return static_cast<std::size_t>(R_.cols()); }
  std::size_t wavelength_count() const override { return static_cast<std::size_t>(W_.cols()); }

 private:
  Eigen::Matrix3Xd W_;
  Eigen::MatrixXd R_;  // nodes x patches
  Eigen::VectorXd S_;  // light at the nodes; empty when folded into W_ (E308)
};

// The ColorChecker's exact path: the 1 nm reference is linear in the patch values at their
// own wavelengths (their interpolation to 1 nm is a matrix L), so XYZ_p = (W₁ diag(S₁) L) R_p
// with the product folded once: the reference to rounding, at the cost of the data's own
// sampling (36 values for the BabelColor 380-730 nm, 10 nm patches). The batch path of
// tristimulus.hpp (msds_to_XYZ) folds the same way.
class FoldedReferenceMethod final : public PreparedMethod {
 public:
  FoldedReferenceMethod(const SpectralDistribution& light, const MultiSpectralDistributions& reflectances,
                        const MethodSettings& settings)
      : R_(reflectances.values()) {
    const std::vector<double>& native = reflectances.wavelengths_nm();
    const auto n = static_cast<Eigen::Index>(native.size());
    std::vector<std::string> labels(native.size(), "e");
    // L: the interpolation of each unit vector e_j on the native wavelengths, at 1 nm.
    const MultiSpectralDistributions unit(native, Eigen::MatrixXd::Identity(n, n), labels, "unit", reflectances.interpolation(),
                                          reflectances.extrapolation());
    const Eigen::MatrixXd L = unit.resampled(grid_1nm(settings)).values();
    const TristimulusWeights weights =
        tristimulus_weights(settings.observer, &light, TristimulusMethod::Integration, {settings.start_nm, settings.end_nm, 1.0});
    W_ = weights.matrix * L;
  }
  void compute(std::span<Eigen::Vector3d> XYZ) const override {
    for (Eigen::Index p = 0; p < R_.cols(); ++p) XYZ[static_cast<std::size_t>(p)] = W_ * R_.col(p);
  }
  std::size_t spectrum_count() const override { return static_cast<std::size_t>(R_.cols()); }
  std::size_t wavelength_count() const override { return static_cast<std::size_t>(W_.cols()); }

 private:
  Eigen::Matrix3Xd W_;
  Eigen::MatrixXd R_;  // native wavelengths x patches
};

// Hero wavelengths: R_p and S looked up linearly in 1 nm tables at the sampled wavelengths.
class HeroMethod final : public PreparedMethod {
 public:
  HeroMethod(const MultiSpectralDistributions& cmfs, HeroPdf pdf, std::size_t samples, double scale,
             const MultiSpectralDistributions& reflectances, const SpectralDistribution& light,
             const MethodSettings& settings)
      : sampler_(cmfs, kLuminanceXYZ, settings.start_nm, settings.end_nm, pdf, 4),
        samples_(samples),
        seed_(settings.hero_seed),
        scale_(scale),
        R_(reflectances_at(reflectances, grid_1nm(settings))),
        S_(to_vector(light.sample(grid_1nm(settings)))) {
    if (samples < 1) throw InvalidArgument("hero wavelength: at least one sample");
  }
  void compute(std::span<Eigen::Vector3d> XYZ) const override {
    const double start = sampler_.start_nm();
    const std::size_t last = static_cast<std::size_t>(S_.size()) - 1;
    const double* s = S_.data();
    for (Eigen::Index p = 0; p < R_.cols(); ++p) {
      const double* r = R_.col(p).data();
      Pcg32 rng(seed_, static_cast<std::uint64_t>(p));
      const Eigen::Vector3d estimate = sampler_.estimate(rng, samples_, [&](double wavelength_nm) {
        const double x = wavelength_nm - start;
        const std::size_t j = std::min(static_cast<std::size_t>(x), last - 1);
        const double f = x - static_cast<double>(j);
        return (r[j] + f * (r[j + 1] - r[j])) * (s[j] + f * (s[j + 1] - s[j]));
      });
      XYZ[static_cast<std::size_t>(p)] = scale_ * estimate;
    }
  }
  std::size_t spectrum_count() const override { return static_cast<std::size_t>(R_.cols()); }
  std::size_t wavelength_count() const override { return 4 * samples_; }

 private:
  HeroWavelengthSampler sampler_;
  std::size_t samples_;
  std::uint64_t seed_;
  double scale_;
  Eigen::MatrixXd R_;  // 1 nm x patches
  Eigen::VectorXd S_;  // light at 1 nm
};

// Peercy 1993: XYZ_p = T (R_p ℓ).
class LinearBasisMethod final : public PreparedMethod {
 public:
  LinearBasisMethod(const MultiSpectralDistributions& cmfs, std::size_t m, double scale,
                    const MultiSpectralDistributions& reflectances, const SpectralDistribution& light,
                    const MethodSettings& settings) {
    const SpectralShape shape{settings.start_nm, settings.end_nm, 1.0};
    const std::vector<double> grid = shape.wavelengths_nm();
    const Eigen::VectorXd S = to_vector(light.sample(grid));
    const auto& training = dataset(settings.basis_training_dataset).distributions;
    const Eigen::MatrixXd train_R = reflectances_at(training, grid);
    Eigen::MatrixXd train(train_R.rows(), train_R.cols() + 1);
    train.leftCols(train_R.cols()) = S.asDiagonal() * train_R;
    train.col(train_R.cols()) = S;
    const LinearBasis basis = linear_basis(train, shape, m);
    T_ = tristimulus_matrix(basis, cmfs, kLuminanceXYZ) * scale;
    ell_ = project(basis, S);
    const Eigen::MatrixXd R = reflectances_at(reflectances, grid);
    const auto mm = static_cast<Eigen::Index>(m);
    products_.resize(mm * mm, R.cols());
    for (Eigen::Index p = 0; p < R.cols(); ++p) products_.col(p) = product_matrix(basis, R.col(p)).reshaped();
  }
  void compute(std::span<Eigen::Vector3d> XYZ) const override {
    const Eigen::Index m = ell_.size();
    const double* ell = ell_.data();
    const double* t = T_.data();
    for (Eigen::Index p = 0; p < products_.cols(); ++p) {
      const double* R = products_.col(p).data();  // column-major m x m (symmetric)
      double X = 0.0, Y = 0.0, Z = 0.0;
      for (Eigen::Index a = 0; a < m; ++a) {
        double c = 0.0;  // (R_p ℓ)_a
        for (Eigen::Index b = 0; b < m; ++b) c += R[a + m * b] * ell[b];
        X += t[3 * a] * c;
        Y += t[3 * a + 1] * c;
        Z += t[3 * a + 2] * c;
      }
      XYZ[static_cast<std::size_t>(p)] = Eigen::Vector3d(X, Y, Z);
    }
  }
  std::size_t spectrum_count() const override { return static_cast<std::size_t>(products_.cols()); }
  std::size_t wavelength_count() const override { return static_cast<std::size_t>(ell_.size()); }

 private:
  Eigen::Matrix3Xd T_;
  Eigen::VectorXd ell_;
  Eigen::MatrixXd products_;  // m² x patches: R_p = Bᵀ diag(r_p) B
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Per-spectrum time of prepared.compute over runs of `repeats` passes lasting >= min_run_seconds.
TimingSpread ns_per_spectrum(const PreparedMethod& prepared, const MethodSettings& settings) {
  if (settings.timing_runs == 0) return timing_spread({});
  std::vector<Eigen::Vector3d> out(prepared.spectrum_count());
  const auto run = [&](std::size_t repeats) {
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < repeats; ++i) prepared.compute(out);
    return seconds_since(t0);
  };
  std::size_t repeats = 1;
  for (double t = run(repeats); t < settings.min_run_seconds && repeats < (std::size_t{1} << 40); t = run(repeats)) {
    const double factor = t > 0.0 ? 1.2 * settings.min_run_seconds / t : 10.0;
    repeats = std::max(2 * repeats, static_cast<std::size_t>(std::ceil(static_cast<double>(repeats) * std::min(factor, 1000.0))));
  }
  std::vector<double> ns;
  for (std::size_t r = 0; r < settings.timing_runs; ++r)
    ns.push_back(run(repeats) * 1e9 / static_cast<double>(repeats * out.size()));
  return timing_spread(std::move(ns));
}

}  // namespace

std::string to_string(MethodFamily family) {
  switch (family) {
    case MethodFamily::BruteForce: return "brute force";
    case MethodFamily::ASTME2022: return "ASTM E2022 (E)";
    case MethodFamily::ASTME308: return "ASTM E308";
    case MethodFamily::GaussianQuadrature: return "Gaussian quadrature";
    case MethodFamily::HeroWavelength: return "hero wavelength";
    case MethodFamily::LinearBasis: return "linear basis";
    case MethodFamily::RGBShortcut: return "RGB shortcut";
    case MethodFamily::ExactPath: return "exact path";
  }
  return "?";
}

std::string method_name(const IntegrationMethod& method) {
  const std::string p = std::to_string(method.parameter);
  switch (method.family) {
    case MethodFamily::BruteForce: return "brute force " + p + " nm";
    case MethodFamily::ASTME2022: return "ASTM E2022 (E) " + p + " nm";
    case MethodFamily::ASTME308: return "ASTM E308 " + p + " nm";
    case MethodFamily::GaussianQuadrature: return "Gauss k=" + p;
    case MethodFamily::HeroWavelength:
      return std::string(method.hero_pdf == HeroPdf::Visible ? "hero visible x" : "hero uniform x") + p;
    case MethodFamily::LinearBasis: return "Peercy m=" + p;
    case MethodFamily::RGBShortcut: return "RGB shortcut";
    case MethodFamily::ExactPath: return "exact 1 nm folded";
  }
  return "?";
}

std::vector<IntegrationMethod> studied_integration_methods() {
  std::vector<IntegrationMethod> methods;
  for (std::size_t interval : {1, 5, 10, 20}) methods.push_back({MethodFamily::BruteForce, interval});
  for (std::size_t interval : {10, 20}) methods.push_back({MethodFamily::ASTME2022, interval});
  for (std::size_t interval : {10, 20}) methods.push_back({MethodFamily::ASTME308, interval});
  for (std::size_t k : {3, 4, 6, 8, 12, 16}) methods.push_back({MethodFamily::GaussianQuadrature, k});
  for (HeroPdf pdf : {HeroPdf::Visible, HeroPdf::Uniform})
    for (std::size_t M : {1, 4, 16, 64}) methods.push_back({MethodFamily::HeroWavelength, M, pdf});
  for (std::size_t m : {3, 4, 6, 8, 12}) methods.push_back({MethodFamily::LinearBasis, m});
  methods.push_back({MethodFamily::ExactPath, 0});
  return methods;
}

std::unique_ptr<PreparedMethod> prepare_method(const IntegrationMethod& method, const SpectralDistribution& light,
                                               const MultiSpectralDistributions& reflectances,
                                               const MethodSettings& settings) {
  if (reflectances.channel_count() == 0) throw InvalidArgument("prepare_method: no reflectances");
  const MultiSpectralDistributions& cmfs = cmfs_XYZ(settings.observer);
  const double start = settings.start_nm, end = settings.end_nm;
  const auto parameter = static_cast<double>(method.parameter);
  if (method.family == MethodFamily::ExactPath) return std::make_unique<FoldedReferenceMethod>(light, reflectances, settings);
  if (method.family == MethodFamily::ASTME308)  // the light is in the weights; R ≡ 1 → Y = 100
    return std::make_unique<PointRuleMethod>(astm_e308_rule(cmfs, kLuminanceXYZ, light, start, end, parameter), 100.0,
                                             reflectances, nullptr);
  const double scale = 100.0 / light_luminance_1nm(light, cmfs, settings);
  switch (method.family) {
    case MethodFamily::BruteForce:
      return std::make_unique<PointRuleMethod>(brute_force_rule(cmfs, kLuminanceXYZ, start, end, parameter), scale,
                                               reflectances, &light);
    case MethodFamily::ASTME2022:
      return std::make_unique<PointRuleMethod>(astm_e2022_rule(cmfs, kLuminanceXYZ, start, end, parameter), scale,
                                               reflectances, &light);
    case MethodFamily::GaussianQuadrature:
      return std::make_unique<PointRuleMethod>(
          gaussian_quadrature_rule(cmfs, kLuminanceXYZ, start, end, method.parameter), scale, reflectances, &light);
    case MethodFamily::HeroWavelength:
      return std::make_unique<HeroMethod>(cmfs, method.hero_pdf, method.parameter, scale, reflectances, light, settings);
    case MethodFamily::LinearBasis:
      return std::make_unique<LinearBasisMethod>(cmfs, method.parameter, scale, reflectances, light, settings);
    case MethodFamily::ASTME308:
    case MethodFamily::RGBShortcut:
    case MethodFamily::ExactPath: break;
  }
  throw InvalidArgument("prepare_method: " + to_string(method.family) + " is a method for scenes, not for spectra");
}

ReferenceColours reference_colours(const SpectralDistribution& light, const MultiSpectralDistributions& reflectances,
                                   const MethodSettings& settings) {
  const TristimulusWeights weights = tristimulus_weights(settings.observer, &light, TristimulusMethod::Integration,
                                                         {settings.start_nm, settings.end_nm, 1.0});
  return {msds_to_XYZ(reflectances, weights), weights.matrix.rowwise().sum()};
}

std::vector<MethodRow> evaluate_methods(const SpectralDistribution& light, const MultiSpectralDistributions& reflectances,
                                        std::span<const IntegrationMethod> methods, const MethodSettings& settings) {
  const ReferenceColours reference = reference_colours(light, reflectances, settings);
  const std::size_t count = reflectances.channel_count();
  std::vector<Eigen::Vector3d> reference_Lab(count);
  for (std::size_t p = 0; p < count; ++p)
    reference_Lab[p] = XYZ_to_Lab(reference.XYZ.col(static_cast<Eigen::Index>(p)), reference.white_XYZ);

  std::vector<MethodRow> rows;
  for (const IntegrationMethod& method : methods) {
    std::unique_ptr<PreparedMethod> prepared;
    std::vector<double> setup_ns;
    for (std::size_t r = 0; r < std::max<std::size_t>(1, settings.setup_runs); ++r) {
      const auto t0 = Clock::now();
      prepared = prepare_method(method, light, reflectances, settings);
      setup_ns.push_back(seconds_since(t0) * 1e9);
    }
    std::vector<Eigen::Vector3d> XYZ(count);
    prepared->compute(XYZ);
    std::vector<double> delta_E(count);
    for (std::size_t p = 0; p < count; ++p)
      delta_E[p] = delta_E_CIE2000(reference_Lab[p], XYZ_to_Lab(XYZ[p], reference.white_XYZ));
    const ErrorStatistics stats = error_statistics(delta_E);

    MethodRow row;
    row.name = method_name(method);
    row.family = method.family;
    row.parameter = method.parameter;
    row.wavelengths = prepared->wavelength_count();
    const TimingSpread time = ns_per_spectrum(*prepared, settings);
    row.ns_per_spectrum = time.median;
    row.ns_min = time.min;
    row.ns_max = time.max;
    row.setup_ns = timing_spread(std::move(setup_ns)).median;
    row.delta_E00_mean = stats.mean;
    row.delta_E00_p95 = stats.p95;
    row.delta_E00_max = stats.max;
    rows.push_back(row);
  }
  return rows;
}

std::vector<MethodRow> evaluate_colorchecker_methods(const SpectralDistribution& light, const MethodSettings& settings) {
  const auto methods = studied_integration_methods();
  return evaluate_methods(light, dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions, methods,
                          settings);
}

std::optional<MethodRow> fastest_within_tolerance(std::span<const MethodRow> rows, double max_delta_E00) {
  if (!std::isfinite(max_delta_E00) || max_delta_E00 < 0.0)
    throw InvalidArgument("fastest_within_tolerance: the tolerance must be finite and >= 0, got " +
                          std::to_string(max_delta_E00));
  const MethodRow* best = nullptr;
  for (const MethodRow& row : rows) {
    if (!std::isfinite(row.ns_per_spectrum) || !std::isfinite(row.delta_E00_max)) continue;
    if (row.delta_E00_max > max_delta_E00) continue;
    if (best == nullptr || row.ns_per_spectrum < best->ns_per_spectrum ||
        (row.ns_per_spectrum == best->ns_per_spectrum && row.delta_E00_max < best->delta_E00_max))
      best = &row;
  }
  if (best == nullptr) return std::nullopt;
  return *best;
}

std::vector<MethodRow> tied_within_tolerance(std::span<const MethodRow> rows, const MethodRow& best, double max_delta_E00) {
  std::vector<MethodRow> out;
  const TimingSpread best_time{best.ns_per_spectrum, best.ns_min, best.ns_max};
  for (const MethodRow& row : rows) {
    if (row.name == best.name || !std::isfinite(row.ns_per_spectrum) || !(row.delta_E00_max <= max_delta_E00)) continue;
    if (tied(best_time, TimingSpread{row.ns_per_spectrum, row.ns_min, row.ns_max})) out.push_back(row);
  }
  return out;
}

std::string format_method_table(std::span<const MethodRow> rows) {
  std::string out = fmt::format("{:<22} {:<20} {:>6} {:>10} {:>12} {:>10} {:>10} {:>10}\n", "method", "family", "nodes",
                                "ns/spec", "setup us", "dE00 mean", "dE00 p95", "dE00 max");
  for (const MethodRow& row : rows)
    out += fmt::format("{:<22} {:<20} {:>6} {:>10.1f} {:>12.1f} {:>10.2e} {:>10.2e} {:>10.2e}\n", row.name,
                       to_string(row.family), row.wavelengths, row.ns_per_spectrum, row.setup_ns * 1e-3,
                       row.delta_E00_mean, row.delta_E00_p95, row.delta_E00_max);
  return out;
}

}  // namespace specshade
