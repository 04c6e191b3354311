#pragma once
// Von Kries-type chromatic adaptation (Fairchild, Color Appearance Models, 3rd ed., ch. 9;
// Lindbloom, "Chromatic Adaptation"): XYZ_adapted = M^-1 diag(M w_t / M w_s) M XYZ, where M
// maps XYZ to cone-like responses and w_s, w_t are the source and target white XYZ. This is
// colour-science's matrix_chromatic_adaptation_VonKries.

#include <Eigen/Core>
#include <string>
#include <string_view>

namespace specshade {

enum class ChromaticAdaptation {
  None,        // identity: XYZ is returned unchanged
  XYZScaling,  // M = identity (Lindbloom "XYZ Scaling")
  VonKries,    // Hunt-Pointer-Estevez normalised to D65 (Lindbloom "Von Kries", colour-science CAT_VON_KRIES)
  Bradford,    // Lindbloom "Bradford" (Lam 1985), colour-science CAT_BRADFORD
  CAT02,       // CIE 159:2004 (CIECAM02) M_CAT02, colour-science CAT_CAT02
};

// "none", "xyz-scaling", "von-kries", "bradford", "cat02". Throws InvalidArgument naming the
// accepted values.
ChromaticAdaptation parse_chromatic_adaptation(std::string_view name);
std::string to_string(ChromaticAdaptation method);

// The cone-response matrix M of method (identity for None and XYZScaling).
Eigen::Matrix3d chromatic_adaptation_cone_matrix(ChromaticAdaptation method);

// M^-1 diag(M target / M source) M: maps XYZ seen under source_white_XYZ to the corresponding
// XYZ under target_white_XYZ, and source_white_XYZ to target_white_XYZ (to rounding). Both
// whites are in the same units as the colours (their common scale cancels). Identity for None
// or when the whites are equal. Throws InvalidArgument when a white is not finite or a cone
// response of the source white is 0.
Eigen::Matrix3d chromatic_adaptation_matrix(const Eigen::Vector3d& source_white_XYZ,
                                            const Eigen::Vector3d& target_white_XYZ,
                                            ChromaticAdaptation method);

// chromatic_adaptation_matrix(source_white_XYZ, target_white_XYZ, method) * XYZ.
Eigen::Vector3d adapt(const Eigen::Vector3d& XYZ, const Eigen::Vector3d& source_white_XYZ,
                      const Eigen::Vector3d& target_white_XYZ, ChromaticAdaptation method);

}  // namespace specshade
