# specshade::shading — the paper's reflection and transmission models (models/), scenes and
# their JSON files (scene/), and the renderer with its spectral, RGB and exact paths (render/).
find_package(nlohmann_json 3 CONFIG REQUIRED)

specshade_add_library(shading
  PUBLIC specshade::image
  PRIVATE nlohmann_json::nlohmann_json
  PRIVATE_HEADERS render/evaluation_paths.hpp render/exact_terms.hpp render/fresnel_integral_table.hpp
                  render/hero_band_sampler.hpp render/linear_basis_scene.hpp render/parallel_rows.hpp
                  render/prepared_scene.hpp render/ray_hits.hpp render/shade.hpp
                  scene/json_locations.hpp scene/scene_limits.hpp)
