#pragma once
// Colour differences between two CIE 1976 L*a*b* colours: CIE 1976 (ΔE*ab), CIE 1994
// (ΔE*94, CIE 116-1995) and CIEDE2000 (ΔE00, CIE 142-2001), named as in colour-science.
// Inputs must be finite (InvalidArgument otherwise); results are finite and >= 0.

#include <Eigen/Core>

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

}  // namespace specshade
