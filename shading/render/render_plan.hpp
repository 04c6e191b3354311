#pragma once
// Planning a render before any spectrum is touched, so that what the scene does not need is
// skipped: one pass of the camera rays finds which objects are seen, in which order along the
// rays (chains ending at the first opaque object or the background), which lights reach the
// visible points of each object, which filter transmissions lie in front of each object, and
// which pixels show nothing but the background. The renderer evaluates only the active lights
// of each object; the exact path integrates only the products the chains use.
// `specshade render --explain` prints the plan (explain_plan).

#include <cstdint>
#include <string>
#include <vector>

#include "shading/render/render_paths.hpp"
#include "shading/scene/scene.hpp"

namespace specshade {

// A set of filtering translucent objects in front of a point, one bit per filter (bit
// RenderPlan::filter_bit[object]); the light from the point is multiplied by their
// transmissions (PAPER.md §5).
using FilterMask = std::uint64_t;
inline constexpr int kMaxFilterObjects = 64;

struct ObjectPlan {
  bool visible = false;                 // seen in at least one pixel (directly or through translucency)
  std::size_t pixels = 0;               // pixels where it is hit along a visible chain
  std::vector<std::size_t> active_lights;   // lights with a_e != 0 lit (N·L > 0) somewhere visible
  std::vector<std::string> skipped_lights;  // why the others were left out
  std::vector<FilterMask> filter_masks;     // the sets of filters it is seen through
  bool highlight = true;                     // W (or w) != 0
  bool filter = false;                       // a filtering translucent object
};

struct RenderPlan {
  std::size_t pixels = 0;
  std::size_t covered_pixels = 0;  // pixels where a ray hits an object
  std::vector<std::vector<int>> chains;   // distinct visible chains of object indices, nearest first
  std::vector<ObjectPlan> objects;        // per Scene::objects
  std::vector<int> filter_bit;            // per object: its bit in a FilterMask, or -1
  std::vector<FilterMask> background_masks;  // filter sets the background is seen through
  std::vector<std::string> products;      // the λ-products the exact path integrates, described
  std::vector<std::string> datasets;      // spectra the scene uses (lights, materials, n, k)
  bool rgb_path_exact = false;            // scene_approximations(scene, Actual) is empty
};

// One pass over the pixel centres (no shading), rows spread over `threads` threads (0: one
// per hardware thread); the plan is the same for any number. Throws InvalidArgument for an
// invalid image size or more than kMaxFilterObjects filtering objects.
RenderPlan plan_render(const Scene& scene, int threads = 0);

// The plan as text for `--explain`: what is evaluated and what was skipped, and why.
std::string explain_plan(const Scene& scene, const RenderPlan& plan, const RenderPath& path);

}  // namespace specshade
