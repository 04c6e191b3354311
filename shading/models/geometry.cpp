#include "shading/models/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace specshade {

ShadingGeometry ShadingGeometry::from_directions(const Eigen::Vector3d& N_in, const Eigen::Vector3d& L_in,
                                                 const Eigen::Vector3d& V_in) {
  ShadingGeometry g;
  const double nn = N_in.norm(), nl = L_in.norm(), nv = V_in.norm();
  if (!(nn > 0.0) || !(nl > 0.0) || !(nv > 0.0) || !std::isfinite(nn + nl + nv)) return g;
  const Eigen::Vector3d N = N_in / nn, L = L_in / nl, V = V_in / nv;
  const double n_dot_l = N.dot(L);
  g.cos_view = clamp_cosine(N.dot(V));
  g.lit = n_dot_l > 0.0;
  if (!g.lit) return g;
  g.cos_theta = clamp_cosine(n_dot_l);
  const Eigen::Vector3d R = 2.0 * n_dot_l * N - L;  // mirror direction of L
  g.cos_delta = clamp_cosine(R.dot(V));
  const Eigen::Vector3d half = L + V;
  const double half_norm = half.norm();
  // L = −V (to rounding): the half vector is undefined.
  g.has_half_vector = half_norm > 1e-12;
  if (g.has_half_vector) {
    const Eigen::Vector3d H = half / half_norm;
    g.cos_alpha = clamp_cosine(N.dot(H));
    // V·H = ‖L + V‖ / 2 for unit L and V: exact where V.dot(H) would cancel (L near −V).
    g.cos_half_view = clamp_cosine(0.5 * half_norm);
  }
  return g;
}

}  // namespace specshade
