#pragma once
// Spectral upsampling of Jakob & Hanika (2019), "A Low-Dimensional Function Space for
// Efficient Spectral Upsampling", Computer Graphics Forum 38(2) (Eurographics 2019).
//
// A reflectance is a sigmoid of a quadratic polynomial (eqs. (2)-(3) of the paper):
//   R(λ) = S(x) = 1/2 + x / (2 sqrt(1 + x²)),   x = c0 t² + c1 t + c2,
// which lies in (0, 1) for every finite coefficient vector c. Here the polynomial is in the
// normalised wavelength t = (λ − 360 nm) / (830 nm − 360 nm) (t in [0, 1] over the
// integration range of upsampling_space.hpp), not in nanometres: the coefficients stay of
// order 1-1000 and the Gauss-Newton systems well conditioned.
//
// Coefficients for an RGB triple come from a precomputed table (§4 of the paper): for each
// largest component l (3 blocks), each brightness node z_k = s(s(k / (res − 1))) with the
// smoothstep s(u) = u²(3 − 2u) (the paper's scale, dense near black and white), and each of
// res × res values of the other two components divided by the largest, the coefficients whose
// spectrum has that RGB. Each node is a non-linear least-squares fit in CIELAB (residual
// Lab(W · R(c)) − Lab(target), eq. (4)), solved here by Levenberg-Marquardt with the analytic
// Jacobian, by continuation: from a grey (where the solution is known in closed form) outwards
// over the chromatic plane of one brightness, then up and down the brightness scale, each
// fit starting from its solved neighbour. Lookup interpolates trilinearly between the nodes.
//
// Between nodes interpolation alone leaves an error (the coefficients are far from linear
// near saturated colours); jakob2019_refine takes a few Gauss-Newton (damped, LM) steps on
// the exact 3 x 3 system Lab(W · R(c)) = Lab(target) from the interpolated coefficients.
//
// Regularisation (not in the paper): the colour-matching functions are ~0 above 730 nm, so
// nothing in eq. (4) constrains R there and a dark saturated fit may rise towards 1 in the
// infrared. Each table fit therefore adds the residuals w · (R(λ_j) − R(700 nm)) at
// λ_j = 740, 785 and 830 nm (w = Jakob2019Options::infrared_weight, in ΔE76 units per unit of
// reflectance): the spectrum is asked to continue flat past the visible. The refinement
// (3 x 3, unregularised) starts from the regularised solution and stays near it.

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/upsampling/upsampling_space.hpp"

namespace specshade {

inline constexpr double kJakob2019StartNm = 360.0;
inline constexpr double kJakob2019EndNm = 830.0;

// t = (λ − 360) / 470.
inline double jakob2019_normalised_wavelength(double wavelength_nm) {
  return (wavelength_nm - kJakob2019StartNm) / (kJakob2019EndNm - kJakob2019StartNm);
}

// S(x) of eq. (3), written without cancellation for x < 0 (S = 1 / (2 s (s − x)), s = sqrt(1 + x²)).
double jakob2019_sigmoid(double x);

// R(λ) for coefficients c = (c0, c1, c2) of t.
double jakob2019_reflectance(const Eigen::Vector3d& coefficients, double wavelength_nm);
// R at each wavelength (out.size() == wavelengths_nm.size()).
void jakob2019_evaluate(const Eigen::Vector3d& coefficients, std::span<const double> wavelengths_nm,
                        std::span<double> out);

struct Jakob2019Options {
  int resolution = 24;           // res: nodes per axis of each block (>= 3)
  double infrared_weight = 2.0;  // w of the infrared regulariser; 0 turns it off
  friend bool operator==(const Jakob2019Options&, const Jakob2019Options&) = default;
};

// Fit of one RGB triple.
struct Jakob2019Fit {
  Eigen::Vector3d coefficients;
  double delta_E76 = 0.0;  // |Lab(W · R(c)) − Lab(target)|, excluding the regulariser
  int iterations = 0;
};

// Levenberg-Marquardt from start towards the exact rgb (3 x 3, no regulariser): stops after
// max_iterations or when ΔE76 <= tolerance_delta_E76. Throws InvalidArgument for rgb outside [0, 1].
Jakob2019Fit jakob2019_refine(const UpsamplingSpace& space, const Eigen::Vector3d& rgb, const Eigen::Vector3d& start,
                              int max_iterations = 30, double tolerance_delta_E76 = 1e-6);

class Jakob2019Table {
 public:
  // Fits every node (3 res³ fits). Throws InvalidArgument for resolution < 3 or a negative weight.
  Jakob2019Table(const UpsamplingSpace& space, Jakob2019Options options);

  // Interpolated coefficients of rgb in [0, 1]³ (no refinement). Black maps to
  // kJakob2019Black. Throws InvalidArgument for rgb outside [0, 1] or non-finite.
  Eigen::Vector3d coefficients(const Eigen::Vector3d& rgb) const;
  // The same without the range check (rgb must be in [0, 1]³): the renderer's fast path.
  Eigen::Vector3d coefficients_unchecked(const Eigen::Vector3d& rgb) const;

  const UpsamplingSpace& space() const { return *space_; }
  const Jakob2019Options& options() const { return options_; }
  const std::vector<double>& brightness_scale() const { return scale_; }
  // Coefficients of node (block l, brightness k, j = third component, i = second component).
  Eigen::Vector3d node(int l, int k, int j, int i) const;
  // Largest ΔE76 of any node fit to its target (regulariser excluded), for diagnostics.
  double max_node_delta_E76() const { return max_node_delta_E76_; }

 private:
  std::size_t index(int l, int k, int j, int i) const;
  const UpsamplingSpace* space_;
  Jakob2019Options options_;
  std::vector<double> scale_;
  std::vector<double> data_;  // 3 x res³ x 3
  double max_node_delta_E76_ = 0.0;
};

// Coefficients of a spectrum ~0 everywhere (S(−1e4) = 2.5e-9): what black maps to.
inline const Eigen::Vector3d kJakob2019Black{0.0, 0.0, -1e4};

// The table of a space, generated on first use and kept for the process (keyed by space
// name and options; thread-safe: concurrent first uses wait for one generation).
const Jakob2019Table& jakob2019_table(std::string_view space, const Jakob2019Options& options = {});

// Table lookup, then (refine) jakob2019_refine with its defaults. Throws InvalidArgument for
// rgb outside [0, 1] or an unknown space.
Eigen::Vector3d jakob2019_coefficients(const Eigen::Vector3d& rgb, std::string_view space, bool refine = true,
                                       const Jakob2019Options& options = {});

}  // namespace specshade
