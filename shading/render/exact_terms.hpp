#pragma once
// The exact path: in the paper's models every geometric factor (cosines, D, G, t,
// a_e) is independent of λ, so the integral over λ of a pixel's S(λ) is a sum of geometric
// weights times integrals of products of spectra — C I_e, I_e, C I_a, the background, each
// times the transmissions T of the filters in front — plus, for metals, integrals of
// F(λ, θ) I_e, which depend on one angle only. ExactTerms integrates every product a scene
// uses (RenderPlan) once, on a 1 nm grid, and tabulates the Fresnel integrals over cos θ
// (FresnelIntegralTable) to a tolerance; the renderer then evaluates the models on these
// RGB values: the spectral answer at the cost of the RGB shortcut.
//
// Normal-incidence and Schlick Fresnel terms need no table: F I_e is C I_e, resp.
// C I_e + (I_e − C I_e)(1 − cos θ)⁵, linear in two products.

#include <optional>
#include <vector>

#include "shading/render/fresnel_integral_table.hpp"
#include "shading/render/prepared_scene.hpp"
#include "shading/render/render_plan.hpp"

namespace specshade {

// The relative tolerance of the Fresnel tables for a requested ΔE00 tolerance. CIELAB's
// steepest point is L* = 903.3 Y below Y = 0.008856, where a relative error ε in Y moves L*
// by at most 8 ε; a* and b* scale alike (500, 200 × the cube-root slope): 1/100 of the
// ΔE00 tolerance keeps the bound with margin. Verified by tests against 1 nm brute force.
double fresnel_table_tolerance(double delta_E00_tolerance);

struct ExactObjectTerms {
  ObjectTerms<RGB> rgb;                       // ∫ c̄ · product · T_mask
  FresnelIntegralTable fresnel;               // tabulated Fresnel models: one output per active light
  std::vector<Eigen::Index> fresnel_output;   // per light: its output in the table, or -1
};

struct ExactMaskTerms {
  FilterMask mask = 0;
  RGB white;       // ∫ c̄ E T_mask (C̄_max seen through the filters)
  RGB background;  // ∫ c̄ C_bg I_main T_mask
  std::vector<std::optional<ExactObjectTerms>> objects;  // per object, if seen through this mask
};

class ExactTerms {
 public:
  // p: the scene prepared on the 1 nm grid with its actual lights.
  ExactTerms(const Scene& scene, const PreparedScene& p, const RenderPlan& plan, double delta_E00_tolerance);

  const ExactMaskTerms& mask_terms(FilterMask mask) const;  // throws Error for a mask not planned
  std::size_t table_count() const { return tables_; }  // one per metal and filter set
  std::size_t table_evaluations() const { return evaluations_; }
  int largest_table() const { return largest_table_; }  // intervals of the largest table
  int largest_dense_table() const { return largest_dense_table_; }  // intervals of its dense lookups

 private:
  std::vector<ExactMaskTerms> masks_;
  std::size_t tables_ = 0, evaluations_ = 0;
  int largest_table_ = 0, largest_dense_table_ = 0;
};

// The Fresnel-weighted light F(λ, θ) I_e(λ) of a metal on the grid (the spectral path's
// term; the tables integrate the same F(λ, θ), fresnel() over the object's R0 = R(λ) and n, k).
Spectrum fresnel_times_light(const PreparedObject& o, std::size_t light, double cos_theta, FresnelModel model);

}  // namespace specshade
