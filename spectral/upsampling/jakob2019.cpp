#include "spectral/upsampling/jakob2019.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>

#include "spectral/colour/colour_models.hpp"
#include "spectral/errors.hpp"
#include "spectral/upsampling/jakob2019_table_file.hpp"

namespace specshade {

namespace {

// CIE 015:2018 §8.2.1 constants of the CIELAB function f (as XYZ_to_Lab).
constexpr double kLabEpsilon = 216.0 / 24389.0;
constexpr double kLabKappa = 24389.0 / 27.0;

// The infrared regulariser: the maximum of R over 730-830 nm against kInfraredRatio times its
// maximum over 400-700 nm.
constexpr std::array<double, 2> kInfraredNm{730.0, 830.0};
constexpr std::array<double, 2> kVisibleNm{400.0, 700.0};
constexpr double kInfraredRatio = kJakob2019InfraredRatio;

double smoothstep(double u) { return u * u * (3.0 - 2.0 * u); }

// d f(u) / du of CIELAB's f.
double lab_f_derivative(double u) { return u > kLabEpsilon ? 1.0 / (3.0 * std::cbrt(u * u)) : kLabKappa / 116.0; }

// dLab / dXYZ at XYZ, for white.
Eigen::Matrix3d lab_jacobian(const Eigen::Vector3d& XYZ, const Eigen::Vector3d& white) {
  const double dfx = lab_f_derivative(XYZ.x() / white.x()) / white.x();
  const double dfy = lab_f_derivative(XYZ.y() / white.y()) / white.y();
  const double dfz = lab_f_derivative(XYZ.z() / white.z()) / white.z();
  Eigen::Matrix3d J;
  J << 0.0, 116.0 * dfy, 0.0,
       500.0 * dfx, -500.0 * dfy, 0.0,
       0.0, 200.0 * dfy, -200.0 * dfz;
  return J;
}

// XYZ = W · R(c) over the space's nodes, and dXYZ/dc.
void XYZ_and_jacobian(const UpsamplingSpace& space, const Eigen::Vector3d& c, Eigen::Vector3d& XYZ,
                      Eigen::Matrix3d& dXYZ) {
  const auto& W = space.XYZ_weights;
  const Eigen::Index n = W.cols();
  const double dt = 1.0 / static_cast<double>(n - 1);
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d d0 = Eigen::Vector3d::Zero(), d1 = Eigen::Vector3d::Zero(), d2 = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const double x = (c[0] * t + c[1]) * t + c[2];
    const double s = std::sqrt(1.0 + x * x);
    const double R = x >= 0.0 ? 0.5 + 0.5 * x / s : 0.5 / (s * (s - x));
    const double dR = 0.5 / (s * s * s);
    const Eigen::Vector3d w = W.col(i);
    xyz += w * R;
    const Eigen::Vector3d g = w * dR;
    d2 += g;
    d1 += g * t;
    d0 += g * (t * t);
  }
  XYZ = xyz;
  dXYZ.col(0) = d0;
  dXYZ.col(1) = d1;
  dXYZ.col(2) = d2;
}

// Residuals (Lab rows, then the infrared hinge row when weight > 0) and their Jacobian.
struct Residuals {
  Eigen::Vector4d r;
  Eigen::Matrix<double, 4, 3> J;
  double lab_error;  // |Lab residual|
  double cost() const { return r.squaredNorm(); }
  bool infrared_active() const { return r[3] > 0.0; }
};

// Where over [start_nm, end_nm] the polynomial x(t), hence R, is largest: an end, or the vertex
// of a downward parabola inside the interval.
double argmax_t(const Eigen::Vector3d& c, const std::array<double, 2>& range_nm) {
  const double t0 = jakob2019_normalised_wavelength(range_nm[0]);
  const double t1 = jakob2019_normalised_wavelength(range_nm[1]);
  auto x = [&c](double t) { return (c[0] * t + c[1]) * t + c[2]; };
  double best = x(t0) >= x(t1) ? t0 : t1;
  if (c[0] < 0.0) {
    const double vertex = -c[1] / (2.0 * c[0]);
    if (vertex > t0 && vertex < t1 && x(vertex) > x(best)) best = vertex;
  }
  return best;
}

// The maximum of x over range_nm and its gradient in c (at an interior vertex dx/dt = 0, so
// the gradient is that of x at the fixed maximiser).
void max_and_gradient(const Eigen::Vector3d& c, const std::array<double, 2>& range_nm, double& x,
                      Eigen::RowVector3d& g) {
  const double t = argmax_t(c, range_nm);
  x = (c[0] * t + c[1]) * t + c[2];
  g = Eigen::RowVector3d(t * t, t, 1.0);
}

// The bound of the infrared row for c: the x at which R = kInfraredRatio × (max of R over
// 400-700 nm), +inf when that is >= 1 (no bound needed).
double infrared_reference(const Eigen::Vector3d& c) {
  double x;
  Eigen::RowVector3d unused;
  max_and_gradient(c, kVisibleNm, x, unused);
  const double bound_R = kInfraredRatio * jakob2019_sigmoid(x);
  if (bound_R >= 1.0) return std::numeric_limits<double>::infinity();
  const double u = 2.0 * bound_R - 1.0;
  return u / std::sqrt(1.0 - u * u);
}

// infrared_x_bound: the bound, held fixed during one fit (were it free, the fit could meet it
// by raising the visible instead of lowering the infrared). The row is on x, not R: S
// saturates, and a row on R would lose its gradient where R(λ) -> 1 in the infrared.
Residuals residuals(const UpsamplingSpace& space, const Eigen::Vector3d& target_Lab, const Eigen::Vector3d& c,
                    double infrared_weight, double infrared_x_bound) {
  Eigen::Vector3d XYZ;
  Eigen::Matrix3d dXYZ;
  XYZ_and_jacobian(space, c, XYZ, dXYZ);
  Residuals out;
  out.r.setZero();
  out.J.setZero();
  const Eigen::Vector3d lab_residual = space.Lab_of_XYZ(XYZ) - target_Lab;
  out.r.head<3>() = lab_residual;
  out.J.topRows<3>() = lab_jacobian(XYZ, space.white_XYZ) * dXYZ;
  out.lab_error = lab_residual.norm();
  if (infrared_weight > 0.0 && std::isfinite(infrared_x_bound)) {
    double x_ir;
    Eigen::RowVector3d g_ir;
    max_and_gradient(c, kInfraredNm, x_ir, g_ir);
    // Relative to the bound's size: in the tails R ~ 1 / (4 x²), so a relative change of x is
    // (twice) a relative change of R, alike at every brightness.
    const double scale = infrared_weight / (1.0 + std::abs(infrared_x_bound));
    const double excess = x_ir - infrared_x_bound;
    if (excess > 0.0) {
      out.r[3] = scale * excess;
      out.J.row(3) = scale * g_ir;
    }
  }
  return out;
}

// Levenberg-Marquardt (Marquardt's scaling by diag(JᵀJ)) from start. Stops after
// max_iterations, when the Lab error is <= tolerance with the infrared row inactive, or when
// no damped step lowers the cost any more.
Jakob2019Fit levenberg_marquardt_fixed_bound(const UpsamplingSpace& space, const Eigen::Vector3d& target_Lab,
                                             const Eigen::Vector3d& start, double infrared_weight, double bound,
                                             int max_iterations, double tolerance) {
  Eigen::Vector3d c = start;
  Residuals current = residuals(space, target_Lab, c, infrared_weight, bound);
  double lambda = 1e-4;
  int iteration = 0;
  for (; iteration < max_iterations; ++iteration) {
    if (current.lab_error <= tolerance && !current.infrared_active()) break;
    const Eigen::Matrix3d A = current.J.transpose() * current.J;
    const Eigen::Vector3d g = current.J.transpose() * current.r;
    const double floor = 1e-15 * (1.0 + A.trace());
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::Matrix3d damped = A;
      for (int d = 0; d < 3; ++d) damped(d, d) += lambda * (A(d, d) + floor);
      const Eigen::Vector3d step = damped.ldlt().solve(-g);
      const Eigen::Vector3d trial = c + step;
      // A trust bound: no step longer than 4 (1 + |c|), so the fit moves continuously.
      if (!step.allFinite() || !trial.allFinite() || step.norm() > 4.0 * (1.0 + c.norm())) {
        lambda *= 4.0;
        continue;
      }
      Residuals next = residuals(space, target_Lab, trial, infrared_weight, bound);
      if (next.cost() < current.cost()) {
        c = trial;
        current = next;
        lambda = std::max(lambda / 3.0, 1e-9);
        improved = true;
        break;
      }
      lambda *= 4.0;
    }
    if (!improved) break;
  }
  return Jakob2019Fit{c, current.lab_error, iteration, current.infrared_active()};
}

