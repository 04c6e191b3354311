#include "spectral/interpolation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "spectral/enum_names.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

constexpr std::array kInterpolationNames{EnumName<Interpolation>{Interpolation::Auto, "auto"},
                                         EnumName<Interpolation>{Interpolation::Sprague, "sprague"},
                                         EnumName<Interpolation>{Interpolation::CubicSpline, "cubic-spline"},
                                         EnumName<Interpolation>{Interpolation::CubicSpline, "spline"},
                                         EnumName<Interpolation>{Interpolation::Linear, "linear"}};
constexpr std::array kExtrapolationNames{EnumName<Extrapolation>{Extrapolation::Constant, "constant"},
                                         EnumName<Extrapolation>{Extrapolation::Zero, "zero"}};

}  // namespace

Interpolation parse_interpolation(std::string_view name) { return parse_enum(name, kInterpolationNames, "interpolation"); }

Extrapolation parse_extrapolation(std::string_view name) { return parse_enum(name, kExtrapolationNames, "extrapolation"); }

std::string to_string(Interpolation method) { return enum_name(method, kInterpolationNames); }

std::string to_string(Extrapolation method) { return enum_name(method, kExtrapolationNames); }

bool is_uniform_grid(std::span<const double> x) {
  if (x.size() < 3) return true;
  const double step = (x.back() - x.front()) / static_cast<double>(x.size() - 1);
  for (std::size_t i = 1; i < x.size(); ++i)
    if (std::abs((x[i] - x[i - 1]) - step) > 1e-9 * std::abs(step)) return false;
  return true;
}

Interpolation resolve_interpolation(Interpolation method, std::span<const double> x) {
  const bool uniform = is_uniform_grid(x);
  if (method == Interpolation::Auto) method = uniform ? Interpolation::Sprague : Interpolation::CubicSpline;
  if (method == Interpolation::Sprague && x.size() < 6) method = Interpolation::CubicSpline;
  if (method == Interpolation::CubicSpline && x.size() < 4) method = Interpolation::Linear;
  return method;
}

namespace {

void check_grid(std::span<const double> x) {
  if (x.empty()) throw InvalidArgument("interpolation: no source samples");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) throw InvalidArgument("interpolation: non-finite wavelength");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw InvalidArgument("interpolation: wavelengths must be strictly increasing (" + std::to_string(x[i - 1]) +
                            " then " + std::to_string(x[i]) + " nm)");
  }
}

// Index i with x[i] <= q < x[i+1], clamped to [0, n-2].
std::size_t interval_index(std::span<const double> x, double q) {
  const auto it = std::upper_bound(x.begin(), x.end(), q);
  const std::ptrdiff_t i = (it - x.begin()) - 1;
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(i, 0, static_cast<std::ptrdiff_t>(x.size()) - 2));
}

// Sprague weights of one target q on the source samples. CIE 167:2005 eq. and the
// boundary coefficients of Westland, Ripamonti & Cheung, "Computational Colour Science"
// (2012) table 5.1 as used by colour-science.
constexpr std::array<std::array<double, 6>, 4> kSpragueBoundary{{
    {884, -1960, 3033, -2648, 1080, -180},
    {508, -540, 488, -367, 144, -24},
    {-24, 144, -367, 488, -540, 508},
    {-180, 1080, -2648, 3033, -1960, 884},
}};

// Adds weight·(extended point e) to row, where e indexes the source extended by two points
// on either side (e = 0, 1 are before x[0]; e = n+2, n+3 after x[n-1]).
void add_extended(std::vector<double>& row, std::size_t n, std::ptrdiff_t e, double weight) {
  if (e >= 2 && e < static_cast<std::ptrdiff_t>(n) + 2) {
    row[static_cast<std::size_t>(e - 2)] += weight;
    return;
  }
  const auto& c = e == 0 ? kSpragueBoundary[0]
                : e == 1 ? kSpragueBoundary[1]
                : e == static_cast<std::ptrdiff_t>(n) + 2 ? kSpragueBoundary[2]
                                                          : kSpragueBoundary[3];
  const std::size_t first = e < 2 ? 0 : n - 6;
  for (std::size_t j = 0; j < 6; ++j) row[first + j] += weight * c[j] / 209.0;
}

