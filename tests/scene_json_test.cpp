// Scene files (shading/SCENES.md): the valid examples of tests/data/scenes/ parse to the values
// they state, with the defaults of scene.hpp for what they leave out; every malformed scene of
// tests/data/scenes/malformed/ is rejected with its line and message.
#include <gtest/gtest.h>

#include "malformed_inputs.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "shading/models/metal_ior.hpp"
#include "shading/scene/scene_json.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(SPECSHADE_TEST_DIR) / "data" / "scenes";

Scene scene_file(const std::string& name) { return read_scene_file((kScenes / name).string()); }

void expect_same_values(const SpectralDistribution& actual, const SpectralDistribution& expected,
                        const std::string& what) {
  EXPECT_EQ(actual.wavelengths_nm(), expected.wavelengths_nm()) << what;
  EXPECT_EQ(actual.values(), expected.values()) << what;
}

void expect_unit(const Eigen::Vector3d& v, const Eigen::Vector3d& direction, const std::string& what) {
  EXPECT_NEAR(v.norm(), 1.0, 1e-15) << what;
  EXPECT_LT((v - direction.normalized()).norm(), 1e-15) << what;
}

// eq. (14): d + w1/m1² + w2/m2² = 1.
double highlight_centre(double d, const std::vector<BeckmannLobe>& lobes) {
  double sum = d;
  for (const auto& lobe : lobes) sum += lobe.weight / (lobe.m * lobe.m);
  return sum;
}

