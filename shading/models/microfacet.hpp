#pragma once
// The microfacet terms of the metal model (PAPER.md section 4, Blinn 1977, Cook & Torrance
// 1982): the single Beckmann lobe of eq. (17), the two-lobe facet distribution of eq. (13),
// the weights that satisfy eq. (14), and the geometric attenuation of eq. (18).
//
// The paper's D carries no 1/π: the π is in eq. (10), R_s = (F/π) D G/(N·V). So
// ∫ D(m, α) cos α dω = π over the hemisphere (not 1).
//
// Every function returns a finite value; the degenerate limits are listed with each.

#include <array>
#include <span>

#include "shading/models/geometry.hpp"

namespace specshade {

// The largest value beckmann() returns: 1/m² for m = 1e-150. D(m, 0) = 1/m² for every
// m >= 1e-150; smaller m are capped here (a mirror-like lobe stays finite).
inline constexpr double kBeckmannCap = 1e300;

// eq. (17): D(m, α) = exp(−tan²α/m²)/(m² cos⁴α), α the angle between N and H.
// - m must be finite and > 0, else InvalidArgument (m -> 0 is a limit, m = 0 is not a lobe);
// - cos α is clamped to [0, 1] (NaN gives 0); cos α -> 0 (α -> 90°): D -> 0, and D = 0 at 0;
// - α = 0: D = 1/m² (at most kBeckmannCap);
// - m -> 0: D -> 0 for α > 0 (underflows to exactly 0), D(0) -> kBeckmannCap;
// - large m: D -> 0 like 1/m².
double beckmann(double m, double cos_alpha);

// One lobe of eq. (13): weight w_j and roughness m_j.
struct BeckmannLobe {
  double weight = 0;
  double m = 0;
};

// eq. (13): D(α) = Σ_j w_j D(m_j, α). Weights must be finite and >= 0 and each m as for
// beckmann(), else InvalidArgument. No lobes: 0. The sum is capped at kBeckmannCap.
double two_lobe_beckmann(std::span<const BeckmannLobe> lobes, double cos_alpha);

// eq. (14) solved for the weights: with D(0) = w1/m1² + w2/m2² (eq. (13) at α = 0),
// w1/m1² = share1 (1 − d) and w2/m2² = (1 − share1)(1 − d), so that d + D(0) = 1: the
// highlight centre of eq. (12) is exactly C̄_0. Requires 0 <= d <= 1, 0 <= share1 <= 1 and
// m1, m2 finite and >= 1e-150 (where D(0) = 1/m² is not capped), else InvalidArgument.
// d = 1 gives zero weights (no highlight).
std::array<BeckmannLobe, 2> lobes_from_constraint(double d, double m1, double m2, double share1);

// The bracket of eq. (12) at the highlight centre (α = 0, G/(N·V) = 1): d + D(0).
double highlight_centre_value(double d, std::span<const BeckmannLobe> lobes);

// eq. (18) divided by the N·V of eq. (10), the factor the metal model uses:
//   G/(N·V) = min{1/(N·V), 2(N·H)/(V·H), 2(N·H)(N·L)/((V·H)(N·V))},
// G = min{1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H)} with each term divided by N·V, so that
// N·V -> 0 stays finite. Always finite (1/(N·V) is capped at 1e300) and >= 0; for the
// geometries from_directions gives (V·H > 5e-13) at most 2(N·H)/(V·H) <= 4.1e12. The
// degenerate cases:
// - the cosines are clamped to [0, 1] (NaN gives 0);
// - not lit, or no half vector (L = −V): 0 (the light contributes nothing);
// - N·H = 0 or N·L = 0 (grazing light, or H at the horizon): G = 0, so 0;
// - N·V = 0 (grazing view) with V·H > 0: the limit N·V -> 0, 2(N·H)/(V·H) (G itself -> 0);
// - V·H = 0 with N·V > 0: the ratios are +∞, G = 1, so 1/(N·V) (capped);
// - V·H = 0 and N·V = 0: 0, the limit along every lit approach to L = −V (there N·V <= 0).
double attenuation_over_cos_view(const ShadingGeometry& geometry);

// eq. (18): G = min{1, (N·V) · attenuation_over_cos_view}, the same function times N·V, in
// [0, 1] always. With the cases above: G = 0 where 2(N·H) min(N·V, N·L) = 0 (grazing view
// or light, not lit, no half vector, and V·H = N·V = 0); G = 1 where V·H = 0 and both
// numerators are > 0.
double geometric_attenuation(const ShadingGeometry& geometry);

}  // namespace specshade
