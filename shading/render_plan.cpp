#include "shading/render_plan.hpp"

#include <algorithm>
#include <sstream>
#include <set>

#include "shading/approximations.hpp"
#include "shading/geometry.hpp"
#include "shading/image.hpp"
#include "shading/prepared_scene.hpp"
#include "shading/ray_hits.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

// The arguments written one after the other, as an ostream shows them.
template <class... Parts>
std::string text(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

bool is_filter(const SceneObject& o) { return o.model.kind == ModelKind::Translucent && o.model.translucency.filter; }

bool has_highlight(const Model& m) {
  switch (m.kind) {
    case ModelKind::Phong:
    case ModelKind::PhongWhiteHighlight: return m.phong.W != 0.0;
    case ModelKind::Translucent: return m.translucency.w != 0.0;
    default: return true;  // the metals are all highlight
  }
}

void add_unique(std::vector<FilterMask>& masks, FilterMask m) {
  if (std::find(masks.begin(), masks.end(), m) == masks.end()) masks.push_back(m);
}

}  // namespace

RenderPlan plan_render(const Scene& scene) {
  validate_image_size(scene.width, scene.height, "scene image");
  RenderPlan plan;
  plan.pixels = static_cast<std::size_t>(scene.width) * static_cast<std::size_t>(scene.height);
  plan.objects.resize(scene.objects.size());
  plan.filter_bit.assign(scene.objects.size(), -1);
  int filters = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    plan.objects[i].filter = is_filter(scene.objects[i]);
    plan.objects[i].highlight = has_highlight(scene.objects[i].model);
    if (plan.objects[i].filter) {
      if (filters == kMaxFilterObjects)
        throw InvalidArgument(text("scene has more than ", kMaxFilterObjects, " filtering translucent objects"));
      plan.filter_bit[i] = filters++;
    }
  }
  // lit[i][e]: light e reaches a visible point of object i (N·L > 0).
  std::vector<std::vector<char>> lit(scene.objects.size(), std::vector<char>(scene.lights.size(), 0));
  std::vector<Eigen::Vector3d> directions;
  for (const Light& l : scene.lights) directions.push_back(l.direction.normalized());
  std::set<std::vector<int>> chains;
  std::vector<Hit> hits;
  std::vector<int> chain, previous_chain{-1};
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      const Eigen::Vector2d c = pixel_centre(scene, x, y);
      hits_along(scene, c.x(), c.y(), hits);
      if (!hits.empty()) ++plan.covered_pixels;
      chain.clear();
      FilterMask mask = 0;
      bool opaque = false;
      for (const Hit& hit : hits) {
        const auto i = static_cast<std::size_t>(hit.object);
        chain.push_back(hit.object);
        ObjectPlan& o = plan.objects[i];
        o.visible = true;
        ++o.pixels;
        add_unique(o.filter_masks, mask);
        for (std::size_t e = 0; e < directions.size(); ++e)
          if (!lit[i][e] && ShadingGeometry::from_directions(hit.normal, directions[e], Eigen::Vector3d(0, 0, 1)).lit)
            lit[i][e] = 1;
        if (scene.objects[i].model.kind != ModelKind::Translucent) {
          opaque = true;
          break;
        }
        if (plan.filter_bit[i] >= 0) mask |= FilterMask{1} << plan.filter_bit[i];
      }
      if (!opaque) add_unique(plan.background_masks, mask);
      if (chain != previous_chain) {  // neighbouring pixels mostly see the same chain
        chains.insert(chain);
        previous_chain = chain;
      }
    }
  plan.chains.assign(chains.begin(), chains.end());

  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    ObjectPlan& o = plan.objects[i];
    for (std::size_t e = 0; e < scene.lights.size(); ++e) {
      if (scene.lights[e].weight == 0.0) o.skipped_lights.push_back(text("light ", e, ": weight a_e = 0"));
      else if (!o.visible) o.skipped_lights.push_back(text("light ", e, ": object not visible"));
      else if (!lit[i][e]) o.skipped_lights.push_back(text("light ", e, ": behind every visible point (N·L <= 0)"));
      else o.active_lights.push_back(e);
    }
  }

  // The products of spectra the exact path integrates, and the spectra used.
  auto filters_text = [&](FilterMask m) {
    std::string s;
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
      if (plan.filter_bit[i] >= 0 && (m >> plan.filter_bit[i] & 1)) s.append(" · T(").append(scene.objects[i].name).append(")");
    return s;
  };
  for (FilterMask m : plan.background_masks) plan.products.push_back("C(background) · I(light 0)" + filters_text(m));
  for (std::size_t i = 0; i < scene.objects.size(); ++i)  // C̄_max of the white highlights, eq. (4), (8)
    if (plan.objects[i].highlight && (scene.objects[i].model.kind == ModelKind::PhongWhiteHighlight ||
                                      scene.objects[i].model.kind == ModelKind::Translucent))
      for (FilterMask m : plan.objects[i].filter_masks) plan.products.push_back("E (white)" + filters_text(m));
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectPlan& o = plan.objects[i];
    const std::string name = scene.objects[i].name;
    for (FilterMask m : o.filter_masks) {
      const std::string t = filters_text(m);
      plan.products.push_back("C(" + name + ") · I_a" + t);
      for (std::size_t e : o.active_lights) {
        const bool metal = is_metal(scene.objects[i].model.kind);
        const FresnelModel f = scene.objects[i].model.metal.fresnel;
        if (metal && (f == FresnelModel::ExactConductor || f == FresnelModel::CookTorranceFromR))
          plan.products.push_back(text("F_", to_string(f), "(λ, θ) · I(light ", e, ")", t, " over cos θ (table)"));
        else
          plan.products.push_back(text("C(", name, ") · I(light ", e, ")", t));
        if (o.highlight && !metal) plan.products.push_back(text("I(light ", e, ")", t));
        else if (metal && f == FresnelModel::Schlick) plan.products.push_back(text("I(light ", e, ")", t));
      }
    }
  }
  std::set<std::string> datasets;
  for (const Light& l : scene.lights) datasets.insert("light " + l.spectrum_name);
  if (scene.ambient_name) datasets.insert("ambient " + *scene.ambient_name);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (plan.objects[i].visible) {
      datasets.insert("material " + scene.objects[i].material.description);
      if (scene.objects[i].material.complex_index && is_metal(scene.objects[i].model.kind) &&
          scene.objects[i].model.metal.fresnel == FresnelModel::ExactConductor)
        datasets.insert("n, k of " + scene.objects[i].material.description);
    }
  plan.datasets.assign(datasets.begin(), datasets.end());
  std::vector<std::string> distinct;  // a light seen by several objects is one product
  for (std::string& product : plan.products)
    if (std::find(distinct.begin(), distinct.end(), product) == distinct.end()) distinct.push_back(std::move(product));
  plan.products = std::move(distinct);
  plan.rgb_path_exact = scene_approximations(scene, RGBLights::Actual).empty();
  return plan;
}

