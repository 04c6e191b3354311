#pragma once
// Integrals over λ of Fresnel-weighted spectra as functions of one angle,
//   G_k(c) = ∫ c̄(λ) F(λ, c) W_k(λ) dλ,   c = cos θ = V·H in [0, 1], k = 0 .. K−1,
// tabulated once per metal for all its lights at once (F(λ, c) is evaluated once per node and
// integrated against every W_k), so that a pixel costs an interpolation instead of a Fresnel
// evaluation per wavelength (the exact path). W_k is light k, times the transmission
// of any filter in front.
//
// Two tables, the second made from the first:
// - nodes uniform in u = √c (denser towards grazing incidence, where eq. (19) for a large
//   index has its narrow Brewster-like dip), values between nodes by 4-point Lagrange (cubic)
//   interpolation in u. It doubles its intervals until, at every interval midpoint and for
//   every k, the interpolation error is at most half the relative tolerance × Y_k(c_mid) (Y_k
//   the luminance of the exact G_k, floored at 1e-12 of its largest node luminance). Each
//   doubling costs exact() at the new nodes: spectral Fresnel integrals.
// - for the lookups, a dense table uniform in c with linear interpolation, sampled from the
//   cubic one (no further calls of exact()) and doubled until its midpoints are within the
//   other half of the tolerance of the cubic values. A lookup is then one index, one weight
//   and three multiply-adds (no square root, no cubic weights). If 2^13 intervals are not
//   enough (a very narrow dip), the lookups use the cubic table.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "shading/models/geometry.hpp"
#include "spectral/spectral_grid.hpp"

namespace specshade {

class FresnelIntegralTable {
 public:
  using Values = Eigen::Matrix<double, 3, Eigen::Dynamic>;  // column k: G_k

  FresnelIntegralTable() = default;

  // exact(c) returns the K columns G_k(c) (K >= 1, the same every call). Starts with 8
  // intervals; stops at max_intervals even if the tolerance is not met
  // (achieved_relative_error() then says what was reached). Throws InvalidArgument for a
  // tolerance that is not positive and finite or an empty result.
  static FresnelIntegralTable build(const std::function<Values(double cos_theta)>& exact, double relative_tolerance,
                                    int max_intervals = 1 << 14);
  static constexpr int kMaxDenseIntervals = 1 << 13;

  // G_k(c), c clamped to [0, 1] (NaN counts as 0, grazing). The per-pixel cost of the exact
  // path for a metal; inline, in the shading loop.
  RGB operator()(double cos_theta, Eigen::Index k = 0) const {
    if (dense_intervals_ > 0) {
      const double s = clamp_cosine(cos_theta) * dense_intervals_;
      const int i = std::min(static_cast<int>(s), dense_intervals_ - 1);
      const double* g = dense_.data() + (static_cast<std::size_t>(k) * static_cast<std::size_t>(dense_intervals_) +
                                         static_cast<std::size_t>(i)) * 6;
      return Eigen::Map<const Eigen::Array3d>(g) + (s - i) * Eigen::Map<const Eigen::Array3d>(g + 3);
    }
    return cubic(cos_theta, k);
  }

  // The same from the cubic table alone.
  RGB cubic(double cos_theta, Eigen::Index k = 0) const {
    const Stencil st = stencil(intervals_, std::sqrt(clamp_cosine(cos_theta)));
    const double* g = nodes_.data() + (static_cast<std::size_t>(k) * static_cast<std::size_t>(intervals_ + 1) + st.first) * 3;
    RGB v = st.w[0] * Eigen::Map<const Eigen::Array3d>(g);
    for (int j = 1; j < st.count; ++j) v += st.w[j] * Eigen::Map<const Eigen::Array3d>(g + 3 * j);
    return v;
  }

  // The stencil of 4-point Lagrange interpolation in u on the uniform nodes: first node and
  // weights (shifted at the ends so that the stencil stays inside the table; linear when the
  // table has fewer than 3 intervals).
  struct Stencil {
    std::size_t first = 0;
    int count = 4;
    double w[4] = {0, 0, 0, 0};
  };
  static Stencil stencil(int intervals, double u) {
    const double s = std::clamp(u, 0.0, 1.0) * intervals;
    const int i = std::clamp(static_cast<int>(s), 0, intervals - 1);
    Stencil st;
    if (intervals < 3) {
      st.first = static_cast<std::size_t>(i);
      st.count = 2;
      st.w[1] = s - i;
      st.w[0] = 1.0 - st.w[1];
      return st;
    }
    const int first = std::clamp(i - 1, 0, intervals - 3);
    const double t = s - first;  // position relative to nodes first .. first + 3
    st.first = static_cast<std::size_t>(first);
    // The Lagrange basis on the nodes 0, 1, 2, 3, with the 1/6 and 1/2 as multiplications.
    constexpr double kSixth = 1.0 / 6.0;
    const double t1 = t - 1, t2 = t - 2, t3 = t - 3;
    st.w[0] = -kSixth * (t1 * t2 * t3);
    st.w[1] = 0.5 * (t * t2 * t3);
    st.w[2] = -0.5 * (t * t1 * t3);
    st.w[3] = kSixth * (t * t1 * t2);
    return st;
  }

  Eigen::Index outputs() const { return outputs_; }
  int intervals() const { return intervals_; }              // of the cubic table, in u
  int dense_intervals() const { return dense_intervals_; }  // of the dense table in c; 0: none
  int evaluations() const { return evaluations_; }  // calls of exact() while building
  // The largest midpoint error divided by its luminance floor, from the last checks: the cubic
  // table's against exact(), plus the dense table's against the cubic one when it is used.
  double achieved_relative_error() const { return achieved_relative_error_; }

 private:
  int intervals_ = 0;
  Eigen::Index outputs_ = 0;
  int evaluations_ = 0;
  double achieved_relative_error_ = 0;
  // G_k at u_i = i / intervals, i = 0 .. intervals, output by output: G_k(u_i) channel c at
  // (k (intervals + 1) + i) 3 + c, so that one lookup reads 4 consecutive nodes of one output.
  std::vector<double> nodes_;
  int dense_intervals_ = 0;
  // Per output k and interval i of the dense table (c_i = i / dense_intervals): G_k(c_i) and
  // G_k(c_i+1) − G_k(c_i), six doubles at (k dense_intervals + i) 6: one lookup reads 48 bytes.
  std::vector<double> dense_;
};

}  // namespace specshade
