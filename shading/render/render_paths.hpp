#pragma once
// The renderer's evaluation paths as types (renderer.hpp): a RenderPath is one of
// SpectralPath, RGBPath and ExactPath, each with the options that only it reads, and the
// spectral path's sampling of S(λ) is in turn one of GridSampling, HeroSampling and
// BasisSampling.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <variant>

#include "shading/render/rgb_lights.hpp"
#include "shading/scene/scene.hpp"

namespace specshade {

class SpectralGrid;

// How the spectral path samples S(λ) (run time against error):
// - GridSampling: every pixel on one point rule — the scene's uniform wavelengths (brute
//   force), or `grid` (Gaussian quadrature, ASTM E2022 weights, another interval);
// - HeroSampling: Monte Carlo over the 1 nm grid, per pixel `samples` samples of one uniformly
//   drawn hero wavelength and three companions spaced N/4 bands apart (Wilkie et al. 2014;
//   pbrt-v4, Mitsuba 3) — unbiased for the 1 nm sum;
// - BasisSampling: every spectrum as `components` coefficients on an orthonormal basis from
//   the scene's own 1 nm products (Peercy 1993): products with a transmission are m × m
//   matrices, metals' F(λ, θ) I_e(λ) is projected per pixel.
struct GridSampling {
  std::shared_ptr<const SpectralGrid> grid{};  // null: the scene's wavelengths
};
struct HeroSampling {
  int samples = 4;         // M, at least 1
  std::uint64_t seed = 1;  // PCG32 seed, one stream per pixel
};
struct BasisSampling {
  int components = 8;  // m
};
using SpectralSampling = std::variant<GridSampling, HeroSampling, BasisSampling>;

// S(λ) per pixel from the models on spectra, integrated against r̄ḡb̄.
struct SpectralPath {
  SpectralSampling sampling = GridSampling{};
  bool keep_spectrum = false;  // also return S̄(λ) per pixel (grid sampling only)
};

// The paper's shortcut: the models on C_0 and C_s integrated once per object and light.
struct RGBPath {
  RGBLights lights = RGBLights::Actual;
};

// The 1 nm spectral answer from per-scene integrals (exact_terms.hpp).
struct ExactPath {
  double tolerance_delta_E00 = 1e-3;  // against the 1 nm spectral path
};

using RenderPath = std::variant<SpectralPath, RGBPath, ExactPath>;

// "spectral" / "rgb" / "exact": the path with its default options. Throws InvalidArgument.
RenderPath parse_evaluation_path(std::string_view name);
std::string to_string(const RenderPath& path);

// `--path auto`: RGB where it is provably exact for the scene (scene_approximations with
// every light's own spectrum is empty), the exact path otherwise; default options.
RenderPath automatic_path(const Scene& scene);

}  // namespace specshade
