#pragma once
// Ray–shape intersections for the renderer's orthographic camera: rays along −z from
// (x, y, +∞). A sphere is hit once, on its front surface (the paper's models have one surface).

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "shading/scene/scene.hpp"

namespace specshade {

struct Hit {
  double z = -std::numeric_limits<double>::infinity();  // larger z is nearer the viewer
  Eigen::Vector3d normal{0, 0, 1};
  int object = -1;  // index into Scene::objects
};

// The hit of the ray through (x, y) with one shape, if any (a plane seen edge-on: none).
std::optional<Hit> intersect(const Shape& shape, double x, double y);

// Every hit along the ray through (x, y), nearest first (hits at equal depth in the order of
// Scene::objects). `hits` is cleared and reused.
void hits_along(const Scene& scene, double x, double y, std::vector<Hit>& hits);

// The scene point at the centre of pixel (x, y) (y up in the scene, down in the image).
Eigen::Vector2d pixel_centre(const Scene& scene, int x, int y);

}  // namespace specshade
