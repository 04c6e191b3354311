#pragma once
// Measuring the RGB shortcut against the full spectral computation, pixel by pixel
// (`specshade compare`). Three renders of one scene:
//   spectral      the reference: S(λ) per pixel, every light with its own spectrum;
//   rgb (assumed) the paper's shortcut under a light assumption (white light by default);
//   rgb (actual)  the RGB path with every light's own spectrum.
// Their differences split the error: rgb(actual) vs rgb(assumed) is what the light
// assumption costs; spectral vs rgb(actual) is what no choice of RGB light can fix
// (F(λ, θ) ≈ F(λ, 0) for metals, filtering translucency, several spectra on one object).
// ΔE00 is computed on the normalised CIE RGB values, with CIELAB relative to the display
// white E (XYZ = (1, 1, 1)), over the pixels an object covers.

#include <string>
#include <vector>

#include "shading/render/approximations.hpp"
#include "analysis/colour_error.hpp"
#include "analysis/error_statistics.hpp"
#include "shading/render/renderer.hpp"

namespace specshade {

struct ErrorSplit {
  std::string name;       // "spectral vs rgb", ...
  std::string reference;  // which render is the reference
  std::string test;
  std::vector<double> delta_E00;  // per pixel
  ErrorStatistics statistics;     // over the covered pixels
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
