#include "analysis/paper_figures.hpp"

#include <fmt/format.h>
#include <map>

#include "shading/models/metal_ior.hpp"
#include "spectral/datasets.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {

namespace {

std::string format_value(double v) { return fmt::format("{:g}", v); }

Material colorchecker(const std::string& patch) {
  const auto& chart = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  return {"dataset colorchecker:" + patch, chart.channel(patch), std::nullopt};
}

// Metals recur across figures; each is read and interpolated once per thread (a cache that
// lives as long as the process: the embedded data never change).
Material metal(const std::string& name) {
  static thread_local std::map<std::string, Material> cache;
  if (const auto it = cache.find(name); it != cache.end()) return it->second;
  auto nk = metal_ior(name);
  Material m{"metal " + name, normal_incidence_reflectance(nk), std::move(nk)};
  return cache.emplace(name, std::move(m)).first->second;
}

Light light(const Eigen::Vector3d& direction, double weight) {
  return {direction.normalized(), "E", illuminant("E"), weight};
}

// One sphere of radius 1 at the origin filling a square tile, lit by white light (the
// paper's assumption: E, for which C_s is white in CIE RGB) from the upper right front.
Scene sphere_tile(int tile_size, const Material& material, const Model& model) {
  Scene scene;
  scene.width = tile_size;
  scene.height = tile_size;
  scene.camera.view_width = 2.3;
  scene.lights = {light({1, 1, 1.6}, 1.0)};
  scene.background = SpectralDistribution::constant(0.0, {380, 780, 5}, "black");
  scene.objects.push_back({"sphere", Sphere{{0, 0, 0}, 1.0}, model, material});
  return scene;
}

// A grey wall behind translucent spheres, so that what they let through is seen.
void add_backdrop(Scene& scene, const std::string& patch) {
  Model wall;
  wall.kind = ModelKind::Phong;
  wall.phong = {0.5, 0.0, 1.0};
  scene.objects.push_back({"backdrop", Plane{{0, 0, -1.5}, {0, 0, 1}}, wall, colorchecker(patch)});
}

// Metal figures: main light at the upper right, secondary lights from the left and below.
void metal_lights(Scene& scene, double secondary_weight) {
  scene.lights = {light({1, 1, 1.2}, 1.0)};
  if (secondary_weight > 0) {
    scene.lights.push_back(light({-1, 0.1, 0.4}, secondary_weight));
    scene.lights.push_back(light({0.1, -1, 0.4}, secondary_weight));
  }
}

Model phong_white(double d, double W, double n) {
  Model m;
  m.kind = ModelKind::PhongWhiteHighlight;
  m.phong = {d, W, n};
  return m;
}

Model translucent_model(double t_h, double t_p) {
  Model m;
  m.kind = ModelKind::Translucent;
  m.translucency = {0.5, 1.0, 10.0, t_h, t_p};
  return m;
}

Model metal_eq12(double d, double share1) {
  Model m;
  m.kind = ModelKind::MetalMicrofacet;
  m.metal.d = d;
  const auto lobes = lobes_from_constraint(d, 0.1, 0.4, share1);  // eq. (14): d + D(0) = 1
  m.metal.lobes = {lobes.begin(), lobes.end()};
  m.metal.fresnel = FresnelModel::NormalIncidence;
  m.metal.normalised = true;
  return m;
}

const std::vector<std::string> kMetals{"Au", "Cu", "Ag", "Al", "Pt"};

// Figures 12 and 13: every metal with a cosine-power form (eq. (15) or eq. (16)), d = 0.1,
// the main light and two secondary lights, the weights a_e carried by the lobes.
PaperFigure cosine_power_figure(int tile_size, std::string id, std::string title, std::string notes, ModelKind kind,
                                std::vector<std::vector<CosineLobe>> lobes_per_light) {
  PaperFigure f{std::move(id), std::move(title), std::move(notes), 5, {}};
  for (const auto& name : kMetals) {
    Model m;
    m.kind = kind;
    m.metal.d = 0.1;
    m.metal.cosine_lobes_per_light = lobes_per_light;
    Scene s = sphere_tile(tile_size, metal(name), m);
    metal_lights(s, 1.0);
    f.tiles.push_back({name, std::move(s)});
  }
  return f;
}

}  // namespace

