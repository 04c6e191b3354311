#pragma once
// A scene of the paper's kind: shapes with a model and a material, lights with spectra,
// an orthographic camera and the display the image is meant for (PAPER.md §1: a 512 × 320
// frame with 5 bits per channel). Read from JSON by scene_json.hpp.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "shading/models/fresnel.hpp"
#include "shading/models/metal.hpp"
#include "shading/models/microfacet.hpp"
#include "shading/models/phong.hpp"
#include "shading/models/translucency.hpp"
#include "spectral/spectral_distribution.hpp"

namespace specshade {

struct Sphere {
  Eigen::Vector3d centre{0, 0, 0};
  double radius = 1.0;
};

// The plane through `point` with unit normal `normal` (facing the viewer to be seen).
struct Plane {
  Eigen::Vector3d point{0, 0, -2};
  Eigen::Vector3d normal{0, 0, 1};
};

using Shape = std::variant<Sphere, Plane>;

enum class ModelKind {
  Phong,               // eq. (1), eq. (2)
  PhongWhiteHighlight, // eq. (3), eq. (4)
  Translucent,         // eq. (7), eq. (8) with Kay's eq. (6)
  MetalMicrofacet,     // eq. (9), eq. (10) spectral, eq. (11), eq. (12) RGB
  MetalHalfVector,     // eq. (15)
  MetalMirror,         // eq. (16)
};

struct MetalParameters {
  double d = 0.1;                                        // ambient coefficient (assumption 1)
  std::vector<BeckmannLobe> lobes;                        // eq. (13) lobes for every light ...
  std::vector<std::vector<BeckmannLobe>> lobes_per_light; // ... or per light (main, secondary)
  std::vector<std::vector<CosineLobe>> cosine_lobes_per_light;  // eq. (15), eq. (16): (a, n) per light
  FresnelModel fresnel = FresnelModel::NormalIncidence;   // spectral path; RGB uses F(λ, 0)
  bool normalised = true;                                 // eq. (12) (no 1/π) rather than (11)
};

struct Model {
  ModelKind kind = ModelKind::PhongWhiteHighlight;
  PhongParameters phong;              // Phong, PhongWhiteHighlight
  TranslucencyParameters translucency;  // Translucent
  MetalParameters metal;              // Metal*
};

// The material: a reflectance C(λ) (for metals R(λ) at normal incidence) and, for metals with
// measured data, the complex index n + ik.
struct Material {
  std::string description;  // "dataset colorchecker:red", "metal Au", "constant 0.5", a file
  SpectralDistribution reflectance;
  std::optional<MultiSpectralDistributions> complex_index;  // columns n, k
};

struct SceneObject {
  std::string name;
  Shape shape;
  Model model;
  Material material;
};

// A directional light: unit vector towards the light, its spectrum and the weight a_e.
struct Light {
  Eigen::Vector3d direction{1, 1, 1};
  std::string spectrum_name;
  SpectralDistribution spectrum;
  double weight = 1.0;
};

// Orthographic camera looking along −z from +z, up +y; the image spans view_width scene units
// horizontally (the vertical span follows from the aspect ratio).
struct Camera {
  Eigen::Vector2d centre{0, 0};
  double view_width = 3.2;
};

struct Scene {
  SpectralShape wavelengths{380.0, 780.0, 5.0};
  int width = 512;   // the paper's frame
  int height = 320;
  int levels = 32;   // 5 bits per channel
  Camera camera;
  std::vector<Light> lights;                // lights[0] is the main light
  std::optional<std::string> ambient_name;  // ambient spectrum I_a; default: the main light's
  std::optional<SpectralDistribution> ambient;
  double ambient_scale = 1.0;
  SpectralDistribution background;          // seen where no object is (and behind translucency)
  std::vector<SceneObject> objects;
  // What the reader accepted but the user should know, e.g. a reflectance above 1, each as
  // "FILE:LINE: PATH: message" (shading/scene/scene_json.hpp); the commands print them on stderr.
  std::vector<std::string> warnings;
};

}  // namespace specshade
