#pragma once
// The metrics of a scene comparison (comparison.hpp) as JSON text: what `specshade compare
// --json` writes and the Python module's compare returns, one layout for both.
//
//   {"scene": NAME, "rgb_lights": "white",
//    "comparisons": {"spectral_vs_rgb": M, "light_assumption": M, "spectral_products": M},
//    "approximations": [{"name": ..., "description": ...}, ...]}
//
// M: the absolute difference's statistics over the covered pixels ("dE00": mean, median,
// p95, max; "pixels", "pixels_above_1", "share_above_1"), its "reference_white_XYZ" and
// "test_white_XYZ", "per_object" (the same statistics and "object" for each object), the
// "reference" and "test" renders, and "adapted": the same keys for the adapted difference.
// Numbers are printed with the shortest digits that read back as the same double.

#include <string>

#include "analysis/comparison.hpp"
#include "shading/scene/scene.hpp"

namespace specshade {

// scene_name: the "scene" entry (the file name as given, or a description).
std::string comparison_metrics_json(const SceneComparison& comparison, const Scene& scene, const std::string& scene_name);

}  // namespace specshade