std::vector<PaperFigure> paper_figures(int tile_size) {
  std::vector<PaperFigure> figures;
  const Material red = colorchecker("red");

  {
    PaperFigure f{"fig05", "Fig. 5: eq. (4), highlight exponent n (d = 0.5, W = 1)",
                  "ColorChecker red under E; light from the upper right front.", 5, {}};
    for (double n : {2, 4, 6, 8, 10, 20, 40, 60, 80, 100})
      f.tiles.push_back({"n = " + format_value(n), sphere_tile(tile_size, red, phong_white(0.5, 1.0, n))});
    figures.push_back(std::move(f));
  }
  {
    PaperFigure f{"fig06", "Fig. 6: eq. (4), highlight strength W (d = 0.5, n = 10)",
                  "ColorChecker red under E.", 5, {}};
    for (double W : {1.0, 0.8, 0.6, 0.4, 0.0})
      f.tiles.push_back({"W = " + format_value(W), sphere_tile(tile_size, red, phong_white(0.5, W, 10))});
    figures.push_back(std::move(f));
  }
  {
    PaperFigure f{"fig07", "Fig. 7: eq. (8), tₕ; tₚ = 0 (top), 0.5 (bottom)",
                  "Translucent ColorChecker blue sphere (d = 0.5, w = 1, n = 10) before a yellow wall.", 5, {}};
    for (double t_p : {0.0, 0.5})
      for (double t_h : {0.2, 0.4, 0.6, 0.8, 1.0}) {
        Scene s = sphere_tile(tile_size, colorchecker("blue"), translucent_model(t_h, t_p));
        add_backdrop(s, "yellow");
        f.tiles.push_back({"tₕ = " + format_value(t_h) + ", tₚ = " + format_value(t_p), std::move(s)});
      }
    figures.push_back(std::move(f));
  }
  {
    PaperFigure f{"fig08", "Fig. 8: eq. (8), Kay's enhancement tₚ (tₕ = 0.8)",
                  "The swept t_p values are not legible in the OCR; 0 < t_p < 2 is the paper's range.", 6, {}};
    for (double t_p : {0.0, 0.25, 0.5, 1.0, 1.5, 2.0}) {
      Scene s = sphere_tile(tile_size, colorchecker("blue"), translucent_model(0.8, t_p));
      add_backdrop(s, "yellow");
      f.tiles.push_back({"tₚ = " + format_value(t_p), std::move(s)});
    }
    figures.push_back(std::move(f));
  }
  {
    PaperFigure f{"fig09", "Fig. 9: translucent before opaque",
                  "Opaque ColorChecker red sphere (eq. 4) behind a translucent blue one (eq. 8, w = 1, n = 10, t_h = 0.8, t_p = 1).", 1, {}};
    Scene s = sphere_tile(tile_size * 2, colorchecker("blue"), translucent_model(0.8, 1.0));
    s.width = tile_size * 3;
    s.camera.view_width = 3.6;
    s.objects[0].shape = Sphere{{-0.45, -0.1, 0.5}, 0.9};
    s.objects.push_back({"opaque", Sphere{{0.55, 0.15, -0.6}, 0.85}, phong_white(0.5, 1.0, 10), red});
    add_backdrop(s, "neutral_5");
    f.tiles.push_back({"w = 1, n = 10, tₕ = 0.8, tₚ = 1", std::move(s)});
    figures.push_back(std::move(f));
  }
  {
    PaperFigure f{"fig10", "Fig. 10: eq. (12), main light only (m₁ = 0.1, m₂ = 0.4, d = 0.1)",
                  "Gold (Johnson & Christy) with F(λ,θ) ≈ F(λ,0); the weights satisfy eq. (14) and split the "
                  "highlight between the sharp lobe m1 (share) and the broad lobe m2.", 5, {}};
    for (double share : {1.0, 0.75, 0.5, 0.25, 0.0}) {
      Scene s = sphere_tile(tile_size, metal("Au"), metal_eq12(0.1, share));
      metal_lights(s, 0.0);
      f.tiles.push_back({"m₁ share " + format_value(share), std::move(s)});
    }
    figures.push_back(std::move(f));
  }
  {
    PaperFigure f{"fig11", "Fig. 11: eq. (12) with secondary lights a = 0.7 (left, below)",
                  "m1 = 0.1, m2 = 0.4, d = 0.1, half of D(0) in each lobe (eq. 14).", 5, {}};
    for (const auto& name : kMetals) {
      Scene s = sphere_tile(tile_size, metal(name), metal_eq12(0.1, 0.5));
      metal_lights(s, 0.7);
      f.tiles.push_back({name, std::move(s)});
    }
    figures.push_back(std::move(f));
  }
  figures.push_back(cosine_power_figure(
      tile_size, "fig12", "Fig. 12: eq. (15), main a = 1, n = 13; secondary a = 0.4, n = 1",
      "Light weights are carried by the lobes (a_e of eq. 15); d = 0.1.", ModelKind::MetalHalfVector,
      {{{1.0, 13}}, {{0.4, 1}}}));
  figures.push_back(cosine_power_figure(tile_size, "fig13",
                                        "Fig. 13: eq. (16), main 0.2 (R·V)²⁰ + 0.8 (R·V)³, secondary 0.4 (R·V)²", "d = 0.1.",
                                        ModelKind::MetalMirror, {{{0.2, 20}, {0.8, 3}}, {{0.4, 2}}}));
  return figures;
}

}  // namespace specshade
