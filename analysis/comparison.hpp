#pragma once
// Measuring the RGB shortcut against the full spectral computation, pixel by pixel
// (`specshade compare`). Three renders of one scene:
//   spectral      the reference: S(λ) per pixel, every light with its own spectrum;
//   rgb (assumed) the paper's shortcut under a light assumption (white light by default);
//   rgb (actual)  the RGB path with every light's own spectrum.
// Their differences split the error: rgb(actual) vs rgb(assumed) is what the light
// assumption costs; spectral vs rgb(actual) is what no choice of RGB light can fix
// (F(λ, θ) ≈ F(λ, 0) for metals, filtering translucency, several spectra on one object).
// ΔE00 is computed on the normalised CIE RGB values over the pixels an object covers, two ways,
// each with its reference whites:
//   absolute  both renders' CIELAB relative to one white, the display white E (XYZ (1, 1, 1)):
//             the difference of the two images as numbers; under a coloured light it counts
//             the light's colour where one render has it and the other does not;
//   adapted   each render's CIELAB relative to the white of what it renders
//             (adopted_white.hpp: the main light's for the spectral path and the RGB path with
//             the main or actual lights, E for the RGB path under white lights): the error an
//             observer adapted to each image would see.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "shading/render/approximations.hpp"
#include "analysis/colour_error.hpp"
#include "analysis/error_statistics.hpp"
#include "shading/render/renderer.hpp"

namespace specshade {

// One difference measured with one choice of whites.
struct ErrorMeasure {
  Eigen::Vector3d reference_white_XYZ = Eigen::Vector3d::Ones();
  Eigen::Vector3d test_white_XYZ = Eigen::Vector3d::Ones();
  std::vector<double> delta_E00;            // per pixel
  ErrorStatistics statistics;               // over the covered pixels
  std::vector<ErrorStatistics> per_object;  // over the pixels where each object is in front (Scene::objects order)
};

struct ErrorSplit {
  std::string name;       // "spectral vs rgb", ...
  std::string reference;  // which render is the reference
  std::string test;
  ErrorMeasure absolute;
  ErrorMeasure adapted;
};

struct SceneComparison {
  Render spectral;
  Render rgb_assumed;
  Render rgb_actual;
  RGBLights assumption = RGBLights::White;
  ErrorSplit total;          // spectral vs rgb (assumed)
  ErrorSplit light_assumption;  // rgb (actual) vs rgb (assumed)
  ErrorSplit spectral_products; // spectral vs rgb (actual)
  std::vector<Approximation> approximations;
  double seconds_spectral = 0, seconds_rgb = 0;
};

SceneComparison compare_scene(const Scene& scene, RGBLights assumption);

}  // namespace specshade
