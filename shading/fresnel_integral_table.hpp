#pragma once
// The integral over λ of a Fresnel-weighted spectrum as a function of one angle,
//   G(c) = ∫ c̄(λ) F(λ, c) W(λ) dλ,   c = cos θ = V·H in [0, 1],
// tabulated once per (metal, light) so that a pixel costs an interpolation instead of a
// Fresnel evaluation per wavelength (issue 5: the exact path). W is the light, times the
// transmission of any filter in front.
//
// Nodes are uniform in u = √c (denser towards grazing incidence, where eq. (19) for a
// large index has its narrow Brewster-like dip); values between nodes by 4-point Lagrange
// (cubic) interpolation in u. The table doubles its intervals until the interpolation error
// at every interval midpoint is at most relative_tolerance × Y(c_mid) in each channel (Y the
// luminance of the exact G, floored at 1e-12 of the largest node luminance).

#include <functional>
#include <vector>

#include "shading/spectral_grid.hpp"

namespace specshade {

class FresnelIntegralTable {
 public:
  FresnelIntegralTable() = default;

  // exact(c) returns G(c). Starts with 8 intervals; stops at max_intervals even if the
  // tolerance is not met (achieved_relative_error() then says what was reached).
  // Throws InvalidArgument for a tolerance that is not positive and finite.
  static FresnelIntegralTable build(const std::function<RGB(double cos_theta)>& exact, double relative_tolerance,
                                    int max_intervals = 1 << 14);

  // G(c), c clamped to [0, 1].
  RGB operator()(double cos_theta) const;

  int intervals() const { return intervals_; }
  int evaluations() const { return evaluations_; }  // calls of exact() while building
  // The largest midpoint error divided by its luminance floor, from the last check.
  double achieved_relative_error() const { return achieved_relative_error_; }

 private:
  int intervals_ = 0;
  int evaluations_ = 0;
  double achieved_relative_error_ = 0;
  std::vector<RGB> nodes_;  // G at u_i = i / intervals, i = 0 .. intervals
};

}  // namespace specshade