// With the infrared row: first the unregularised fit, whose visible maximum sets the bound;
// then the regularised fit, the bound updated from its solution and the fit repeated (at most
// 4 passes, until the bound moves by < 0.1 %).
Jakob2019Fit levenberg_marquardt(const UpsamplingSpace& space, const Eigen::Vector3d& target_Lab,
                                 const Eigen::Vector3d& start, double infrared_weight, int max_iterations,
                                 double tolerance) {
  if (infrared_weight <= 0.0)
    return levenberg_marquardt_fixed_bound(space, target_Lab, start, 0.0, 0.0, max_iterations, tolerance);
  Jakob2019Fit fit = levenberg_marquardt_fixed_bound(space, target_Lab, start, 0.0, 0.0, max_iterations, tolerance);
  double bound = infrared_reference(fit.coefficients);
  int iterations = fit.iterations;
  for (int pass = 0; pass < 4; ++pass) {
    fit = levenberg_marquardt_fixed_bound(space, target_Lab, fit.coefficients, infrared_weight, bound, max_iterations,
                                          tolerance);
    iterations += fit.iterations;
    const double next = infrared_reference(fit.coefficients);
    if (!std::isfinite(bound) || !std::isfinite(next) || std::abs(next - bound) <= 1e-3 * (1.0 + std::abs(bound)))
      break;
    bound = next;
  }
  fit.iterations = iterations;
  return fit;
}

