#include "shading/render/prepared_scene.hpp"

#include "spectral/errors.hpp"

namespace specshade {

bool is_metal(ModelKind kind) {
  return kind == ModelKind::MetalMicrofacet || kind == ModelKind::MetalHalfVector || kind == ModelKind::MetalMirror;
}

namespace {

Spectrum unit_luminance(const SpectralGrid& grid, const SpectralDistribution& sd, const std::string& what) {
  Spectrum s = grid.sample(sd);
  const double Y = grid.luminance(s);
  if (!(Y > 0.0)) throw InvalidArgument(what + " has no luminance on the " + grid.name());
  return s / Y;
}

}  // namespace

PreparedScene prepare_scene(const Scene& scene, const SpectralGrid& grid, RGBLights rgb_lights) {
  PreparedScene p{grid, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  p.white_spectrum = p.grid.constant(1.0) / p.grid.luminance(p.grid.constant(1.0));
  p.white_rgb = p.grid.integrate(p.white_spectrum);
  if (scene.lights.empty()) throw InvalidArgument("scene has no lights");
  for (std::size_t e = 0; e < scene.lights.size(); ++e) {
    const Light& light = scene.lights[e];
    p.lights.push_back(unit_luminance(p.grid, light.spectrum, "light " + std::to_string(e) + " (" + light.spectrum_name + ")"));
    p.light_directions.push_back(light.direction.normalized());
    p.light_weights.push_back(light.weight);
  }
  p.ambient = (scene.ambient ? unit_luminance(p.grid, *scene.ambient, "the ambient light") : p.lights.front()) *
              scene.ambient_scale;

  p.background_spectrum = p.grid.sample(scene.background) * p.lights.front();
  p.background_rgb = p.grid.integrate(p.background_spectrum);
  for (const SceneObject& object : scene.objects) {
    PreparedObject o;
    o.object = &object;
    o.reflectance = p.grid.sample(object.material.reflectance);
    if (object.material.complex_index) {
      const auto& nk = *object.material.complex_index;
      o.n = p.grid.sample(nk.channel("n")).max(0.0);
      o.k = p.grid.sample(nk.channel("k")).max(0.0);
      o.has_complex_index = true;
    }
    if (is_metal(object.model.kind) && object.model.metal.fresnel == FresnelModel::ExactConductor && !o.has_complex_index)
      throw InvalidArgument("object '" + object.name + "': the conductor Fresnel term needs a metal with n, k data");
    o.transmission_spectral = o.reflectance;
    o.transmission_rgb = p.grid.integrate(o.reflectance * p.white_spectrum) / p.white_rgb;
    o.spectral.ambient_object = o.reflectance * p.ambient;
    for (const Spectrum& I : p.lights) {
      o.spectral.object_light.push_back(o.reflectance * I);
      o.spectral.light.push_back(I);
    }
    // The RGB path integrates with the spectra its light assumption substitutes.
    auto assumed = [&](const Spectrum& actual) -> const Spectrum& {
      return rgb_lights == RGBLights::Actual ? actual : rgb_lights == RGBLights::Main ? p.lights.front() : p.white_spectrum;
    };
    const double ambient_scale = scene.ambient_scale;
    o.rgb.ambient_object = rgb_lights == RGBLights::Actual
                               ? p.grid.integrate(o.spectral.ambient_object)
                               : p.grid.integrate(o.reflectance * assumed(p.ambient) * ambient_scale);
    for (const Spectrum& I : p.lights) {
      o.rgb.object_light.push_back(p.grid.integrate(o.reflectance * assumed(I)));
      o.rgb.light.push_back(p.grid.integrate(assumed(I)));
    }
    p.objects.push_back(std::move(o));
  }
  return p;
}

}  // namespace specshade
