#include "analysis/adopted_white.hpp"

#include <string>
#include <variant>

#include "spectral/colour/colour_space.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/spectral_grid.hpp"

namespace specshade {

namespace {

// XYZ at Y = 1 of the perfect diffuser under `light`, on the scene's grid.
Eigen::Vector3d white_under(const Scene& scene, const SpectralDistribution& light) {
  const SpectralGrid grid(scene.wavelengths);
  const RGB cie_rgb = grid.integrate(grid.sample(light));
  const Eigen::Vector3d XYZ = rgb_colour_space("cie-rgb").RGB_to_XYZ * cie_rgb.matrix();
  if (!XYZ.allFinite() || !(XYZ.y() > 0.0))
    throw InvalidArgument("adopted white: " + light.name() + " has no luminance on the scene's wavelengths " +
                          scene.wavelengths.to_string());
  return XYZ / XYZ.y();
}

}  // namespace

Eigen::Vector3d adopted_white_XYZ(const Scene& scene, std::string_view choice) {
  if (choice == "light") {
    if (scene.lights.empty()) throw InvalidArgument("adopted white \"light\": the scene has no light");
    return white_under(scene, scene.lights.front().spectrum);
  }
  try {
    return white_under(scene, illuminant(choice));
  } catch (const InvalidArgument& e) {
    throw InvalidArgument("adopted white: expected \"light\" (the main light's white) or an illuminant name; " +
                          std::string(e.what()));
  }
}

Eigen::Vector3d render_white_XYZ(const Scene& scene, const RenderPath& path) {
  if (const auto* rgb = std::get_if<RGBPath>(&path); rgb && rgb->lights == RGBLights::White)
    return white_under(scene, illuminant("E"));
  return adopted_white_XYZ(scene, "light");
}

}  // namespace specshade
