#pragma once
// Renders a Scene on one of three evaluation paths (PAPER.md §2, eq. (1) → eq. (2)):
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
#include <optional>
#include <vector>

#include "image/image.hpp"
#include "shading/render/render_paths.hpp"
#include "shading/scene/scene.hpp"

namespace specshade {

struct RenderOptions {
  RenderPath path = SpectralPath{};  // the path and the options only it reads
  int threads = 0;                   // 0: std::thread::hardware_concurrency()
};

struct Render {
  ImageRGB cie_rgb;                       // C̄ per pixel, linear CIE 1931 RGB
  std::vector<std::uint8_t> coverage;     // 1 where a ray hit an object, row-major
  std::vector<std::int32_t> front_object; // index into Scene::objects of the nearest hit; -1: none
  std::optional<SpectralImage> spectrum;  // S̄(λ), spectral path with keep_spectrum
  double setup_seconds = 0;   // planning, sampling spectra, integrating products, tables
  double pixel_seconds = 0;   // shading every pixel (wall time)
  double pixel_cpu_seconds = 0;  // the same, the CPU time of the shading threads summed
  std::size_t fresnel_tables = 0;  // exact path: tables built
  std::size_t fresnel_table_evaluations = 0;  // exact path: spectral Fresnel integrals made for them
  int largest_fresnel_table = 0;   // exact path: intervals of the largest table
  int largest_dense_fresnel_table = 0;  // exact path: intervals of the largest dense lookup table
};

// Throws InvalidArgument for a scene the renderer cannot evaluate (a light or ambient of zero
// luminance, a conductor Fresnel term without n, k) and for path options it cannot honour (a
// spectrum kept without grid sampling, fewer than 1 hero sample per pixel).
Render render(const Scene& scene, const RenderOptions& options);

}  // namespace specshade
