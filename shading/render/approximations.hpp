#pragma once
// Which of the paper's approximations a scene exercises when it is rendered on the RGB path,
// so that a comparison can say where its error comes from (PAPER.md §2, §4, §5).

#include <string>
#include <vector>

#include "shading/render/rgb_lights.hpp"
#include "shading/scene/scene.hpp"

namespace specshade {

struct Approximation {
  std::string name;         // "white-light", "secondary-light spectra", "ambient", "fresnel", "filter"
  std::string description;  // what is assumed, for which object or light
};

// The approximations the RGB path makes for this scene under the light assumption. An empty
// list means the RGB path is exact for the scene (eq. (1) → eq. (2) holds: every λ-dependent
// factor is one light spectrum times one material spectrum).
std::vector<Approximation> scene_approximations(const Scene& scene, RGBLights rgb_lights);

}  // namespace specshade