// Adds the weights of target q to row (zero on entry) and returns the range [first, last) of
// entries it touched: six neighbours, or the six end samples near a boundary.
std::pair<std::size_t, std::size_t> sprague_row(std::span<const double> x, double q, std::vector<double>& row) {
  const std::size_t n = x.size();
  const double h = (x.back() - x.front()) / static_cast<double>(n - 1);
  std::size_t i = interval_index(x, q);
  double t = (q - x[i]) / h;
  // Exact nodes return the node value exactly.
  if (t == 0.0) { row[i] += 1.0; return {i, i + 1}; }
  if (t == 1.0) { row[i + 1] += 1.0; return {i + 1, i + 2}; }
  // Coefficients a0..a5 of the quintic on [x_i, x_i+1] in terms of r_{i-2}..r_{i+3}.
  static constexpr double a[6][6] = {
      {0, 0, 24, 0, 0, 0},
      {2, -16, 0, 16, -2, 0},
      {-1, 16, -30, 16, -1, 0},
      {-9, 39, -70, 66, -33, 7},
      {13, -64, 126, -124, 61, -12},
      {-5, 25, -50, 50, -25, 5},
  };
  double tp[6] = {1, t, t * t, t * t * t, t * t * t * t, t * t * t * t * t};
  for (std::size_t j = 0; j < 6; ++j) {
    double w = 0;
    for (std::size_t p = 0; p < 6; ++p) w += a[p][j] * tp[p];
    // extended index of r_{i-2+j} is (i + 2) - 2 + j
    add_extended(row, n, static_cast<std::ptrdiff_t>(i + j), w / 24.0);
  }
  // Extended points i .. i+5 are samples i-2 .. i+3; the boundary ones spread over the first
  // or last six samples (n >= 6 here).
  const std::size_t first = i < 2 ? 0 : std::min(i - 2, n - 6);
  const std::size_t last = i + 4 > n ? n : std::max<std::size_t>(i + 4, 6);
  return {first, last};
}

// Slopes of the not-a-knot cubic spline (scipy.interpolate.CubicSpline's system).
std::vector<double> spline_slopes(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = x.size();
  std::vector<double> dx(n - 1), slope(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    dx[i] = x[i + 1] - x[i];
    slope[i] = (y[i + 1] - y[i]) / dx[i];
  }
  std::vector<double> lower(n, 0.0), diag(n, 0.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    lower[i] = dx[i];
    diag[i] = 2.0 * (dx[i - 1] + dx[i]);
    upper[i] = dx[i - 1];
    rhs[i] = 3.0 * (dx[i] * slope[i - 1] + dx[i - 1] * slope[i]);
  }
  const double d0 = x[2] - x[0];
  diag[0] = dx[1];
  upper[0] = d0;
  rhs[0] = ((dx[0] + 2.0 * d0) * dx[1] * slope[0] + dx[0] * dx[0] * slope[1]) / d0;
  const double dn = x[n - 1] - x[n - 3];
  lower[n - 1] = dn;
  diag[n - 1] = dx[n - 3];
  rhs[n - 1] = (dx[n - 2] * dx[n - 2] * slope[n - 3] + (2.0 * dn + dx[n - 2]) * dx[n - 3] * slope[n - 2]) / dn;
  // Thomas algorithm. The system is that of scipy; forward elimination is stable here
  // because every interior row is diagonally dominant (tests check cubics are reproduced).
  for (std::size_t i = 1; i < n; ++i) {
    const double m = lower[i] / diag[i - 1];
    diag[i] -= m * upper[i - 1];
    rhs[i] -= m * rhs[i - 1];
  }
  std::vector<double> s(n);
  s[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) s[i] = (rhs[i] - upper[i] * s[i + 1]) / diag[i];
  return s;
}

