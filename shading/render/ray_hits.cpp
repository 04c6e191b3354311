#include "shading/render/ray_hits.hpp"

#include <algorithm>
#include <cmath>

namespace specshade {

std::optional<Hit> intersect(const Shape& shape, double x, double y) {
  if (const auto* sphere = std::get_if<Sphere>(&shape)) {
    const double dx = x - sphere->centre.x(), dy = y - sphere->centre.y();
    const double h2 = sphere->radius * sphere->radius - dx * dx - dy * dy;
    if (!(h2 >= 0.0)) return std::nullopt;
    Hit hit;
    hit.z = sphere->centre.z() + std::sqrt(h2);
    hit.normal = (Eigen::Vector3d(x, y, hit.z) - sphere->centre) / sphere->radius;
    return hit;
  }
  const auto& plane = std::get<Plane>(shape);
  const Eigen::Vector3d n = plane.normal.normalized();
  if (std::abs(n.z()) < 1e-12) return std::nullopt;  // seen edge-on
  Hit hit;
  // n · ((x, y, z) − point) = 0
  hit.z = plane.point.z() - (n.x() * (x - plane.point.x()) + n.y() * (y - plane.point.y())) / n.z();
  hit.normal = n;
  return hit;
}

void hits_along(const Scene& scene, double x, double y, std::vector<Hit>& hits) {
  hits.clear();
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (auto hit = intersect(scene.objects[i].shape, x, y)) {
      hit->object = static_cast<int>(i);
      // Inserted before the first farther hit: nearest first, equal depths in object order.
      const auto farther = std::find_if(hits.begin(), hits.end(), [&](const Hit& h) { return h.z < hit->z; });
      hits.insert(farther, *hit);
    }
}

Eigen::Vector2d pixel_centre(const Scene& scene, int x, int y) {
  const double pixel_size = scene.camera.view_width / scene.width;
  return {scene.camera.centre.x() + (x + 0.5 - 0.5 * scene.width) * pixel_size,
          scene.camera.centre.y() + (0.5 * scene.height - y - 0.5) * pixel_size};
}

}  // namespace specshade
