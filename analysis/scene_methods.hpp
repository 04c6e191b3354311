#pragma once
// Run time against error of the evaluation paths and spectral sampling methods on a scene
// against the brute force at 1 nm (the spectral path on 1 nm over the scene's
// range). Each method renders the whole image; its time per pixel is the median over rounds
// of the shading time / pixels (the set-up apart), with the renderer's threads, the methods
// measured interleaved (round r measures each in turn: the fastest of the renders of at least
// SceneMethodSettings::min_round_seconds) and the spread over the rounds kept beside the
// median (MethodRow::ns_min, ns_max); ΔE00 over the covered pixels (CIELAB relative to the
// display white E, as `specshade compare`).
//
// Methods: RGB shortcut with white lights (the paper's assumption) and with every light's own
// spectrum; brute force 1, 5, 10, 20 nm; ASTM E2022 weights of illuminant E at 10 and 20 nm
// (E308's interpolation of the sampled product); Gaussian quadrature with k wavelengths for
// the weight |ȳ| (Meyer 1988; r̄ḡb̄ have negative lobes, see wavelength_rule.hpp); hero
// wavelength with M samples of 4 (Wilkie et al. 2014); Peercy's linear basis of m
// components; the exact path.

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/colorchecker_methods.hpp"
#include "analysis/paper_figures.hpp"
#include "analysis/timing_spread.hpp"
#include "shading/scene/scene.hpp"

namespace specshade {

struct SceneMethodSettings {
  int width = 0;   // the scene is rendered at this size (its camera kept); 0: its own
  int height = 0;
  std::size_t timing_runs = 5;  // median of this many rounds per method (>= 1)
  // A method's measurement in a round: renders repeated until this much wall time has passed
  // (at least one render), the fastest shading and set-up times kept.
  double min_round_seconds = 0.05;
  double exact_tolerance = 1e-3;
  std::uint64_t hero_seed = 2014;
  int threads = 0;  // 0: all cores
};

// Every method on the scene, rows in the order above. Throws what render() throws.
std::vector<MethodRow> evaluate_scene_methods(const Scene& scene, const SceneMethodSettings& settings = {});

// The exact path against the RGB shortcut on a paper figure (all its tiles rendered): shading
// times per pixel, their ratio, the set-up apart, and each path's max ΔE00 against 1 nm brute
// force.
struct FigurePathRow {
  std::string figure;
  std::size_t pixels = 0;
  double rgb_ns_per_pixel = 0, exact_ns_per_pixel = 0, brute_force_1nm_ns_per_pixel = 0;  // shading
  double rgb_setup_ms = 0, exact_setup_ms = 0;  // summed over the tiles (medians)
  double exact_over_rgb = 0;             // of the median shading times per pixel
  TimingSpread exact_over_rgb_per_round;  // the ratio within each round (measured back to back)
  TimingSpread exact_over_rgb_cpu_per_round;  // the same of the shading threads' CPU time
  double rgb_delta_E00_max = 0, exact_delta_E00_max = 0;
};
FigurePathRow evaluate_figure_paths(const PaperFigure& figure, const SceneMethodSettings& settings = {});

// How the cost of a path grows with work. The scene: gold and copper spheres, eq. (12) with
// eq. (14) lobes (d = 0.1, m = 0.1 and 0.4) and the exact conductor Fresnel term, under
// `lights` directional lights of different spectra (D65, A, F11, LED-B1, F2, D50, LED-V1,
// FL3.1 in turn; the main light of weight 1, the others 0.5, around the viewer), at
// width × height. Throws InvalidArgument for 0 or more than 8 lights.
Scene conductor_scene(std::size_t lights, int width, int height);

struct ScalingRow {
  std::string path;  // "rgb (actual lights)", "exact", "spectral 5 nm"
  std::size_t lights = 0;
  int width = 0, height = 0;
  int threads = 1;
  TimingSpread ns_per_pixel;  // shading wall time, over settings.timing_runs rounds, the three paths interleaved
  TimingSpread cpu_ns_per_pixel;  // shading CPU time (of all shading threads)
  TimingSpread setup_ns;      // set-up of each render, apart
  // Shading time exact ÷ rgb within each round, of the wall and of the CPU time (the same in
  // the three rows of a scene).
  TimingSpread exact_over_rgb, cpu_exact_over_rgb;
};

// The three paths on conductor_scene: with 1, 2, 4 and 8 lights at width × height on one
// thread and on settings.threads (0: all cores) (light_rows), and with 2 lights at a quarter,
// half, the same and twice the width and height on all threads (size_rows).
struct Scaling {
  std::vector<ScalingRow> light_rows;
  std::vector<ScalingRow> size_rows;
};
Scaling evaluate_scaling(const SceneMethodSettings& settings, int width, int height);

}  // namespace specshade
