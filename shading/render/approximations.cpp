#include "shading/render/approximations.hpp"

#include "shading/render/prepared_scene.hpp"
#include "spectral/spectral_grid.hpp"

namespace specshade {

namespace {

// Two spectra are the same light when they agree after scaling to Y = 1.
bool same_light(const SpectralGrid& grid, const SpectralDistribution& a, const SpectralDistribution& b) {
  const Spectrum sa = grid.sample(a), sb = grid.sample(b);
  const double ya = grid.luminance(sa), yb = grid.luminance(sb);
  if (!(ya > 0) || !(yb > 0)) return false;
  return ((sa / ya - sb / yb).abs() <= 1e-12 * (sa / ya).abs().maxCoeff()).all();
}

}  // namespace

std::vector<Approximation> scene_approximations(const Scene& scene, RGBLights rgb_lights) {
  std::vector<Approximation> out;
  if (scene.lights.empty()) return out;
  const SpectralGrid grid(scene.wavelengths);
  const SpectralDistribution white = SpectralDistribution::constant(1.0, scene.wavelengths, "E");
  const SpectralDistribution& main = scene.lights.front().spectrum;
  const SpectralDistribution& ambient = scene.ambient ? *scene.ambient : main;
  if (rgb_lights == RGBLights::White) {
    for (std::size_t e = 0; e < scene.lights.size(); ++e)
      if (!same_light(grid, scene.lights[e].spectrum, white))
        out.push_back({"white-light", "light " + std::to_string(e) + " (" + scene.lights[e].spectrum_name +
                                          ") is taken as white E: C_s = white, C_0 under E"});
    if (!same_light(grid, ambient, white))
      out.push_back({"ambient", "the ambient light is taken as white E (I_a = d I_w)"});
  }
  if (rgb_lights == RGBLights::Main) {
    for (std::size_t e = 1; e < scene.lights.size(); ++e)
      if (!same_light(grid, scene.lights[e].spectrum, main))
        out.push_back({"secondary-light spectra", "light " + std::to_string(e) + " (" + scene.lights[e].spectrum_name +
                                                      ") is taken with the main light's spectrum (I_e = a_e I_w)"});
    if (!same_light(grid, ambient, main))
      out.push_back({"ambient", "the ambient light is taken with the main light's spectrum (I_a = d I_w)"});
  }
  for (const SceneObject& object : scene.objects) {
    if (is_metal(object.model.kind) && object.model.metal.fresnel != FresnelModel::NormalIncidence &&
        object.model.metal.fresnel != FresnelModel::Schlick)
      out.push_back({"fresnel", "object '" + object.name + "': F(λ, θ) ≈ F(λ, 0) on the RGB path, " +
                                    to_string(object.model.metal.fresnel) + " on the spectral path"});
    // Schlick's F = R + (1 − R)(1 − cos θ)⁵ is linear in R, so on C_0 and C_s it is the integral
    // of the spectral Schlick term: not an approximation of the RGB path.
    if (object.model.kind == ModelKind::Translucent && object.model.translucency.filter)
      out.push_back({"filter", "object '" + object.name +
                                   "': the light behind is filtered channel by channel in RGB, by T(λ) spectrally"});
  }
  return out;
}

}  // namespace specshade
