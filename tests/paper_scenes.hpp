#pragma once
// Test support: a scene of data/scenes/ (the paper's), rendered at width x height.

#include <filesystem>
#include <string>

#include "shading/scene/scene_json.hpp"

namespace specshade::test_support {

inline Scene paper_scene(const std::string& name, int width, int height) {
  Scene s = read_scene_file((std::filesystem::path(SPECSHADE_SOURCE_DIR) / "data" / "scenes" / name).string());
  s.width = width;
  s.height = height;
  return s;
}

}  // namespace specshade::test_support
