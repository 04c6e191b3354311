#pragma once
// Colour differences between two CIE 1976 L*a*b* colours: CIE 1976 (ΔE*ab), CIE 1994
// (ΔE*94, CIE 116-1995), CMC l:c (Clarke, McDonald & Rigg 1984; ISO 105-J03) and CIEDE2000
// (ΔE00, CIE 142-2001), named as in colour-science. Inputs must be finite (InvalidArgument
// otherwise); results are finite and >= 0.
//
// The *_terms functions also give the lightness, chroma and hue terms of which ΔE is the
// (weighted) norm, each divided by its weighting function as in the formula, and signed test
// minus reference (Lab_2 - Lab_1): dL > 0 is a lighter test, dC > 0 a more chromatic one, dH
// the sign of the hue angle difference (counter-clockwise positive). ΔE² = dL² + dC² + dH²,
// but for CIEDE2000's rotation term R_T dC dH.

#include <Eigen/Core>
#include <string>
#include <string_view>

namespace specshade {

// Euclidean distance in L*a*b* (CIE 015:2018, CIELAB colour difference).
double delta_E_CIE1976(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2);

// CIE 116-1995 parametric factors: graphic arts kL = 1, K1 = 0.045, K2 = 0.015;
// textiles kL = 2, K1 = 0.048, K2 = 0.014 (kC = kH = 1 for both).
enum class CIE1994Application { GraphicArts, Textiles };

// ΔE*94 with SC = 1 + K1 C*1, SH = 1 + K2 C*1: Lab_1 is the reference (standard), so the
// difference is not symmetric (as colour-science's delta_E_CIE1994 and Lindbloom).
double delta_E_CIE1994(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2,
                       CIE1994Application application = CIE1994Application::GraphicArts);

// CIEDE2000 following G. Sharma, W. Wu, E. N. Dalal, "The CIEDE2000 color-difference formula:
// implementation notes, supplementary test data, and mathematical observations", Color Res.
// Appl. 30(1), 21-30, 2005, step by step, including h' = 0 when a' = b = 0, Δh' = 0 and the
// mean hue h̄' = h'1 + h'2 when C'1 C'2 = 0, and the "|h'1 - h'2| <= 180°" branches; a hue
// difference within 1e-9° of 180° (opposite hues, Sharma's pair 14) counts as exactly 180°
// so that the branch does not depend on atan2 rounding. Symmetric in its two colours.
// k_L, k_C, k_H must be finite and > 0.
double delta_E_CIE2000(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2, double k_L = 1.0,
                       double k_C = 1.0, double k_H = 1.0);

// CMC l:c with SL, SC, SH of the reference Lab_1 (not symmetric); l = 2, c = 1 is the
// acceptability setting, l = c = 1 perceptibility. l and c finite and > 0.
double delta_E_CMC(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2, double l = 2.0, double c = 1.0);

struct ColourDifferenceTerms {
  double delta_E;
  double delta_L, delta_C, delta_H;  // weighted, signed test - reference (above)
};

ColourDifferenceTerms delta_E_CIE1976_terms(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2);
ColourDifferenceTerms delta_E_CIE1994_terms(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2,
                                            CIE1994Application application = CIE1994Application::GraphicArts);
ColourDifferenceTerms delta_E_CMC_terms(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2, double l = 2.0,
                                        double c = 1.0);
ColourDifferenceTerms delta_E_CIE2000_terms(const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2, double k_L = 1.0,
                                            double k_C = 1.0, double k_H = 1.0);

// The formulas by name: `specshade delta-e --method` and the Python module's delta_E.
enum class DeltaEMethod { CIE1976, CIE1994, CIE2000, CMC };

// "cie1976", "cie1994", "cie2000" (also "ciede2000") or "cmc", in any case and with spaces,
// hyphens and underscores ignored, so colour-science's "CIE 1976", "CIE 2000" and "CMC" read
// too. Throws InvalidArgument "unknown colour difference method 'cie2100' (did you mean
// 'cie2000'?) (expected cie1976, cie1994, cie2000 or cmc)".
DeltaEMethod parse_delta_E_method(std::string_view name);
std::string to_string(DeltaEMethod method);  // "cie1976", "cie1994", "cie2000", "cmc"

// The parameters of the formulas that have them (each formula ignores the others'), with
// the formulas' defaults.
struct DeltaEParameters {
  CIE1994Application application = CIE1994Application::GraphicArts;  // cie1994
  double l = 2.0, c = 1.0;                                            // cmc l:c
  double k_L = 1.0, k_C = 1.0, k_H = 1.0;                             // cie2000
};

// The formula of method with its parameters: the functions above, same results.
double delta_E(DeltaEMethod method, const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2,
               const DeltaEParameters& parameters = {});
ColourDifferenceTerms delta_E_terms(DeltaEMethod method, const Eigen::Vector3d& Lab_1, const Eigen::Vector3d& Lab_2,
                                    const DeltaEParameters& parameters = {});

}  // namespace specshade