// c2 of the constant spectrum R ≡ z (the inverse of S), 0 < z < 1.
double inverse_sigmoid(double z) {
  const double u = 2.0 * z - 1.0;
  return u / std::sqrt(1.0 - u * u);
}

}  // namespace

double jakob2019_infrared_weight(double infrared_weight, double largest_component) {
  constexpr double kFull = 0.05, kNone = 0.06;
  if (largest_component <= kFull) return infrared_weight;
  if (largest_component >= kNone) return 0.0;
  return infrared_weight * (1.0 - smoothstep((largest_component - kFull) / (kNone - kFull)));
}

double jakob2019_sigmoid(double x) {
  if (std::isinf(x)) return x > 0.0 ? 1.0 : 0.0;
  const double s = std::sqrt(1.0 + x * x);
  return x >= 0.0 ? 0.5 + 0.5 * x / s : 0.5 / (s * (s - x));
}

double jakob2019_reflectance(const Eigen::Vector3d& c, double wavelength_nm) {
  const double t = jakob2019_normalised_wavelength(wavelength_nm);
  return jakob2019_sigmoid((c[0] * t + c[1]) * t + c[2]);
}

void jakob2019_evaluate(const Eigen::Vector3d& c, std::span<const double> wavelengths_nm, std::span<double> out) {
  if (out.size() != wavelengths_nm.size())
    throw InvalidArgument(fmt::format("jakob2019_evaluate: {} wavelengths but {} outputs", wavelengths_nm.size(),
                                      out.size()));
  for (std::size_t i = 0; i < wavelengths_nm.size(); ++i) out[i] = jakob2019_reflectance(c, wavelengths_nm[i]);
}

