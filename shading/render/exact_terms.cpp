#include "shading/render/exact_terms.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/errors.hpp"

namespace specshade {

double fresnel_table_tolerance(double delta_E00_tolerance) {
  if (!(delta_E00_tolerance > 0.0) || !std::isfinite(delta_E00_tolerance))
    throw InvalidArgument("the ΔE00 tolerance must be positive and finite");
  return delta_E00_tolerance / 100.0;
}

Spectrum fresnel_times_light(const PreparedObject& o, std::size_t light, double cos_theta, FresnelModel model) {
  if (model == FresnelModel::NormalIncidence) return o.spectral.object_light[light];
  return fresnel(model, cos_theta, o.reflectance, o.n, o.k) * o.spectral.light[light];
}

ExactTerms::ExactTerms(const Scene& scene, const PreparedScene& p, const RenderPlan& plan, double delta_E00_tolerance) {
  const double table_tolerance = fresnel_table_tolerance(delta_E00_tolerance);
  std::vector<FilterMask> masks = plan.background_masks;
  for (const ObjectPlan& o : plan.objects)
    for (FilterMask m : o.filter_masks)
      if (std::find(masks.begin(), masks.end(), m) == masks.end()) masks.push_back(m);
  for (FilterMask m : masks) {
    ExactMaskTerms t;
    t.mask = m;
    Spectrum T = p.grid.constant(1.0);  // PAPER.md §5: light from behind a filter times its T(λ)
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
      if (plan.filter_bit[i] >= 0 && (m >> plan.filter_bit[i] & 1)) T *= p.objects[i].transmission_spectral;
    t.white = p.grid.integrate(p.white_spectrum * T);
    t.background = p.grid.integrate(p.background_spectrum * T);
    t.objects.resize(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const ObjectPlan& op = plan.objects[i];
      if (std::find(op.filter_masks.begin(), op.filter_masks.end(), m) == op.filter_masks.end()) continue;
      const PreparedObject& o = p.objects[i];
      ExactObjectTerms x;
      x.rgb.ambient_object = p.grid.integrate(o.spectral.ambient_object * T);
      // Every light gets its products (inactive ones are never evaluated, so they stay cheap
      // to keep: three dot products each); tables only for the active lights.
      for (std::size_t e = 0; e < p.lights.size(); ++e) {
        x.rgb.object_light.push_back(p.grid.integrate(o.spectral.object_light[e] * T));
        x.rgb.light.push_back(p.grid.integrate(o.spectral.light[e] * T));
      }
      const Model& model = scene.objects[i].model;
      const FresnelModel f = model.metal.fresnel;
      x.fresnel_output.assign(p.lights.size(), -1);
      if (is_metal(model.kind) && (f == FresnelModel::ExactConductor || f == FresnelModel::CookTorranceFromR) &&
          !op.active_lights.empty()) {
        // The weights of every active light, W_e = r̄ḡb̄ · I_e T, as rows: one product per node.
        const auto K = static_cast<Eigen::Index>(op.active_lights.size());
        Eigen::MatrixXd weights(3 * K, p.grid.size());
        for (Eigen::Index k = 0; k < K; ++k) {
          const std::size_t e = op.active_lights[static_cast<std::size_t>(k)];
          x.fresnel_output[e] = k;
          const Eigen::RowVectorXd IT = (o.spectral.light[e] * T).matrix().transpose();
          weights.middleRows(3 * k, 3) = p.grid.to_CIE_RGB().array().rowwise() * IT.array();
        }
        x.fresnel = FresnelIntegralTable::build(
            [&](double c) {
              const Eigen::VectorXd G = weights * fresnel(f, c, o.reflectance, o.n, o.k).matrix();
              return FresnelIntegralTable::Values(Eigen::Map<const Eigen::MatrixXd>(G.data(), 3, K));
            },
            table_tolerance);
        ++tables_;
        evaluations_ += static_cast<std::size_t>(x.fresnel.evaluations());
        largest_table_ = std::max(largest_table_, x.fresnel.intervals());
        largest_dense_table_ = std::max(largest_dense_table_, x.fresnel.dense_intervals());
      }
      t.objects[i] = std::move(x);
    }
    masks_.push_back(std::move(t));
  }
}

const ExactMaskTerms& ExactTerms::mask_terms(FilterMask mask) const {
  for (const ExactMaskTerms& t : masks_)
    if (t.mask == mask) return t;
  throw Error("exact path: a filter set was reached that the plan did not find");
}

}  // namespace specshade
