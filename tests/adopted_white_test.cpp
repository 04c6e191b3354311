// The adopted white of the colorimetric display (analysis/adopted_white.hpp): a neutral
// reflectance under any single light displays neutral with the default white "light", and a
// grey lit by A displays warm when the viewer is adapted to D65.
#include <gtest/gtest.h>

#include <cstdio>

#include "analysis/adopted_white.hpp"
#include "analysis/figure_sheets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {
namespace {

// A grey sphere (constant reflectance 0.5, phong, d = 1, W = 0) under one light, filling the
// middle of a small image.
Scene grey_sphere_under(const std::string& light) {
  Scene scene;
  scene.width = 64;
  scene.height = 40;
  scene.camera.view_width = 3.2;
  Light l;
  l.direction = Eigen::Vector3d(1, 1, 1).normalized();
  l.spectrum_name = light;
  l.spectrum = illuminant(light);
  scene.lights.push_back(l);
  scene.background = SpectralDistribution::constant(0.0, scene.wavelengths, "black");
  SceneObject sphere;
  sphere.name = "grey";
  sphere.shape = Sphere{{0, 0, 0}, 0.8};
  sphere.model.kind = ModelKind::Phong;
  sphere.model.phong = PhongParameters{1.0, 0.0, 10.0};
  sphere.material = {"constant 0.5", SpectralDistribution::constant(0.5, scene.wavelengths, "grey"), std::nullopt};
  scene.objects.push_back(sphere);
  return scene;
}

Eigen::Array3i centre_pixel(const Scene& scene, const DisplaySettings& settings) {
  RenderOptions options;
  options.path = SpectralPath{};
  const Render r = render(scene, options);
  const DisplayedRender shown = display_render(r.cie_rgb, scene, settings);
  const std::uint8_t* p = shown.image.data() + 3 * (static_cast<std::size_t>(scene.height / 2) * scene.width + scene.width / 2);
  return {p[0], p[1], p[2]};
}

DisplaySettings colorimetric(const std::string& white) {
  DisplaySettings settings;
  settings.mode = DisplayMode::Colorimetric;
  settings.adopted_white = white;
  return settings;
}

TEST(AdoptedWhite, NeutralUnderEverySingleLightOnTheDefaultDisplay) {
  for (const char* light : {"D65", "A", "F11", "F2", "LED-B1", "E", "D50"}) {
    const Eigen::Array3i rgb = centre_pixel(grey_sphere_under(light), colorimetric("light"));
    std::printf("[ measured ] grey 0.5 under %-6s on the default display: (%d, %d, %d)\n", light, rgb[0], rgb[1], rgb[2]);
    EXPECT_LE(rgb.maxCoeff() - rgb.minCoeff(), 1) << light;
    EXPECT_GT(rgb.minCoeff(), 100) << light;  // 0.5 at d = 1: sRGB 188
  }
}

TEST(AdoptedWhite, GreyUnderAShowsWarmToAViewerAdaptedToD65) {
  const Eigen::Array3i rgb = centre_pixel(grey_sphere_under("A"), colorimetric("D65"));
  std::printf("[ measured ] grey 0.5 under A, adopted white D65: (%d, %d, %d)\n", rgb[0], rgb[1], rgb[2]);
  EXPECT_GT(rgb[0], rgb[1] + 20);
  EXPECT_GT(rgb[1], rgb[2] + 20);
  // Adopted white E with no adaptation shows the CIE RGB numbers' own white: D65 light turns
  // blue-green (the report of issue 11: (170, 192, 196) before the adopted white existed).
  DisplaySettings e = colorimetric("E");
  const Eigen::Array3i cyan = centre_pixel(grey_sphere_under("D65"), e);
  EXPECT_GT(cyan[2], cyan[0] + 10);
}

TEST(AdoptedWhite, WhitesOfTheLightAndOfThePaths) {
  const Scene scene = grey_sphere_under("A");
  const Eigen::Vector3d light = adopted_white_XYZ(scene, "light");
  EXPECT_NEAR(light.y(), 1.0, 1e-15);
  EXPECT_TRUE(light.isApprox(adopted_white_XYZ(scene, "A"), 1e-15));
  EXPECT_TRUE(render_white_XYZ(scene, SpectralPath{}).isApprox(light, 1e-15));
  EXPECT_TRUE(render_white_XYZ(scene, RGBPath{RGBLights::Actual}).isApprox(light, 1e-15));
  const Eigen::Vector3d E = render_white_XYZ(scene, RGBPath{RGBLights::White});
  EXPECT_NEAR(E.x() / E.sum(), 1.0 / 3.0, 1e-3);
  EXPECT_THROW(adopted_white_XYZ(scene, "no-such-light"), InvalidArgument);
  Scene dark = scene;
  dark.lights.clear();
  EXPECT_THROW(adopted_white_XYZ(dark, "light"), InvalidArgument);
}

}  // namespace
}  // namespace specshade