TEST(SceneJson, MinimalSceneTakesTheDefaults) {
  const Scene scene = scene_file("minimal.json");
  const Scene defaults;
  EXPECT_EQ(scene.wavelengths, defaults.wavelengths);
  EXPECT_EQ(scene.width, 512);
  EXPECT_EQ(scene.height, 320);
  EXPECT_EQ(scene.levels, 32);
  EXPECT_EQ(scene.camera.centre, Eigen::Vector2d(0, 0));
  EXPECT_EQ(scene.camera.view_width, 3.2);

  ASSERT_EQ(scene.lights.size(), 1u);
  expect_unit(scene.lights[0].direction, {1, 1, 1}, "default direction");
  EXPECT_EQ(scene.lights[0].spectrum_name, "D65");  // the default light (SCENES.md)
  expect_same_values(scene.lights[0].spectrum, illuminant("D65"), "default light");
  EXPECT_EQ(scene.lights[0].weight, 1.0);
  EXPECT_FALSE(scene.ambient.has_value());  // the main light's
  EXPECT_FALSE(scene.ambient_name.has_value());
  EXPECT_EQ(scene.ambient_scale, 1.0);
  // Background: constant 0 on the scene's wavelengths.
  EXPECT_EQ(scene.background.wavelengths_nm(), defaults.wavelengths.wavelengths_nm());
  for (double v : scene.background.values()) EXPECT_EQ(v, 0.0);

  ASSERT_EQ(scene.objects.size(), 1u);
  const SceneObject& o = scene.objects[0];
  EXPECT_EQ(o.name, "");
  ASSERT_TRUE(std::holds_alternative<Sphere>(o.shape));
  EXPECT_EQ(std::get<Sphere>(o.shape).centre, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(std::get<Sphere>(o.shape).radius, 1.0);
  EXPECT_EQ(o.material.description, "constant 0.5");
  EXPECT_FALSE(o.material.complex_index.has_value());
  EXPECT_EQ(o.material.reflectance.size(), defaults.wavelengths.size());
  EXPECT_EQ(o.material.reflectance(550.0), 0.5);
  EXPECT_EQ(o.model.kind, ModelKind::PhongWhiteHighlight);
  EXPECT_EQ(o.model.phong.d, 0.5);
  EXPECT_EQ(o.model.phong.W, 1.0);
  EXPECT_EQ(o.model.phong.n, 10.0);
}

TEST(SceneJson, Figure9TranslucentSphereInFrontOfAnOpaqueOne) {
  const Scene scene = scene_file("figure9_translucent.json");
  EXPECT_EQ(scene.width, 256);
  EXPECT_EQ(scene.height, 160);
  EXPECT_EQ(scene.levels, 32);
  EXPECT_EQ(scene.camera.centre, Eigen::Vector2d(0.25, 0));
  EXPECT_EQ(scene.camera.view_width, 4.0);
  ASSERT_EQ(scene.objects.size(), 2u);

  const SceneObject& front = scene.objects[0];
  EXPECT_EQ(front.name, "translucent");
  EXPECT_EQ(std::get<Sphere>(front.shape).centre, Eigen::Vector3d(-0.5, 0, 1));
  EXPECT_EQ(std::get<Sphere>(front.shape).radius, 0.8);
  EXPECT_EQ(front.model.kind, ModelKind::Translucent);
  EXPECT_EQ(front.model.translucency.d, 0.5);
  EXPECT_EQ(front.model.translucency.w, 1.0);
  EXPECT_EQ(front.model.translucency.n, 10.0);
  EXPECT_EQ(front.model.translucency.t_h, 0.8);
  EXPECT_EQ(front.model.translucency.t_p, 1.0);
  // The built-in sample set name resolves to its dataset, column by label.
  EXPECT_EQ(front.material.description, "dataset colorchecker:blue");
  expect_same_values(front.material.reflectance,
                     dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions.channel("blue"), "blue");

  const SceneObject& back = scene.objects[1];
  EXPECT_EQ(back.model.kind, ModelKind::PhongWhiteHighlight);
  EXPECT_EQ(back.material.description, "dataset reflectances/cie_cri_tcs.csv:TCS09");
  expect_same_values(back.material.reflectance, dataset("reflectances/cie_cri_tcs.csv").distributions.channel("TCS09"),
                     "TCS09");
}

TEST(SceneJson, Figure11MetalLobesFromEq14AndPerLight) {
  const Scene scene = scene_file("figure11_metal.json");
  EXPECT_EQ(scene.wavelengths, (SpectralShape{360, 830, 10}));
  ASSERT_EQ(scene.lights.size(), 3u);
  expect_unit(scene.lights[1].direction, {-1, 0, 0.2}, "light 1");
  expect_unit(scene.lights[2].direction, {0, -0.6, 0.8}, "light 2");
  EXPECT_EQ(scene.lights[1].weight, 0.7);
  EXPECT_EQ(scene.lights[2].spectrum_name, "A");
  expect_same_values(scene.lights[2].spectrum, illuminant("A"), "A");
  ASSERT_TRUE(scene.ambient.has_value());
  EXPECT_EQ(scene.ambient_name, "E");
  EXPECT_EQ(scene.ambient_scale, 0.5);
  EXPECT_EQ(scene.background(500.0), 0.2);
  EXPECT_EQ(scene.background.size(), 48u);

  ASSERT_EQ(scene.objects.size(), 2u);
  const SceneObject& gold = scene.objects[0];
  EXPECT_EQ(gold.model.kind, ModelKind::MetalMicrofacet);
  const MetalParameters& m = gold.model.metal;
  EXPECT_EQ(m.d, 0.1);
  EXPECT_EQ(m.fresnel, FresnelModel::ExactConductor);
  EXPECT_FALSE(m.normalised);
  // "lobes": eq. (14) with share1 = 0.5: w1/m1² = w2/m2² = (1 − d)/2.
  ASSERT_EQ(m.lobes.size(), 2u);
  EXPECT_EQ(m.lobes[0].m, 0.1);
  EXPECT_EQ(m.lobes[1].m, 0.4);
  EXPECT_NEAR(highlight_centre(m.d, m.lobes), 1.0, 1e-14);
  EXPECT_NEAR(m.lobes[0].weight, 0.45 * 0.01, 1e-16);
  EXPECT_NEAR(m.lobes[1].weight, 0.45 * 0.16, 1e-15);
  // "lobes_per_light": eq. (14) with share1 = 0.25, then explicit lobes.
  ASSERT_EQ(m.lobes_per_light.size(), 3u);
  ASSERT_EQ(m.lobes_per_light[0].size(), 2u);
  EXPECT_NEAR(highlight_centre(m.d, m.lobes_per_light[0]), 1.0, 1e-14);
  EXPECT_NEAR(m.lobes_per_light[0][0].weight / (0.1 * 0.1), 0.25 * 0.9, 1e-14);
  ASSERT_EQ(m.lobes_per_light[1].size(), 2u);
  EXPECT_EQ(m.lobes_per_light[1][0].weight, 0.005);
  EXPECT_EQ(m.lobes_per_light[1][1].m, 0.4);
  ASSERT_EQ(m.lobes_per_light[2].size(), 1u);
  EXPECT_EQ(m.lobes_per_light[2][0].weight, 0.01);
  EXPECT_EQ(m.lobes_per_light[2][0].m, 0.3);
  // {"metal": "Au"}: R0 from n, k and the complex index itself.
  EXPECT_EQ(gold.material.description, "metal Au");
  ASSERT_TRUE(gold.material.complex_index.has_value());
  const MultiSpectralDistributions nk = metal_ior("Au");
  EXPECT_EQ(gold.material.complex_index->labels(), (std::vector<std::string>{"n", "k"}));
  EXPECT_EQ(gold.material.complex_index->values(), nk.values());
  expect_same_values(gold.material.reflectance, normal_incidence_reflectance(nk), "R0 of Au");

  // A metal model on a paint, with Schlick's F from R0 = the reflectance; a plane.
  const SceneObject& paint = scene.objects[1];
  EXPECT_EQ(paint.model.kind, ModelKind::MetalMicrofacet);
  EXPECT_EQ(paint.model.metal.fresnel, FresnelModel::Schlick);
  EXPECT_TRUE(paint.model.metal.normalised);
  EXPECT_TRUE(paint.model.metal.lobes_per_light.empty());
  ASSERT_EQ(paint.model.metal.lobes.size(), 1u);
  EXPECT_EQ(paint.model.metal.lobes[0].weight, 0.0016);
  ASSERT_TRUE(std::holds_alternative<Plane>(paint.shape));
  EXPECT_EQ(std::get<Plane>(paint.shape).point, Eigen::Vector3d(0, 0, -3));
  EXPECT_EQ(std::get<Plane>(paint.shape).normal, Eigen::Vector3d(0, 0, 1));
  EXPECT_FALSE(paint.material.complex_index.has_value());
}

TEST(SceneJson, Figures12And13CosineLobesPerLight) {
  const Scene scene = scene_file("figures12_13_cosine.json");
  ASSERT_EQ(scene.lights.size(), 3u);
  for (const auto& light : scene.lights) EXPECT_EQ(light.spectrum_name, "D65");
  ASSERT_EQ(scene.objects.size(), 2u);

  const MetalParameters& eq15 = scene.objects[0].model.metal;
  EXPECT_EQ(scene.objects[0].model.kind, ModelKind::MetalHalfVector);
  EXPECT_EQ(scene.objects[0].material.description, "metal Cu");
  // Two entries for three lights: the third light takes the last entry.
  ASSERT_EQ(eq15.cosine_lobes_per_light.size(), 3u);
  ASSERT_EQ(eq15.cosine_lobes_per_light[0].size(), 1u);
  EXPECT_EQ(eq15.cosine_lobes_per_light[0][0].a, 1.0);
  EXPECT_EQ(eq15.cosine_lobes_per_light[0][0].exponent, 13.0);
  for (std::size_t e : {1u, 2u}) {
    ASSERT_EQ(eq15.cosine_lobes_per_light[e].size(), 1u);
    EXPECT_EQ(eq15.cosine_lobes_per_light[e][0].a, 0.4);
    EXPECT_EQ(eq15.cosine_lobes_per_light[e][0].exponent, 1.0);
  }

  const MetalParameters& eq16 = scene.objects[1].model.metal;
  EXPECT_EQ(scene.objects[1].model.kind, ModelKind::MetalMirror);
  ASSERT_EQ(eq16.cosine_lobes_per_light.size(), 3u);
  ASSERT_EQ(eq16.cosine_lobes_per_light[0].size(), 2u);
  EXPECT_EQ(eq16.cosine_lobes_per_light[0][0].a, 0.2);
  EXPECT_EQ(eq16.cosine_lobes_per_light[0][0].exponent, 20.0);
  EXPECT_EQ(eq16.cosine_lobes_per_light[0][1].a, 0.8);
  EXPECT_EQ(eq16.cosine_lobes_per_light[0][1].exponent, 3.0);
  EXPECT_EQ(eq16.cosine_lobes_per_light[1][0].exponent, 2.0);
  // {"a": 0.3}: the exponent takes CosineLobe's default.
  EXPECT_EQ(eq16.cosine_lobes_per_light[2][0].a, 0.3);
  EXPECT_EQ(eq16.cosine_lobes_per_light[2][0].exponent, CosineLobe{}.exponent);
}

// The lamp and the paints are in tests/data/scenes/spectra/, named relative to the scene.
TEST(SceneJson, FilesResolveAgainstTheScenesFolder) {
  const Scene scene = scene_file("files.json");
  const std::string lamp = (kScenes / "spectra" / "lamp.csv").lexically_normal().string();
  const std::string paints = (kScenes / "spectra" / "paints.csv").lexically_normal().string();
  EXPECT_EQ(scene.wavelengths, (SpectralShape{400, 700, 10}));

  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.lights[0].spectrum_name, "file " + lamp + ":warm_lamp");  // its only column
  EXPECT_EQ(scene.lights[0].direction, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(scene.lights[0].spectrum.size(), 9u);
  EXPECT_EQ(scene.lights[0].spectrum(380.0), 20.0);
  EXPECT_EQ(scene.lights[0].spectrum(780.0), 180.0);
  EXPECT_EQ(scene.lights[1].spectrum_name, "constant 50");
  EXPECT_EQ(scene.lights[1].spectrum(555.0), 50.0);
  EXPECT_EQ(scene.lights[1].spectrum.size(), 31u);  // on the scene's wavelengths
  EXPECT_EQ(scene.lights[1].weight, 0.25);
  ASSERT_TRUE(scene.ambient.has_value());
  EXPECT_EQ(scene.ambient_name, "file " + lamp + ":warm_lamp");
  EXPECT_EQ((*scene.ambient)(580.0), 100.0);

  EXPECT_EQ(scene.background(480.0), 0.10);  // ochre
  EXPECT_EQ(scene.background(780.0), 0.65);
  const SceneObject& ball = scene.objects.at(0);
  EXPECT_EQ(ball.name, "teal ball");
  EXPECT_EQ(ball.material.description, "file " + paints + ":teal");
  EXPECT_EQ(ball.material.reflectance.size(), 5u);
  EXPECT_EQ(ball.material.reflectance(480.0), 0.40);
  EXPECT_EQ(ball.model.kind, ModelKind::Phong);
  EXPECT_EQ(ball.model.phong.d, 0.3);
  EXPECT_EQ(ball.model.phong.W, 0.6);
  EXPECT_EQ(ball.model.phong.n, 20.0);

  // The same text read with read_scene_json and the folder given explicitly.
  std::ifstream in(kScenes / "files.json");
  std::stringstream text;
  text << in.rdbuf();
  const Scene again = read_scene_json(text.str(), "files.json", kScenes.string());
  EXPECT_EQ(again.objects.at(0).material.description, ball.material.description);
  // Without the folder the relative names do not resolve (the working directory is elsewhere).
  const std::filesystem::path cwd = std::filesystem::current_path();
  if (!std::filesystem::exists(cwd / "spectra" / "lamp.csv")) {
    try {
      read_scene_json(text.str(), "files.json", "");
      ADD_FAILURE() << "read without its folder";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "files.json");
      EXPECT_EQ(e.line(), 4u);
      EXPECT_EQ(e.message(), "lights[0].spectrum.file: no such file: spectra/lamp.csv");
    }
  }
}

