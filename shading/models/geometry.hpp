#pragma once
// The geometry of one shading point, in the paper's conventions (PAPER.md, "Conventions"):
// unit vectors pointing away from the surface — N the normal, L towards the light, V towards
// the viewer; R = 2(N·L)N − L the mirror direction of L, H = (L + V)/‖L + V‖ the half vector.
//
// Degenerate configurations have defined results, never NaN:
// - cosines are clamped to [0, 1] (back-facing gives 0; rounding a hair above 1 gives 1);
// - a light behind the surface (N·L <= 0) is not lit: `lit` is false and every term of
//   that light, highlight included, is 0;
// - L = −V leaves H undefined: `has_half_vector` is false and specular terms are 0;
// - the inputs are normalised here; a zero-length input counts as back-facing.

#include <Eigen/Core>

namespace specshade {

struct ShadingGeometry {
  double cos_theta = 0;       // N·L, the angle of incidence θ (eq. (1))
  double cos_delta = 0;       // R·V, δ between the mirror direction and the viewer (eq. (1))
  double cos_alpha = 0;       // N·H, α between N and the half vector (eq. (13), eq. (17))
  double cos_view = 0;        // N·V, β of Kay's enhancement (eq. (6)) and the 1/(N·V) of eq. (10)
  double cos_half_view = 0;   // V·H, θ of the metal Fresnel term (eq. (10), eq. (19))
  bool lit = false;           // N·L > 0
  bool has_half_vector = false;

  // From the three directions (any length; normalised here).
  static ShadingGeometry from_directions(const Eigen::Vector3d& N, const Eigen::Vector3d& L, const Eigen::Vector3d& V);
};

// Clamps a cosine computed in floating point to [0, 1], mapping NaN to 0 (NaN > 0 is false).
// Inline: it is called several times per light per pixel.
inline double clamp_cosine(double c) { return c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0; }

}  // namespace specshade
