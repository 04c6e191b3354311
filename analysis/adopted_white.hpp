#pragma once
// The white an observer of a render is adapted to, as XYZ at Y = 1 on the render's scale
// (CIE 1931 RGB integrated on the scene's grid, E of value 1 at Y = 1):
//
// - "light": the perfect diffuser under the scene's main light (lights[0]) — what a viewer
//   adapted to the scene, or a camera white-balanced on it, takes as white;
// - an illuminant name (illuminants.hpp: "E", "D65", "A", ...): the perfect diffuser under it.
//
// The colorimetric display adapts this white to the display's (figure_sheets.hpp), so a
// neutral reflectance under the main light shows neutral with "light"; under "D65" a scene
// lit by illuminant A shows warm, as a daylight-balanced photograph would. The adapted ΔE00 of
// `compare` takes CIELAB of each render relative to the white of what it renders.

#include <Eigen/Core>
#include <string_view>

#include "shading/render/render_paths.hpp"
#include "shading/scene/scene.hpp"

namespace specshade {

// XYZ (Y = 1) of the perfect diffuser under `choice` ("light" or an illuminant name), the
// spectrum sampled and integrated on the scene's grid. Throws InvalidArgument for an unknown
// name (listing the valid forms) or a scene without lights.
Eigen::Vector3d adopted_white_XYZ(const Scene& scene, std::string_view choice);

// The white of what `path` renders: E for the RGB path under white lights (every light is E
// there), the main light's white otherwise (the spectral and exact paths, and the RGB path
// with the main or the actual lights).
Eigen::Vector3d render_white_XYZ(const Scene& scene, const RenderPath& path);

}  // namespace specshade