Jakob2019Fit jakob2019_refine(const UpsamplingSpace& space, const Eigen::Vector3d& rgb, const Eigen::Vector3d& start,
                              double infrared_weight, int max_iterations, double tolerance_delta_E76) {
  check_upsampling_rgb(rgb, "jakob2019_refine");
  if (!start.allFinite()) throw InvalidArgument("jakob2019_refine: non-finite start coefficients");
  const Eigen::Vector3d target_Lab = space.Lab_of_XYZ(space.XYZ_of_RGB(rgb));
  if (rgb.maxCoeff() == 0.0) {
    const Residuals black = residuals(space, target_Lab, kJakob2019Black, 0.0, 0.0);
    return Jakob2019Fit{kJakob2019Black, black.lab_error, 0};
  }
  if (!(infrared_weight >= 0.0) || !std::isfinite(infrared_weight))
    throw InvalidArgument("jakob2019_refine: the infrared weight must be finite and >= 0");
  return levenberg_marquardt(space, target_Lab, start, jakob2019_infrared_weight(infrared_weight, rgb.maxCoeff()),
                             max_iterations, tolerance_delta_E76);
}

void Jakob2019Table::make_scale() {
  const int res = options_.resolution;
  if (res < 3) throw InvalidArgument(fmt::format("jakob2019 table: resolution must be >= 3, got {}", res));
  if (!(options_.infrared_weight >= 0.0) || !std::isfinite(options_.infrared_weight))
    throw InvalidArgument("jakob2019 table: the infrared weight must be finite and >= 0");
  scale_.resize(static_cast<std::size_t>(res));
  for (int k = 0; k < res; ++k) scale_[static_cast<std::size_t>(k)] = smoothstep(smoothstep(k / double(res - 1)));
}

Jakob2019Table::Jakob2019Table(const UpsamplingSpace& space, Jakob2019Options options, std::vector<double> nodes,
                               double max_node_delta_E76)
    : space_(&space), options_(options), data_(std::move(nodes)), max_node_delta_E76_(max_node_delta_E76) {
  make_scale();
  const std::size_t res = static_cast<std::size_t>(options_.resolution);
  if (data_.size() != 3 * res * res * res * 3)
    throw InvalidArgument(fmt::format("jakob2019 table: {} coefficients for resolution {}; expected 3 x {}^3 x 3 = {}",
                                      data_.size(), res, res, 3 * res * res * res * 3));
}