// The example of shading/SCENES.md (its first ```json block) is a valid scene.
TEST(SceneJson, DocumentationExampleParses) {
  std::ifstream in(std::filesystem::path(SPECSHADE_SOURCE_DIR) / "shading" / "SCENES.md");
  ASSERT_TRUE(in.good());
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const auto begin = text.find("```json\n");
  ASSERT_NE(begin, std::string::npos);
  const auto end = text.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const Scene scene = read_scene_json(text.substr(begin + 8, end - begin - 8), "SCENES.md", kScenes.string());
  EXPECT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.objects.size(), 3u);
}

TEST(SceneJson, ErrorsNameTheSourceAndLine) {
  // CRLF line endings and a byte order mark do not shift the lines.
  const std::string text =
      "\xEF\xBB\xBF{\r\n  \"lights\": [{}],\r\n  \"objects\": [{\"shape\": {\"sphere\": {}},\r\n"
      "    \"material\": {\"constant\": 0.5},\r\n    \"model\": {\"type\": \"phong\", \"n\": \"ten\"}}]\r\n}\r\n";
  try {
    read_scene_json(text, "inline.json", "");
    ADD_FAILURE() << "read without error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "inline.json");
    EXPECT_EQ(e.line(), 5u);
    EXPECT_STREQ(e.what(), "inline.json:5: objects[0].model.n: expected a number >= 0, found \"ten\"");
  }
}

