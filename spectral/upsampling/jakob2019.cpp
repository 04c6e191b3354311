#include "spectral/upsampling/jakob2019.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <tuple>

#include "spectral/colour/colour_models.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

// CIE 015:2018 §8.2.1 constants of the CIELAB function f (as XYZ_to_Lab).
constexpr double kLabEpsilon = 216.0 / 24389.0;
constexpr double kLabKappa = 24389.0 / 27.0;

// Wavelengths of the infrared regulariser, and its reference inside the visible.
constexpr std::array<double, 3> kInfraredNm{740.0, 785.0, 830.0};
constexpr double kReferenceNm = 700.0;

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

// dS/dx = 1 / (2 (1 + x²)^(3/2)).
double sigmoid_derivative(double x) {
  const double s = std::sqrt(1.0 + x * x);
  return 0.5 / (s * s * s);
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

// Residuals (Lab rows, then the regulariser's rows when weight > 0) and their Jacobian.
struct Residuals {
  Eigen::Matrix<double, 6, 1> r;
  Eigen::Matrix<double, 6, 3> J;
  double lab_error;  // |Lab residual|
  double cost() const { return r.squaredNorm(); }
};

Residuals residuals(const UpsamplingSpace& space, const Eigen::Vector3d& target_Lab, const Eigen::Vector3d& c,
                    double infrared_weight) {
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
  if (infrared_weight > 0.0) {
    auto value_and_gradient = [&c](double wavelength_nm, double& R, Eigen::RowVector3d& g) {
      const double t = jakob2019_normalised_wavelength(wavelength_nm);
      const double x = (c[0] * t + c[1]) * t + c[2];
      R = jakob2019_sigmoid(x);
      g = sigmoid_derivative(x) * Eigen::RowVector3d(t * t, t, 1.0);
    };
    double R_ref;
    Eigen::RowVector3d g_ref;
    value_and_gradient(kReferenceNm, R_ref, g_ref);
    for (std::size_t j = 0; j < kInfraredNm.size(); ++j) {
      double R;
      Eigen::RowVector3d g;
      value_and_gradient(kInfraredNm[j], R, g);
      out.r[3 + static_cast<Eigen::Index>(j)] = infrared_weight * (R - R_ref);
      out.J.row(3 + static_cast<Eigen::Index>(j)) = infrared_weight * (g - g_ref);
    }
  }
  return out;
}

// Levenberg-Marquardt (Marquardt's scaling by diag(JᵀJ)) from start. Stops after
// max_iterations, when the Lab error is <= tolerance (only without regulariser, where the
// minimum is 0), or when no damped step lowers the cost any more.
Jakob2019Fit levenberg_marquardt(const UpsamplingSpace& space, const Eigen::Vector3d& target_Lab,
                                 const Eigen::Vector3d& start, double infrared_weight, int max_iterations,
                                 double tolerance) {
  Eigen::Vector3d c = start;
  Residuals current = residuals(space, target_Lab, c, infrared_weight);
  double lambda = 1e-4;
  int iteration = 0;
  for (; iteration < max_iterations; ++iteration) {
    if (infrared_weight == 0.0 && current.lab_error <= tolerance) break;
    const Eigen::Matrix3d A = current.J.transpose() * current.J;
    const Eigen::Vector3d g = current.J.transpose() * current.r;
    const double floor = 1e-15 * (1.0 + A.trace());
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::Matrix3d damped = A;
      for (int d = 0; d < 3; ++d) damped(d, d) += lambda * (A(d, d) + floor);
      const Eigen::Vector3d step = damped.ldlt().solve(-g);
      const Eigen::Vector3d trial = c + step;
      if (!step.allFinite() || !trial.allFinite()) {
        lambda *= 4.0;
        continue;
      }
      Residuals next = residuals(space, target_Lab, trial, infrared_weight);
      if (next.cost() < current.cost()) {
        const double decrease = current.cost() - next.cost();
        c = trial;
        current = next;
        lambda = std::max(lambda / 3.0, 1e-9);
        improved = true;
        if (infrared_weight > 0.0 && decrease <= 1e-14 * (1.0 + current.cost())) iteration = max_iterations;
        break;
      }
      lambda *= 4.0;
    }
    if (!improved) break;
  }
  return Jakob2019Fit{c, current.lab_error, iteration};
}

// c2 of the constant spectrum R ≡ z (the inverse of S), 0 < z < 1.
double inverse_sigmoid(double z) {
  const double u = 2.0 * z - 1.0;
  return u / std::sqrt(1.0 - u * u);
}

}  // namespace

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
                              int max_iterations, double tolerance_delta_E76) {
  check_upsampling_rgb(rgb, "jakob2019_refine");
  if (!start.allFinite()) throw InvalidArgument("jakob2019_refine: non-finite start coefficients");
  const Eigen::Vector3d target_Lab = space.Lab_of_XYZ(space.XYZ_of_RGB(rgb));
  if (rgb.maxCoeff() == 0.0) {
    const Residuals black = residuals(space, target_Lab, kJakob2019Black, 0.0);
    return Jakob2019Fit{kJakob2019Black, black.lab_error, 0};
  }
  return levenberg_marquardt(space, target_Lab, start, 0.0, max_iterations, tolerance_delta_E76);
}