std::string explain_plan(const Scene& scene, const RenderPlan& plan, EvaluationPath path) {
  std::string s = text("plan for the ", to_string(path), " path, ", scene.width, " x ", scene.height, " pixels:\n");
  s += text("  pixels: ", plan.covered_pixels, " covered by an object, ", plan.pixels - plan.covered_pixels, " background only (no shading)\n");
  s += text("  visible chains along the rays: ", plan.chains.size(), "\n");
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectPlan& o = plan.objects[i];
    const SceneObject& object = scene.objects[i];
    if (!o.visible) {
      s += text("  object '", object.name, "': not visible — skipped entirely\n");
      continue;
    }
    s += text("  object '", object.name, "': ", o.pixels, " pixels, ", o.active_lights.size(), " of ", scene.lights.size(), " lights evaluated");
    if (!o.highlight) s += ", highlight skipped (weight 0)";
    if (o.filter) s += ", filters what lies behind";
    if (o.filter_masks.size() > 1 || (o.filter_masks.size() == 1 && o.filter_masks.front() != 0))
      s += text(", seen through ", o.filter_masks.size(), " filter set(s)");
    s += "\n";
    for (const std::string& why : o.skipped_lights) s += "    skipped " + why + "\n";
  }
  if (path == EvaluationPath::Exact) {
    s += text("  products of spectra integrated once (", plan.products.size(), "):\n");
    for (const std::string& p : plan.products) s += "    " + p + "\n";
  }
  s += "  spectra used:";
  for (const std::string& d : plan.datasets) s += "\n    " + d;
  s += "\n";
  s += plan.rgb_path_exact ? "  the RGB path with every light's own spectrum is exact for this scene (eq. (1) -> (2))\n"
                           : "  the RGB path is not exact for this scene (see `specshade compare`)\n";
  return s;
}

}  // namespace specshade
