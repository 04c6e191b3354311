#pragma once
// Renders a Scene on one of three evaluation paths (PAPER.md §2, eq. (1) → (2)):
// - Spectral: S(λ) per pixel from the models on spectra (Fresnel per wavelength for metals),
//   then integrated against r̄ḡb̄ — the brute force, on the scene's wavelength grid;
// - RGB: the paper's shortcut — C_0 and C_s integrated once per object and light, the
//   models evaluated on those RGB colours (metals with F(λ, θ) ≈ F(λ, 0), or Schlick on RGB);
// - Exact: the spectral answer at 1 nm without a spectrum per pixel — every product of
//   spectra the scene uses integrated once, Fresnel integrals tabulated over cos θ to a ΔE00
//   tolerance (exact_terms.hpp).
// All paths call the same model code (phong.hpp, translucency.hpp, metal.hpp), and all start
// from a plan (render_plan.hpp): lights that reach no visible point of an object are not
// evaluated for it, pixels that show only the background are not shaded.
//
// Values are the normalised colours C̄ of eq. (4) in the CIE 1931 RGB system: every light
// spectrum is scaled to luminance Y = 1 before its weight a_e, and the display white C̄_max
// is the equal-energy spectrum at Y = 1 (its CIE RGB is (1, 1, 1) to the 5-decimal rounding
// of the r̄ḡb̄ table).
//
// Camera: orthographic along −z, so V = (0, 0, 1) everywhere. A translucent object shows what
// the same ray hits next behind it (another object or the background); its own back surface
// is not seen (the paper's model has one surface). The background is its material lit
// frontally by the main light: S = C_bg(λ) I_main(λ).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.hpp"
#include "shading/scene/scene.hpp"

namespace specshade {

enum class EvaluationPath { Spectral, RGBShortcut, Exact };

// Which light spectra the RGB path integrates C_0 and C_s with (the spectral path always uses
// every light's own spectrum):
// - Actual: each light's own spectrum — eq. (2) is then exact for one-light models;
// - Main: every light and the ambient take the main light's spectrum (I_e = a_e I_w,
//   I_a = d I_w with I_w the main light: the paper's assumptions 1 and 2);
// - White: every light is white, the equal-energy E (the paper's white-light assumption:
//   C_s white, C_0 the object's colour under E).
enum class RGBLights { Actual, Main, White };
RGBLights parse_rgb_lights(std::string_view name);  // "actual", "main", "white"
std::string to_string(RGBLights lights);

// "spectral" / "rgb" / "exact". Throws InvalidArgument.
EvaluationPath parse_evaluation_path(std::string_view name);
std::string to_string(EvaluationPath path);

// `--path auto`: RGB where it is provably exact for the scene (scene_approximations with
// every light's own spectrum is empty), the exact path otherwise.
EvaluationPath automatic_path(const Scene& scene);

class SpectralGrid;

// How the spectral path samples S(λ) (issue 5: run time against error):
// - Grid: every pixel on one point rule — the scene's uniform wavelengths (brute force), or
//   RenderOptions::grid (Gaussian quadrature, ASTM E2022 weights, another interval);
// - HeroWavelength: Monte Carlo over the 1 nm grid, per pixel M samples of one uniformly drawn
//   hero wavelength and three companions spaced N/4 bands apart (Wilkie et al. 2014; pbrt-v4,
//   Mitsuba 3) — unbiased for the 1 nm sum;
// - LinearBasis: every spectrum as m coefficients on an orthonormal basis from the scene's
//   own 1 nm products (Peercy 1993): products with a transmission are m × m matrices,
//   metals' F(λ, θ) I_e(λ) is projected per pixel.
enum class SpectralSampling { Grid, HeroWavelength, LinearBasis };

struct RenderOptions {
  EvaluationPath path = EvaluationPath::Spectral;
  RGBLights rgb_lights = RGBLights::Actual;  // RGB path only
  bool keep_spectrum = false;  // spectral path: also return S̄(λ) per pixel
  int threads = 0;             // 0: std::thread::hardware_concurrency()
  double delta_E00_tolerance = 1e-3;  // exact path: against the 1 nm spectral path
  // Spectral path only:
  SpectralSampling sampling = SpectralSampling::Grid;
  std::shared_ptr<const SpectralGrid> grid{};  // Grid: this rule instead of scene.wavelengths
  int hero_samples = 4;                      // HeroWavelength: M
  std::uint64_t seed = 1;                    // HeroWavelength: PCG32 seed, one stream per pixel
  int basis_components = 8;                  // LinearBasis: m
};

struct Render {
  ImageRGB cie_rgb;                       // C̄ per pixel, linear CIE 1931 RGB
  std::vector<std::uint8_t> coverage;     // 1 where a ray hit an object, row-major
  std::optional<SpectralImage> spectrum;  // S̄(λ), spectral path with keep_spectrum
  double setup_seconds = 0;   // planning, sampling spectra, integrating products, tables
  double pixel_seconds = 0;   // shading every pixel
  std::size_t fresnel_tables = 0;  // exact path: tables built
};

// Throws InvalidArgument for a scene the renderer cannot evaluate (a light or ambient of zero
// luminance, a conductor Fresnel term without n, k).
Render render(const Scene& scene, const RenderOptions& options);

}  // namespace specshade
