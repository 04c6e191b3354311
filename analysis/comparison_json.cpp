#include "analysis/comparison_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "shading/render/rgb_lights.hpp"

namespace specshade {

namespace {

nlohmann::json statistics_json(const ErrorStatistics& st) {
  return {{"dE00", {{"mean", st.mean}, {"median", st.median}, {"p95", st.p95}, {"max", st.max}}},
          {"pixels", st.count},
          {"pixels_above_1", static_cast<std::size_t>(std::llround(st.share_above_1 * static_cast<double>(st.count)))},
          {"share_above_1", st.share_above_1}};
}

nlohmann::json white_json(const Eigen::Vector3d& XYZ) { return {XYZ.x(), XYZ.y(), XYZ.z()}; }

nlohmann::json measure_json(const ErrorMeasure& m, const Scene& scene) {
  nlohmann::json j = statistics_json(m.statistics);
  j["reference_white_XYZ"] = white_json(m.reference_white_XYZ);
  j["test_white_XYZ"] = white_json(m.test_white_XYZ);
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < m.per_object.size(); ++i) {
    nlohmann::json o = statistics_json(m.per_object[i]);
    o["object"] = scene.objects[i].name;
    objects.push_back(std::move(o));
  }
  j["per_object"] = std::move(objects);
  return j;
}

// The absolute difference's keys at the top; "adapted" holds the same for the adapted one.
nlohmann::json split_json(const ErrorSplit& s, const Scene& scene) {
  nlohmann::json j = measure_json(s.absolute, scene);
  j["reference"] = s.reference;
  j["test"] = s.test;
  j["adapted"] = measure_json(s.adapted, scene);
  return j;
}

}  // namespace

std::string comparison_metrics_json(const SceneComparison& c, const Scene& scene, const std::string& scene_name) {
  nlohmann::json approximations = nlohmann::json::array();
  for (const auto& a : c.approximations) approximations.push_back({{"name", a.name}, {"description", a.description}});
  const nlohmann::json j{{"scene", scene_name},
                         {"rgb_lights", to_string(c.assumption)},
                         {"comparisons",
                          {{"spectral_vs_rgb", split_json(c.total, scene)},
                           {"light_assumption", split_json(c.light_assumption, scene)},
                           {"spectral_products", split_json(c.spectral_products, scene)}}},
                         {"approximations", approximations}};
  return j.dump(2) + "\n";
}

}  // namespace specshade