double spline_eval(std::span<const double> x, std::span<const double> y, const std::vector<double>& s, double q) {
  const std::size_t i = interval_index(x, q);
  const double h = x[i + 1] - x[i];
  const double t = (q - x[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y[i] + (t3 - 2 * t2 + t) * h * s[i] + (-2 * t3 + 3 * t2) * y[i + 1] +
         (t3 - t2) * h * s[i + 1];
}

bool outside(std::span<const double> x, double q) { return q < x.front() || q > x.back(); }

// The method used on grid x (checked: Sprague needs a uniform grid).
Interpolation checked_method(std::span<const double> x, Interpolation method) {
  check_grid(x);
  if (method == Interpolation::Sprague && x.size() >= 6 && !is_uniform_grid(x))
    throw InvalidArgument("interpolation: Sprague needs a uniform wavelength grid");
  return resolve_interpolation(method, x);
}

}  // namespace

std::vector<double> interpolate(std::span<const double> x, std::span<const double> y, std::span<const double> q,
                                Interpolation method, Extrapolation extrapolation) {
  if (y.size() != x.size()) throw InvalidArgument("interpolation: " + std::to_string(x.size()) + " wavelengths but " +
                                                  std::to_string(y.size()) + " values");
  method = checked_method(x, method);
  std::vector<double> out(q.size());
  if (method == Interpolation::Sprague) {
    std::vector<double> row(x.size(), 0.0);
    for (std::size_t k = 0; k < q.size(); ++k) {
      if (outside(x, q[k])) continue;
      const auto [first, last] = sprague_row(x, q[k], row);
      double v = 0;
      for (std::size_t j = first; j < last; ++j) {
        v += row[j] * y[j];
        row[j] = 0.0;  // zero again for the next target
      }
      out[k] = v;
    }
  } else if (method == Interpolation::CubicSpline) {
    const auto s = spline_slopes(x, y);
    for (std::size_t k = 0; k < q.size(); ++k)
      if (!outside(x, q[k])) out[k] = spline_eval(x, y, s, q[k]);
  } else {
    for (std::size_t k = 0; k < q.size(); ++k) {
      if (outside(x, q[k])) continue;
      if (x.size() == 1) { out[k] = y[0]; continue; }
      const std::size_t i = interval_index(x, q[k]);
      const double t = (q[k] - x[i]) / (x[i + 1] - x[i]);
      out[k] = t == 1.0 ? y[i + 1] : y[i] + t * (y[i + 1] - y[i]);
    }
  }
  for (std::size_t k = 0; k < q.size(); ++k) {
    if (!outside(x, q[k])) continue;
    out[k] = extrapolation == Extrapolation::Zero ? 0.0 : (q[k] < x.front() ? y.front() : y.back());
  }
  return out;
}

Eigen::MatrixXd interpolation_matrix(std::span<const double> x, std::span<const double> q, Interpolation method,
                                     Extrapolation extrapolation) {
  method = checked_method(x, method);
  const auto n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(q.size()), n);
  if (method == Interpolation::CubicSpline) {
    // The spline's slopes depend on every sample: interpolate the unit vectors.
    std::vector<double> unit(x.size(), 0.0);
    for (Eigen::Index j = 0; j < n; ++j) {
      unit[static_cast<std::size_t>(j)] = 1.0;
      const auto column = interpolate(x, unit, q, method, extrapolation);
      for (std::size_t k = 0; k < q.size(); ++k) m(static_cast<Eigen::Index>(k), j) = column[k];
      unit[static_cast<std::size_t>(j)] = 0.0;
    }
    return m;
  }
  // Sprague and linear: the rows directly, entry for entry what interpolate() gives for the
  // unit vectors (the weights are the same numbers).
  std::vector<double> row(x.size(), 0.0);
  for (std::size_t k = 0; k < q.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    if (outside(x, q[k])) {
      if (extrapolation == Extrapolation::Constant) m(r, q[k] < x.front() ? 0 : n - 1) = 1.0;
    } else if (method == Interpolation::Sprague) {
      const auto [first, last] = sprague_row(x, q[k], row);
      for (std::size_t j = first; j < last; ++j) {
        m(r, static_cast<Eigen::Index>(j)) = row[j];
        row[j] = 0.0;
      }
    } else if (x.size() == 1) {
      m(r, 0) = 1.0;
    } else {
      const std::size_t i = interval_index(x, q[k]);
      const double t = (q[k] - x[i]) / (x[i + 1] - x[i]);
      if (t == 1.0) {
        m(r, static_cast<Eigen::Index>(i + 1)) = 1.0;
      } else {
        m(r, static_cast<Eigen::Index>(i)) = 1.0 - t;  // y_i + t (y_i+1 − y_i) for the unit vectors, exactly
        m(r, static_cast<Eigen::Index>(i + 1)) = t;
      }
    }
  }
  return m;
}

}  // namespace specshade
