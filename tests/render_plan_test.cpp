// The render plan: what a scene needs, so that what it does not need is skipped.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "paper_scenes.hpp"
#include "shading/render/render_plan.hpp"
#include "shading/render/renderer.hpp"
#include "shading/scene/scene_json.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {
namespace {

using test_support::paper_scene;
TEST(RenderPlan, SkipsLightsOfWeightZeroAndBehindEveryVisiblePoint) {
  Scene scene = paper_scene("paper_colours_under_A.json", 128, 80);
  scene.lights.push_back({Eigen::Vector3d(0, 0, -1), "D65", illuminant("D65"), 1.0});  // from behind
  scene.lights.push_back({Eigen::Vector3d(1, 0, 1), "F11", illuminant("F11"), 0.0});   // weight 0
  const RenderPlan plan = plan_render(scene);
  for (const ObjectPlan& o : plan.objects) {
    EXPECT_EQ(o.active_lights, std::vector<std::size_t>{0});
    ASSERT_EQ(o.skipped_lights.size(), 2u);
    EXPECT_NE(o.skipped_lights[0].find("N·L <= 0"), std::string::npos);
    EXPECT_NE(o.skipped_lights[1].find("weight"), std::string::npos);
  }
  // Skipping changes nothing: the lights contribute exactly 0.
  Scene without = scene;
  without.lights.resize(1);
  const Render a = render(scene, {SpectralPath{}}), b = render(without, {SpectralPath{}});
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) EXPECT_TRUE((a.cie_rgb.at(x, y) == b.cie_rgb.at(x, y)).all());
  const std::string text = explain_plan(scene, plan, ExactPath{});
  EXPECT_NE(text.find("skipped light 1: behind every visible point"), std::string::npos) << text;
  EXPECT_NE(text.find("skipped light 2: weight a_e = 0"), std::string::npos) << text;
}

TEST(RenderPlan, CoverageChainsFiltersAndHighlights) {
  const Scene scene = paper_scene("paper_translucency_under_F11.json", 128, 80);
  const RenderPlan plan = plan_render(scene);
  EXPECT_EQ(plan.pixels, 128u * 80u);
  EXPECT_EQ(plan.covered_pixels, plan.pixels);  // the wall fills the frame
  ASSERT_EQ(plan.objects.size(), 4u);
  EXPECT_TRUE(plan.objects[1].filter);
  EXPECT_EQ(plan.filter_bit[1], 0);
  EXPECT_EQ(plan.filter_bit[0], -1);
  EXPECT_FALSE(plan.objects[3].highlight);  // the wall has W = 0
  // The wall is seen directly and through the filter; the background never.
  EXPECT_EQ(plan.objects[3].filter_masks.size(), 2u);
  EXPECT_TRUE(plan.background_masks.empty());
  EXPECT_FALSE(plan.rgb_path_exact);
  EXPECT_GE(plan.chains.size(), 4u);

  Scene empty = scene;
  empty.objects.clear();
  const RenderPlan none = plan_render(empty);
  EXPECT_EQ(none.covered_pixels, 0u);
  EXPECT_EQ(none.background_masks, std::vector<FilterMask>{0});
  EXPECT_TRUE(none.rgb_path_exact);
}

// The pass is spread over threads, each tallying its rows: the merged plan (and so what
// --explain prints) does not depend on their number.
TEST(RenderPlan, SameOnAnyNumberOfThreads) {
  for (const char* name : {"paper_translucency_under_F11.json", "paper_metals_under_D65_and_A.json"}) {
    Scene scene = paper_scene(name, 128, 80);
    scene.height = 37;  // rows not a multiple of the thread counts
    const RenderPlan one = plan_render(scene, 1);
    for (int threads : {2, 3, 7}) {
      const RenderPlan many = plan_render(scene, threads);
      EXPECT_EQ(many.covered_pixels, one.covered_pixels) << name << " on " << threads;
      EXPECT_EQ(many.chains, one.chains) << name << " on " << threads;
      EXPECT_EQ(many.background_masks, one.background_masks) << name << " on " << threads;
      EXPECT_EQ(many.products, one.products) << name << " on " << threads;
      ASSERT_EQ(many.objects.size(), one.objects.size());
      for (std::size_t i = 0; i < one.objects.size(); ++i) {
        EXPECT_EQ(many.objects[i].pixels, one.objects[i].pixels) << name << " object " << i;
        EXPECT_EQ(many.objects[i].active_lights, one.objects[i].active_lights) << name << " object " << i;
        EXPECT_EQ(many.objects[i].filter_masks, one.objects[i].filter_masks) << name << " object " << i;
      }
      EXPECT_EQ(explain_plan(scene, many, ExactPath{}), explain_plan(scene, one, ExactPath{}));
    }
  }
}

TEST(RenderPlan, InvisibleObjectsAreSkipped) {
  Scene scene = paper_scene("paper_colours_under_A.json", 128, 80);
  scene.objects[1].shape = Sphere{Eigen::Vector3d(100, 0, 0), 1.0};  // outside the frame
  const RenderPlan plan = plan_render(scene);
  EXPECT_FALSE(plan.objects[1].visible);
  EXPECT_TRUE(plan.objects[1].active_lights.empty());
  EXPECT_NE(explain_plan(scene, plan, RGBPath{}).find("not visible"), std::string::npos);
}

}  // namespace
}  // namespace specshade
