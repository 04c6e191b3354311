#pragma once
// Spectral upsampling of Jakob & Hanika (2019), "A Low-Dimensional Function Space for
// Efficient Spectral Upsampling", Computer Graphics Forum 38(2) (Eurographics 2019).
//
// A reflectance is a sigmoid of a quadratic polynomial (the paper's function space):
//   R(λ) = S(x) = 1/2 + x / (2 sqrt(1 + x²)),   x = c0 t² + c1 t + c2,
// which lies in (0, 1) for every finite coefficient vector c. Here the polynomial is in the
// normalised wavelength t = (λ − 360 nm) / (830 nm − 360 nm) (t in [0, 1] over the
// integration range of upsampling_space.hpp), not in nanometres: the coefficients stay of
// order 1-1000 and the Gauss-Newton systems well conditioned.
//
// Coefficients for an RGB triple come from a precomputed table, as in the paper (fitted once
// and shipped as a data file: jakob2019_table below): for each largest component l (3
// blocks), each brightness node z_k = s(s(k / (res − 1))) with the
// smoothstep s(u) = u²(3 − 2u) (the paper's scale, dense near black and white), and each of
// res × res values of the other two components divided by the largest, the coefficients whose
// spectrum has that RGB. Each node is a non-linear least-squares fit in CIELAB (residual
// Lab(W · R(c)) − Lab(target), the paper's objective), solved here by Levenberg-Marquardt with the analytic
// Jacobian, by continuation: from a grey (where the solution is known in closed form) outwards
// over the chromatic plane of one brightness, then up and down the brightness scale, each
// fit starting from its solved neighbour. Lookup interpolates trilinearly between the nodes.
//
// The node of brightness 0 (black, reached only as c2 -> −inf) repeats the node above it.
//
// Between nodes interpolation alone leaves an error (the coefficients are far from linear
// near saturated and near-white colours); jakob2019_refine takes Gauss-Newton steps (damped:
// Levenberg-Marquardt) on the exact 3 x 3 system Lab(W · R(c)) = Lab(target) from the
// interpolated coefficients, and when they do not converge, from each of the 8 nodes around
// the input.
//
// Regularisation (not in the paper): the colour-matching functions are ~0 above 730 nm, so
// the CIELAB objective hardly constrains R there, and for dark purples and reds the quadratic keeps rising
// (or peaks) in the infrared: the exact solution of the 3 x 3 system reaches 30 × its visible
// maximum above 730 nm at RGB (0.015, 0.01, 0.01). That solution is unique, so no regulariser
// removes this at zero colour error. Here, for dark inputs only, a hinge row
//   w(z) / (1 + |x_b|) · max(0, max over 730-830 nm of x(t) − x_b)
// is added to the fit, with x_b the x at which S(x) = kJakob2019InfraredRatio × (max of R
// over 400-700 nm) (no row when that is >= 1), z the largest RGB component, and w(z) =
// infrared_weight for z <= 0.05 falling smoothly to 0 at z = 0.06 (jakob2019_infrared_weight).
// Both maxima are found exactly (an end of the interval or the parabola's vertex). The row is
// on x, not R, because S saturates and a row on R loses its gradient where R -> 1; dividing
// by 1 + |x_b| makes it relative, alike at every brightness (in the tails R ~ 1 / (4 x²)). x_b
// is held fixed during one fit (were it free, the fit could meet the bound by raising the
// visible rather than lowering the infrared): it is taken from the unregularised solution,
// then updated from the regularised one and the fit repeated (at most 4 passes). The same
// fit is used for the table nodes and the refinement. The row is zero wherever the exact
// solution already satisfies the bound (every point of the 33³ sRGB test grid), so only the
// dark inputs it bounds pay a colour error (measured in tests/spectral_upsampling_test.cpp).
// The bound holds for refined coefficients; interpolated coefficients alone do not keep it.

#include <Eigen/Core>
#include <array>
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

// S(x), written without cancellation for x < 0 (S = 1 / (2 s (s − x)), s = sqrt(1 + x²)).
double jakob2019_sigmoid(double x);

// R(λ) for coefficients c = (c0, c1, c2) of t.
double jakob2019_reflectance(const Eigen::Vector3d& coefficients, double wavelength_nm);
// R at each wavelength (out.size() == wavelengths_nm.size()).
void jakob2019_evaluate(const Eigen::Vector3d& coefficients, std::span<const double> wavelengths_nm,
                        std::span<double> out);

// Where the infrared regulariser acts: max of R over 730-830 nm <= this × max over 400-700 nm.
inline constexpr double kJakob2019InfraredRatio = 1.8;
// w of the infrared regulariser (ΔE76 per relative unit of x): large, so that it acts as a bound.
inline constexpr double kJakob2019InfraredWeight = 1000.0;
// w(z) of the regulariser for an input whose largest component is z (see above).
double jakob2019_infrared_weight(double infrared_weight, double largest_component);