TEST(SceneJson, UnreadableFile) {
  for (const std::filesystem::path& path : {kScenes / "no_such_scene.json", kScenes / "malformed"}) {
    try {
      read_scene_file(path.string());
      ADD_FAILURE() << path << " read without error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), path.string());
      EXPECT_EQ(e.line(), 0u);
      EXPECT_EQ(e.message(), "cannot open file for reading");
    }
  }
}

// Each file of tests/data/scenes/malformed/ is listed in expected_messages.txt with the line and
// a substring of the message its ParseError must carry. Adding a case is adding a file and a line.
TEST(SceneJson, MalformedScenesThrowTheirExpectedMessage) {
  const std::filesystem::path dir = kScenes / "malformed";
  test_support::expect_every_malformed_input_rejected(
      dir, [](const std::string& path) { return std::to_string(read_scene_file(path).objects.size()) + " objects"; }, 20u);
}

// An RGB material is upsampled to a reflectance: linear sRGB (0.8, 0.2, 0.1) by Jakob & Hanika
// comes back as that sRGB under D65 (spectral_upsampling_test.cpp checks the round trip over
// the whole cube); the same grey by every method is flat; a wrong method names the line.
TEST(SceneJson, RgbMaterialsAreUpsampled) {
  const auto scene_with = [](const std::string& material) {
    return "{\n  \"lights\": [{}],\n  \"objects\": [{\"shape\": {\"sphere\": {}},\n    \"material\": " + material +
           ",\n    \"model\": {\"type\": \"phong\"}}]\n}\n";
  };
  for (const char* method : {"jakob2019", "mallett2019", "smits1999"}) {
    const Scene grey = read_scene_json(
        scene_with(std::string("{\"rgb\": [0.5, 0.5, 0.5], \"upsampling\": \"") + method + "\"}"), "rgb.json", "");
    const auto& r = grey.objects.at(0).material.reflectance;
    for (const double nm : {450.0, 550.0, 650.0}) EXPECT_NEAR(r(nm), 0.5, 0.02) << method << " at " << nm;
    EXPECT_NE(grey.objects[0].material.description.find(method), std::string::npos);
  }
  const Scene red = read_scene_json(scene_with("{\"rgb\": [0.8, 0.2, 0.1], \"space\": \"srgb\"}"), "rgb.json", "");
  const auto& r = red.objects.at(0).material.reflectance;
  EXPECT_GT(r(650.0), r(450.0));  // a red: more reflected at long wavelengths
  for (const double nm : {380.0, 500.0, 700.0, 830.0}) {
    EXPECT_GE(r(nm), 0.0);
    EXPECT_LE(r(nm), 1.0);
  }
  try {
    read_scene_json(scene_with("{\"rgb\": [0.8, 0.2, 0.1],\n \"upsampling\": \"magic\"}"), "rgb.json", "");
    ADD_FAILURE() << "read without error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 5u) << e.what();
    EXPECT_NE(e.message().find("objects[0].material.upsampling"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_scene_json(scene_with("{\"rgb\": [0.8, 1.2, 0.1]}"), "rgb.json", ""), ParseError);
  EXPECT_THROW(read_scene_json(scene_with("{\"constant\": 0.5, \"space\": \"srgb\"}"), "rgb.json", ""), ParseError);
}

}  // namespace
}  // namespace specshade