Jakob2019Table::Jakob2019Table(const UpsamplingSpace& space, Jakob2019Options options)
    : space_(&space), options_(options) {
  const int res = options_.resolution;
  if (res < 3) throw InvalidArgument(fmt::format("jakob2019 table: resolution must be >= 3, got {}", res));
  if (!(options_.infrared_weight >= 0.0) || !std::isfinite(options_.infrared_weight))
    throw InvalidArgument("jakob2019 table: the infrared weight must be finite and >= 0");
  scale_.resize(static_cast<std::size_t>(res));
  for (int k = 0; k < res; ++k) scale_[static_cast<std::size_t>(k)] = smoothstep(smoothstep(k / double(res - 1)));
  data_.assign(static_cast<std::size_t>(3) * res * res * res * 3, 0.0);

  // Start brightness: the node nearest z = 0.25, where fits converge easily from grey.
  int k_start = 0;
  for (int k = 0; k < res; ++k)
    if (std::abs(scale_[k] - 0.25) < std::abs(scale_[k_start] - 0.25)) k_start = k;

  const double w = options_.infrared_weight;
  std::array<double, 3> block_max_error{0.0, 0.0, 0.0};
  auto fit_block = [&](int l) {
    double max_error = 0.0;
    auto fit_node = [&](int k, int j, int i, const Eigen::Vector3d& start) {
      // Black (node 0) needs c2 -> -inf; it is fitted at a tenth of node 1's brightness.
      const double z = k == 0 ? scale_[1] / 10.0 : scale_[static_cast<std::size_t>(k)];
      Eigen::Vector3d rgb;
      rgb[l] = z;
      rgb[(l + 1) % 3] = z * i / double(res - 1);
      rgb[(l + 2) % 3] = z * j / double(res - 1);
      const Eigen::Vector3d target = space_->Lab_of_XYZ(space_->XYZ_of_RGB(rgb));
      const Jakob2019Fit fit = levenberg_marquardt(*space_, target, start, w, 200, 0.0);
      const std::size_t at = index(l, k, j, i);
      for (int d = 0; d < 3; ++d) data_[at + d] = fit.coefficients[d];
      max_error = std::max(max_error, fit.delta_E76);
    };
    // The chromatic plane of k_start, outwards from its grey (i = j = res - 1).
    const double z0 = scale_[static_cast<std::size_t>(k_start)];
    for (int j = res - 1; j >= 0; --j)
      for (int i = res - 1; i >= 0; --i) {
        Eigen::Vector3d start;
        if (i == res - 1 && j == res - 1)
          start = Eigen::Vector3d(0.0, 0.0, inverse_sigmoid(z0));
        else if (i == res - 1)
          start = node(l, k_start, j + 1, i);
        else
          start = node(l, k_start, j, i + 1);
        fit_node(k_start, j, i, start);
      }
    for (int k = k_start + 1; k < res; ++k)
      for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) fit_node(k, j, i, node(l, k - 1, j, i));
    for (int k = k_start - 1; k >= 0; --k)
      for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) fit_node(k, j, i, node(l, k + 1, j, i));
    block_max_error[static_cast<std::size_t>(l)] = max_error;
  };
  // The three blocks are independent.
  std::thread second(fit_block, 1), third(fit_block, 2);
  fit_block(0);
  second.join();
  third.join();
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

const Jakob2019Table& jakob2019_table(std::string_view space_name, const Jakob2019Options& options) {
  const UpsamplingSpace& space = upsampling_space(space_name);
  static std::mutex mutex;
  static std::map<std::tuple<std::string, int, double>, std::unique_ptr<Jakob2019Table>> tables;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = tables[std::make_tuple(space.name, options.resolution, options.infrared_weight)];
  if (!slot) slot = std::make_unique<Jakob2019Table>(space, options);
  return *slot;
}

Eigen::Vector3d jakob2019_coefficients(const Eigen::Vector3d& rgb, std::string_view space_name, bool refine,
                                       const Jakob2019Options& options) {
  check_upsampling_rgb(rgb, "jakob2019");
  const Jakob2019Table& table = jakob2019_table(space_name, options);
  const Eigen::Vector3d c = table.coefficients_unchecked(rgb);
  if (!refine) return c;
  return jakob2019_refine(table.space(), rgb, c).coefficients;
}

}  // namespace specshade