Jakob2019Table::Jakob2019Table(const UpsamplingSpace& space, Jakob2019Options options)
    : space_(&space), options_(options) {
  make_scale();
  const int res = options_.resolution;
  data_.assign(static_cast<std::size_t>(3) * res * res * res * 3, 0.0);

  // Start brightness: the node nearest z = 0.25, where fits converge easily from grey.
  int k_start = 0;
  for (int k = 0; k < res; ++k)
    if (std::abs(scale_[k] - 0.25) < std::abs(scale_[k_start] - 0.25)) k_start = k;

  const double w = options_.infrared_weight;
  std::array<double, 3> block_max_error{0.0, 0.0, 0.0};
  auto fit_block = [&](int l) {
    double max_error = 0.0;
    // The unregularised solutions, along which the continuation runs: a regularised dark fit
    // is a compromise and a poor start for its neighbour.
    std::vector<Eigen::Vector3d> exact(static_cast<std::size_t>(res) * res * res);
    auto exact_at = [&](int k, int j, int i) -> Eigen::Vector3d& {
      return exact[(static_cast<std::size_t>(k) * res + j) * res + i];
    };
    auto fit_node = [&](int k, int j, int i, const Eigen::Vector3d& start) {
      const double z = scale_[static_cast<std::size_t>(k)];
      Eigen::Vector3d rgb;
      rgb[l] = z;
      rgb[(l + 1) % 3] = z * i / double(res - 1);
      rgb[(l + 2) % 3] = z * j / double(res - 1);
      const Eigen::Vector3d target = space_->Lab_of_XYZ(space_->XYZ_of_RGB(rgb));
      Jakob2019Fit fit = levenberg_marquardt(*space_, target, start, 0.0, 200, 1e-9);
      exact_at(k, j, i) = fit.coefficients;
      const double weight = jakob2019_infrared_weight(w, z);
      // The bound is reached by continuation in its weight, from the exact solution.
      if (weight > 0.0) fit = levenberg_marquardt(*space_, target, fit.coefficients, weight, 200, 1e-9);
      const std::size_t at = index(l, k, j, i);
      for (int d = 0; d < 3; ++d) data_[at + d] = fit.coefficients[d];
      if (!fit.infrared_bound) max_error = std::max(max_error, fit.delta_E76);
    };
    // The chromatic plane of k_start, outwards from its grey (i = j = res - 1).
    const double z0 = scale_[static_cast<std::size_t>(k_start)];
    for (int j = res - 1; j >= 0; --j)
      for (int i = res - 1; i >= 0; --i) {
        Eigen::Vector3d start;
        if (i == res - 1 && j == res - 1)
          start = Eigen::Vector3d(0.0, 0.0, inverse_sigmoid(z0));
        else if (i == res - 1)
          start = exact_at(k_start, j + 1, i);
        else
          start = exact_at(k_start, j, i + 1);
        fit_node(k_start, j, i, start);
      }
    for (int k = k_start + 1; k < res; ++k)
      for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) fit_node(k, j, i, exact_at(k - 1, j, i));
    for (int k = k_start - 1; k >= 1; --k)
      for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) fit_node(k, j, i, exact_at(k + 1, j, i));
    for (int j = 0; j < res; ++j)
      for (int i = 0; i < res; ++i)
        for (int d = 0; d < 3; ++d) data_[index(l, 0, j, i) + d] = data_[index(l, 1, j, i) + d];
    block_max_error[static_cast<std::size_t>(l)] = max_error;
  };
  // The three blocks are independent: one thread each (an exception is passed on after all
  // have finished).
  std::array<std::exception_ptr, 3> errors;
  auto guarded = [&](int l) {
    try {
      fit_block(l);
    } catch (...) {
      errors[static_cast<std::size_t>(l)] = std::current_exception();
    }
  };
  std::thread second(guarded, 1), third(guarded, 2);
  guarded(0);
  second.join();
  third.join();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  max_node_delta_E76_ = *std::max_element(block_max_error.begin(), block_max_error.end());
}

std::size_t Jakob2019Table::index(int l, int k, int j, int i) const {
  const std::size_t res = static_cast<std::size_t>(options_.resolution);
  return ((((static_cast<std::size_t>(l) * res + k) * res + j) * res) + i) * 3;
}

Eigen::Vector3d Jakob2019Table::node(int l, int k, int j, int i) const {
  const std::size_t at = index(l, k, j, i);
  return Eigen::Vector3d(data_[at], data_[at + 1], data_[at + 2]);
}

Eigen::Vector3d Jakob2019Table::coefficients(const Eigen::Vector3d& rgb) const {
  check_upsampling_rgb(rgb, "jakob2019 coefficients");
  return coefficients_unchecked(rgb);
}

Eigen::Vector3d Jakob2019Table::coefficients_unchecked(const Eigen::Vector3d& rgb) const {
  int l = 0;
  if (rgb[1] > rgb[l]) l = 1;
  if (rgb[2] > rgb[l]) l = 2;
  const double z = rgb[l];
  if (z <= 0.0) return kJakob2019Black;
  const int res = options_.resolution;
  const double x = rgb[(l + 1) % 3] / z * (res - 1);
  const double y = rgb[(l + 2) % 3] / z * (res - 1);
  const int i = std::min(static_cast<int>(x), res - 2);
  const int j = std::min(static_cast<int>(y), res - 2);
  const double fx = x - i, fy = y - j;
  const auto upper = std::upper_bound(scale_.begin(), scale_.end(), z);
  const int k = std::clamp(static_cast<int>(upper - scale_.begin()) - 1, 0, res - 2);
  const double fz = (z - scale_[k]) / (scale_[k + 1] - scale_[k]);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) {
        const double weight = (dk ? fz : 1.0 - fz) * (dj ? fy : 1.0 - fy) * (di ? fx : 1.0 - fx);
        const std::size_t at = index(l, k + dk, j + dj, i + di);
        c += weight * Eigen::Vector3d(data_[at], data_[at + 1], data_[at + 2]);
      }
  return c;
}

