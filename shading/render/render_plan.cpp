#include "shading/render/render_plan.hpp"

#include <algorithm>
#include <optional>
#include <sstream>
#include <set>
#include <variant>

#include "shading/render/approximations.hpp"
#include "shading/models/geometry.hpp"
#include "image/image.hpp"
#include "shading/render/parallel_rows.hpp"
#include "shading/render/prepared_scene.hpp"
#include "shading/render/ray_hits.hpp"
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

// What the pass over the pixels finds in some of the rows; merged over the threads.
struct RowsTally {
  std::size_t covered_pixels = 0;
  std::vector<std::size_t> pixels;                  // per object
  std::vector<std::vector<FilterMask>> filter_masks;  // per object
  std::vector<std::vector<char>> lit;               // [object][light]: N·L > 0 at a visible point
  std::vector<FilterMask> background_masks;
  std::set<std::vector<int>> chains;

  RowsTally(std::size_t objects, std::size_t lights)
      : pixels(objects, 0), filter_masks(objects), lit(objects, std::vector<char>(lights, 0)) {}

  void add_row(const Scene& scene, const std::vector<int>& filter_bit, const std::vector<Eigen::Vector3d>& directions,
               int y) {
    std::vector<int> chain, previous_chain{-1};
    for (int x = 0; x < scene.width; ++x) {
      const Eigen::Vector2d c = pixel_centre(scene, x, y);
      hits_along(scene, c.x(), c.y(), hits_);
      if (!hits_.empty()) ++covered_pixels;
      chain.clear();
      FilterMask mask = 0;
      bool opaque = false;
      for (const Hit& hit : hits_) {
        const auto i = static_cast<std::size_t>(hit.object);
        chain.push_back(hit.object);
        ++pixels[i];
        add_unique(filter_masks[i], mask);
        for (std::size_t e = 0; e < directions.size(); ++e)
          if (!lit[i][e] && ShadingGeometry::from_directions(hit.normal, directions[e], Eigen::Vector3d(0, 0, 1)).lit)
            lit[i][e] = 1;
        if (scene.objects[i].model.kind != ModelKind::Translucent) {
          opaque = true;
          break;
        }
        if (filter_bit[i] >= 0) mask |= FilterMask{1} << filter_bit[i];
      }
      if (!opaque) add_unique(background_masks, mask);
      if (chain != previous_chain) {  // neighbouring pixels mostly see the same chain
        chains.insert(chain);
        previous_chain = chain;
      }
    }
  }

  void merge(const RowsTally& other) {
    covered_pixels += other.covered_pixels;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      pixels[i] += other.pixels[i];
      for (FilterMask m : other.filter_masks[i]) add_unique(filter_masks[i], m);
      for (std::size_t e = 0; e < lit[i].size(); ++e) lit[i][e] = static_cast<char>(lit[i][e] | other.lit[i][e]);
    }
    for (FilterMask m : other.background_masks) add_unique(background_masks, m);
    chains.insert(other.chains.begin(), other.chains.end());
  }

 private:
  std::vector<Hit> hits_;
};

}  // namespace

RenderPlan plan_render(const Scene& scene, int threads) {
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
  // The pass over the pixels, rows spread over the threads, each thread tallying its own rows.
  std::vector<Eigen::Vector3d> directions;
  for (const Light& l : scene.lights) directions.push_back(l.direction.normalized());
  std::vector<std::optional<RowsTally>> tallies(static_cast<std::size_t>(thread_count(threads)));
  run_on_rows(threads, scene.height, [&](int thread, RowQueue& rows) {
    // Built on its own thread (its memory apart from the other threads': no false sharing),
    // handed over when done.
    RowsTally tally(scene.objects.size(), scene.lights.size());
    for (int y; rows.next(y);) tally.add_row(scene, plan.filter_bit, directions, y);
    tallies[static_cast<std::size_t>(thread)].emplace(std::move(tally));
  });
  RowsTally& all = *tallies.front();
  for (std::size_t t = 1; t < tallies.size(); ++t) all.merge(*tallies[t]);
  plan.covered_pixels = all.covered_pixels;
  std::vector<std::vector<char>>& lit = all.lit;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    ObjectPlan& o = plan.objects[i];
    o.visible = all.pixels[i] > 0;
    o.pixels = all.pixels[i];
    o.filter_masks = std::move(all.filter_masks[i]);
    std::sort(o.filter_masks.begin(), o.filter_masks.end());  // the same plan on any number of threads
  }
  plan.background_masks = std::move(all.background_masks);
  std::sort(plan.background_masks.begin(), plan.background_masks.end());
  plan.chains.assign(all.chains.begin(), all.chains.end());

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
  for (std::size_t i = 0; i < scene.objects.size(); ++i)  // C̄_max of the white highlights, eq. (4), eq. (8)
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

std::string explain_plan(const Scene& scene, const RenderPlan& plan, const RenderPath& path) {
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
  if (std::holds_alternative<ExactPath>(path)) {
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