struct Jakob2019Options {
  // res: nodes per axis of each block (>= 3). 16 is enough as a start for the refinement
  // (interpolation alone: tests/spectral_upsampling_test.cpp prints its error).
  int resolution = 16;
  double infrared_weight = kJakob2019InfraredWeight;  // 0 turns the regulariser off
  friend bool operator==(const Jakob2019Options&, const Jakob2019Options&) = default;
};

// Fit of one RGB triple.
struct Jakob2019Fit {
  Eigen::Vector3d coefficients;
  double delta_E76 = 0.0;  // |Lab(W · R(c)) − Lab(target)|, excluding the regulariser
  int iterations = 0;
  bool infrared_bound = false;  // the infrared regulariser acts at the solution
};

// Levenberg-Marquardt from start towards the exact rgb (the 3 x 3 system, plus the infrared
// row weighted jakob2019_infrared_weight(infrared_weight, max(rgb))): stops after
// max_iterations, when ΔE76 <= tolerance_delta_E76 with the infrared row inactive, or at a
// minimum. Throws InvalidArgument for rgb outside [0, 1].
Jakob2019Fit jakob2019_refine(const UpsamplingSpace& space, const Eigen::Vector3d& rgb, const Eigen::Vector3d& start,
                              double infrared_weight = kJakob2019InfraredWeight, int max_iterations = 30,
                              double tolerance_delta_E76 = 1e-6);

class Jakob2019Table {
 public:
  // Fits every node (3 res³ fits). Throws InvalidArgument for resolution < 3 or a negative weight.
  Jakob2019Table(const UpsamplingSpace& space, Jakob2019Options options);
  // The table of nodes fitted before (3 res³ coefficient triples in the order of node(), as
  // its data file holds them: jakob2019_table_file.hpp), with the max_node_delta_E76 of
  // that fit. Throws InvalidArgument for resolution < 3 or a wrong number of nodes.
  Jakob2019Table(const UpsamplingSpace& space, Jakob2019Options options, std::vector<double> nodes,
                 double max_node_delta_E76);

  // Interpolated coefficients of rgb in [0, 1]³ (no refinement). Black maps to
  // kJakob2019Black. Throws InvalidArgument for rgb outside [0, 1] or non-finite.
  Eigen::Vector3d coefficients(const Eigen::Vector3d& rgb) const;
  // The same without the range check (rgb must be in [0, 1]³): the renderer's fast path.
  Eigen::Vector3d coefficients_unchecked(const Eigen::Vector3d& rgb) const;

  const UpsamplingSpace& space() const { return *space_; }
  const Jakob2019Options& options() const { return options_; }
  const std::vector<double>& brightness_scale() const { return scale_; }
  // The 8 nodes of the interpolation cell of rgb in [0, 1]³ (black: kJakob2019Black 8 times).
  std::array<Eigen::Vector3d, 8> cell_nodes(const Eigen::Vector3d& rgb) const;
  // Coefficients of node (block l, brightness k, j = third component, i = second component).
  Eigen::Vector3d node(int l, int k, int j, int i) const;
  // Largest ΔE76 of a node fit to its target among the nodes the infrared bound does not
  // act on (node 0, a copy, excluded), for diagnostics.
  double max_node_delta_E76() const { return max_node_delta_E76_; }
  // Every node's coefficients, in the order of node(): l, then k, j, i (i fastest), then c0-c2.
  const std::vector<double>& nodes() const { return data_; }

 private:
  void make_scale();  // checks the options, then computes scale_
  std::size_t index(int l, int k, int j, int i) const;
  const UpsamplingSpace* space_;
  Jakob2019Options options_;
  std::vector<double> scale_;
  std::vector<double> data_;  // 3 x res³ x 3
  double max_node_delta_E76_ = 0.0;
};

// Coefficients of a spectrum ~0 everywhere (S(−1e4) = 2.5e-9): what black maps to.
inline const Eigen::Vector3d kJakob2019Black{0.0, 0.0, -1e4};

// The table of a space, made on first use and kept for the process (keyed by space name and
// options; thread-safe: concurrent first uses wait for one). With the default options it is
// read from the space's data file where this build has one (jakob2019_table_file.hpp:
// data/upsampling/jakob2019_<space>.csv, embedded; sRGB's ships, and without it this is an
// error naming the file and the command that makes it); otherwise it is fitted here.
const Jakob2019Table& jakob2019_table(std::string_view space, const Jakob2019Options& options = {});

// jakob2019_refine from the table's interpolated coefficients, restarted from the nodes of
// the cell when it does not converge (the best result kept; the restarts stop when two in a
// row end at the best error again: an input out of reach). Throws InvalidArgument for rgb
// outside [0, 1].
Jakob2019Fit jakob2019_refine_from_table(const Jakob2019Table& table, const Eigen::Vector3d& rgb,
                                         double infrared_weight = kJakob2019InfraredWeight);

// Table lookup, then (refine) jakob2019_refine_from_table with options.infrared_weight. Throws
// InvalidArgument for rgb outside [0, 1] or an unknown space.
Eigen::Vector3d jakob2019_coefficients(const Eigen::Vector3d& rgb, std::string_view space, bool refine = true,
                                       const Jakob2019Options& options = {});

}  // namespace specshade
