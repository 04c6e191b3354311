#pragma once
// The CIECAM02 colour appearance model (CIE 159:2004, "A colour appearance model for colour
// management systems: CIECAM02", the forward model) and the uniform colour space built on
// it, CAM02-UCS (M. R. Luo, G. Cui, C. Li, "Uniform colour spaces based on CIECAM02 colour
// appearance model", Color Res. Appl. 31(4), 320-330, 2006).
//
// CIECAM02 turns the tristimulus values of a stimulus, seen against an adapting white in
// given viewing conditions, into correlates of lightness J, chroma C, hue angle h, hue
// quadrature H, brightness Q, colourfulness M and saturation s. CAM02-UCS maps (J, M, h) to
// rectangular J', a', b' in which Euclidean distance ΔE' approximates perceived difference;
// it is the colour space of the CIE 2017 colour fidelity index (CIE 224:2017) and of
// ANSI/IES TM-30.
//
// XYZ and the white are on the Y = 100 scale (the white's Y_w need not be 100: CIE 159's
// worked example has Y_w = 90). Inputs must be finite (InvalidArgument otherwise); a stimulus
// with negative cone responses goes through the model's signed post-adaptation
// non-linearity, so every output is finite.

#include <Eigen/Core>
#include <optional>

namespace specshade {

// Surround parameters F, c, N_c of CIE 159:2004 Table 1.
struct CIECAM02Surround {
  double F;
  double c;
  double N_c;
};
inline constexpr CIECAM02Surround kSurroundAverage{1.0, 0.69, 1.0};
inline constexpr CIECAM02Surround kSurroundDim{0.9, 0.59, 0.9};
inline constexpr CIECAM02Surround kSurroundDark{0.8, 0.525, 0.8};

// The defaults of L_A, Y_b and the surround are CIE 224:2017's; CIE 159 has none.
struct CIECAM02ViewingConditions {
  Eigen::Vector3d XYZ_w{95.047, 100.0, 108.883};  // adopted white, Y_w on the scale of the stimuli
  double L_A_cdm2 = 100.0;                        // adapting luminance, cd/m²
  double Y_b = 20.0;                              // relative luminance of the background (Y_w scale)
  CIECAM02Surround surround = kSurroundAverage;
  // Degree of adaptation. Unset: CIE 159's D = F [1 − (1/3.6) exp((−L_A − 42)/92)];
  // 1 discounts the illuminant completely (as CIE 224:2017 prescribes).
  std::optional<double> D;
};

struct CIECAM02Appearance {
  double J;      // lightness
  double C;      // chroma
  double h_deg;  // hue angle, [0, 360)
  double H;      // hue quadrature, [0, 400)
  double Q;      // brightness
  double M;      // colourfulness
  double s;      // saturation
};

// The model for one set of viewing conditions: the white's quantities (D, F_L, n, N_bb, z,
// A_w) are computed once, then any number of stimuli are converted.
class CIECAM02 {
 public:
  // Throws InvalidArgument for a non-finite or non-positive white, L_A <= 0, Y_b <= 0, or D
  // outside [0, 1].
  explicit CIECAM02(const CIECAM02ViewingConditions& conditions);

  CIECAM02Appearance appearance(const Eigen::Vector3d& XYZ) const;

  double D() const { return D_; }
  double F_L() const { return F_L_; }
  double A_w() const { return A_w_; }

 private:
  CIECAM02ViewingConditions conditions_;
  Eigen::Vector3d D_RGB_;  // von Kries gains in the CAT02 space
  double D_, F_L_, n_, N_bb_, N_cb_, z_, A_w_;
};

// Coefficients K_L, c1, c2 of Luo et al. (2006) for their three spaces.
struct CAM02UCSCoefficients {
  double K_L;
  double c1;
  double c2;
};
inline constexpr CAM02UCSCoefficients kCAM02UCS{1.00, 0.007, 0.0228};
inline constexpr CAM02UCSCoefficients kCAM02LCD{0.77, 0.007, 0.0053};
inline constexpr CAM02UCSCoefficients kCAM02SCD{1.24, 0.007, 0.0363};

// J' = (1 + 100 c1) J / (1 + c1 J), M' = ln(1 + c2 M) / c2, a' = M' cos h, b' = M' sin h
// (Luo et al. 2006). Returns (J', a', b').
Eigen::Vector3d JMh_to_CAM02UCS(double J, double M, double h_deg,
                                const CAM02UCSCoefficients& coefficients = kCAM02UCS);
Eigen::Vector3d CIECAM02_to_CAM02UCS(const CIECAM02Appearance& appearance,
                                     const CAM02UCSCoefficients& coefficients = kCAM02UCS);

// ΔE' = sqrt((ΔJ'/K_L)² + Δa'² + Δb'²) (Luo et al. 2006).
double delta_E_CAM02UCS(const Eigen::Vector3d& Jpapbp_1, const Eigen::Vector3d& Jpapbp_2,
                        const CAM02UCSCoefficients& coefficients = kCAM02UCS);

}  // namespace specshade