std::array<Eigen::Vector3d, 8> Jakob2019Table::cell_nodes(const Eigen::Vector3d& rgb) const {
  check_upsampling_rgb(rgb, "jakob2019 cell_nodes");
  std::array<Eigen::Vector3d, 8> nodes;
  nodes.fill(kJakob2019Black);
  int l = 0;
  if (rgb[1] > rgb[l]) l = 1;
  if (rgb[2] > rgb[l]) l = 2;
  const double z = rgb[l];
  if (z <= 0.0) return nodes;
  const int res = options_.resolution;
  const int i = std::min(static_cast<int>(rgb[(l + 1) % 3] / z * (res - 1)), res - 2);
  const int j = std::min(static_cast<int>(rgb[(l + 2) % 3] / z * (res - 1)), res - 2);
  const auto upper = std::upper_bound(scale_.begin(), scale_.end(), z);
  const int k = std::clamp(static_cast<int>(upper - scale_.begin()) - 1, 0, res - 2);
  std::size_t n = 0;
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) nodes[n++] = node(l, k + dk, j + dj, i + di);
  return nodes;
}

const Jakob2019Table& jakob2019_table(std::string_view space_name, const Jakob2019Options& options) {
  const UpsamplingSpace& space = upsampling_space(space_name);
  static std::mutex mutex;
  static std::map<std::tuple<std::string, int, double>, std::unique_ptr<Jakob2019Table>> tables;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = tables[std::make_tuple(space.name, options.resolution, options.infrared_weight)];
  if (slot) return *slot;
  if (options == Jakob2019Options{})
    if (std::optional<Jakob2019Table> shipped = shipped_jakob2019_table(space))
      return *(slot = std::make_unique<Jakob2019Table>(std::move(*shipped)));
  return *(slot = std::make_unique<Jakob2019Table>(space, options));
}

Jakob2019Fit jakob2019_refine_from_table(const Jakob2019Table& table, const Eigen::Vector3d& rgb,
                                         double infrared_weight) {
  check_upsampling_rgb(rgb, "jakob2019");
  constexpr double kTolerance = 1e-6;
  const double w = infrared_weight;
  Jakob2019Fit best = jakob2019_refine(table.space(), rgb, table.coefficients_unchecked(rgb), w, 30, kTolerance);
  if (best.delta_E76 <= kTolerance || best.infrared_bound) return best;
  // Restarts; two in a row that end at the best error found (within 1 %) mean a minimum that
  // is not a solution: the input is out of reach of bounded reflectances of this family.
  int same_minimum = 0;
  for (const Eigen::Vector3d& start : table.cell_nodes(rgb)) {
    const Jakob2019Fit fit = jakob2019_refine(table.space(), rgb, start, w, 40, kTolerance);
    same_minimum = std::abs(fit.delta_E76 - best.delta_E76) <= 0.01 * best.delta_E76 ? same_minimum + 1 : 0;
    if (fit.delta_E76 < best.delta_E76) best = fit;
    if (best.delta_E76 <= kTolerance || same_minimum == 2) break;
  }
  return best;
}

Eigen::Vector3d jakob2019_coefficients(const Eigen::Vector3d& rgb, std::string_view space_name, bool refine,
                                       const Jakob2019Options& options) {
  check_upsampling_rgb(rgb, "jakob2019");
  const Jakob2019Table& table = jakob2019_table(space_name, options);
  if (!refine) return table.coefficients_unchecked(rgb);
  return jakob2019_refine_from_table(table, rgb, options.infrared_weight).coefficients;
}

}  // namespace specshade
