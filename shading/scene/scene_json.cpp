#include "shading/scene/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "image/image.hpp"
#include "shading/models/metal_ior.hpp"
#include "shading/scene/json_locations.hpp"
#include "shading/scene/scene_limits.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/reflectance_range.hpp"
#include "spectral/sample_sets.hpp"
#include "spectral/upsampling/upsampling.hpp"
#include "spectral/spectral_grid.hpp"
#include "spectral/io/spectral_file.hpp"
#include "spectral/io/text_input.hpp"

namespace specshade {

namespace {

using Json = nlohmann::json;

constexpr int kMinLevels = 2, kMaxLevels = 65536;
constexpr double kMaxExponent = 1e6;

using json_locations::is_json_space;
using json_locations::JsonPath;
using json_locations::LineTable;
using json_locations::where;

// A value as the messages quote it: scalars as written, short arrays and objects too.
std::string found(const Json& j) {
  constexpr std::size_t kShort = 60;
  if (j.is_string()) {
    std::string s = j.dump();
    return s.size() <= kShort ? s : s.substr(0, kShort - 4) + "...\"";
  }
  if (j.is_array() || j.is_object()) {
    const std::string s = j.dump();
    if (s.size() <= kShort) return s;
    return j.is_array() ? "an array of " + std::to_string(j.size()) + " elements" : "an object";
  }
  return j.dump();
}

std::string joined(const std::vector<std::string>& names, std::size_t at_most = std::numeric_limits<std::size_t>::max()) {
  std::string all;
  for (std::size_t i = 0; i < names.size() && i < at_most; ++i) all += (i == 0 ? "" : ", ") + names[i];
  if (names.size() > at_most) all += ", ...";
  return all;
}

// A number's admissible range and how messages state it.
struct NumberRule {
  double min = -std::numeric_limits<double>::infinity();
  bool min_open = false;
  double max = std::numeric_limits<double>::infinity();
  bool max_open = false;
  const char* expected = "a number";
  const char* expected_above = nullptr;  // the message above max, if not `expected`
};

constexpr NumberRule kAnyNumber{};
constexpr NumberRule kUnitInterval{0.0, false, 1.0, false, "a number in [0, 1]"};
constexpr NumberRule kNonNegative{0.0, false, std::numeric_limits<double>::infinity(), false, "a number >= 0"};
constexpr NumberRule kPositive{0.0, true, std::numeric_limits<double>::infinity(), false, "a number > 0"};
constexpr NumberRule kExponent{0.0, false, kMaxExponent, false, "a number >= 0", "a number <= 1e6"};

struct NamedSpectrum {
  std::string name;
  SpectralDistribution spectrum;
};

// ---------------------------------------------------------------------------------------
// The reader: one value of the format at a time, each checked where it is read.

class SceneReader {
 public:
  SceneReader(const Json& root, const LineTable& lines, const std::string& source, const std::string& base_directory)
      : root_(root), lines_(lines), source_(source), base_directory_(base_directory) {}

  Scene read() {
    const Node root{root_, {}};
    if (!root_.is_object()) fail(root, "expected a JSON object at the top level, found " + found(root_));
    expect_keys(root, {"wavelengths", "image", "camera", "lights", "ambient", "background", "objects"});
    // The wavelengths first: constant spectra are sampled on them.
    if (const auto w = member(root, "wavelengths")) read_wavelengths(*w);
    if (const auto image = member(root, "image")) read_image(*image);
    if (const auto camera = member(root, "camera")) read_camera(*camera);
    read_lights(required(root, "lights"));
    if (const auto ambient = member(root, "ambient")) read_ambient(*ambient);
    if (const auto background = member(root, "background"))
      scene_.background = read_material(*background).reflectance;
    else
      scene_.background = SpectralDistribution::constant(0.0, scene_.wavelengths, "constant 0");
    read_objects(required(root, "objects"));
    return std::move(scene_);
  }

 private:
  struct Node {
    const Json& json;
    JsonPath path;
  };

  // --- errors -----------------------------------------------------------------------------

  [[noreturn]] void fail(const Node& at, const std::string& message) const {
    throw ParseError(source_, lines_.value_line(at.path), at.path.is_root() ? message : at.path.display + ": " + message);
  }
  [[noreturn]] void fail_expected(const Node& at, const std::string& expected) const {
    fail(at, "expected " + expected + ", found " + found(at.json));
  }
  // A warning located as the errors are: "FILE:LINE: PATH: message".
  void warn(const Node& at, const std::string& message) {
    std::string text = source_;
    if (const std::size_t line = lines_.value_line(at.path); line != 0) text.append(":").append(std::to_string(line));
    text.append(": ");
    if (!at.path.is_root()) text.append(at.path.display).append(": ");
    scene_.warnings.push_back(text.append(message));
  }

  // --- objects and their keys ---------------------------------------------------------------

  // at must be an object whose keys are all in allowed; the first unknown key (in the text)
  // is reported on its own line. kind qualifies the object in the message (a model's type).
  void expect_keys(const Node& at, std::initializer_list<const char*> allowed, const std::string& kind = {}) const {
    if (!at.json.is_object()) fail_expected(at, "an object");
    std::optional<std::pair<std::size_t, std::string>> first_unknown;
    for (const auto& item : at.json.items()) {
      const std::string& key = item.key();
      if (std::any_of(allowed.begin(), allowed.end(), [&key](const char* a) { return key == a; })) continue;
      const std::size_t line = lines_.key_line(at.path.key(key));
      if (!first_unknown || line < first_unknown->first) first_unknown = {line, key};
    }
    if (!first_unknown) return;
    std::vector<std::string> names(allowed.begin(), allowed.end());
    throw ParseError(source_, first_unknown->first,
                     "unknown key \"" + first_unknown->second + "\" " + where(at.path) + kind +
                         " (expected one of: " + joined(names) + ")");
  }

  static std::optional<Node> member(const Node& object, std::string_view key) {
    const auto it = object.json.find(key);
    if (it == object.json.end()) return std::nullopt;
    return Node{*it, object.path.key(key)};
  }

  Node required(const Node& object, std::string_view key) const {
    if (auto m = member(object, key)) return *m;
    throw ParseError(source_, lines_.value_line(object.path),
                     "missing required key \"" + std::string(key) + "\" " + where(object.path));
  }

  // Exactly one of keys present: its name and node.
  std::pair<std::string, Node> one_of(const Node& object, std::initializer_list<const char*> keys,
                                      const std::string& expected) const {
    std::optional<std::pair<std::string, Node>> chosen;
    for (const char* key : keys) {
      auto m = member(object, key);
      if (!m) continue;
      if (chosen)
        fail(object, "expected only one of " + expected + ", found both \"" + chosen->first + "\" and \"" + key + "\"");
      chosen.emplace(key, *m);
    }
    if (!chosen) fail(object, "expected one of " + expected);
    return *chosen;
  }

  // --- scalars and vectors ----------------------------------------------------------------

  double number(const Node& at, const NumberRule& rule) const {
    if (!at.json.is_number()) fail_expected(at, rule.expected);
    const double v = at.json.get<double>();
    if (!std::isfinite(v) || v < rule.min || (rule.min_open && v == rule.min)) fail_expected(at, rule.expected);
    if (v > rule.max || (rule.max_open && v == rule.max))
      fail_expected(at, rule.expected_above ? rule.expected_above : rule.expected);
    return v;
  }

  int integer(const Node& at, int min, int max) const {
    const std::string expected = "an integer in " + std::to_string(min) + ".." + std::to_string(max);
    if (!at.json.is_number()) fail_expected(at, expected);
    const double v = at.json.get<double>();
    if (!(v >= min && v <= max) || v != std::floor(v)) fail_expected(at, expected);
    return static_cast<int>(v);
  }

  bool boolean(const Node& at) const {
    if (!at.json.is_boolean()) fail_expected(at, "true or false");
    return at.json.get<bool>();
  }

  std::string string(const Node& at, const std::string& expected) const {
    if (!at.json.is_string() || at.json.get_ref<const std::string&>().empty()) fail_expected(at, expected);
    return at.json.get<std::string>();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vector(const Node& at) const {
    const std::string expected = "an array of " + std::to_string(N) + " numbers";
    if (!at.json.is_array() || at.json.size() != static_cast<std::size_t>(N)) fail_expected(at, expected);
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) {
      const auto index = static_cast<std::size_t>(i);
      v[i] = number(Node{at.json[index], at.path.index(index)}, kAnyNumber);
    }
    return v;
  }

  // A direction or normal: non-zero, returned at unit length (scaled first, so that neither
  // tiny nor huge components underflow or overflow the norm).
  Eigen::Vector3d unit_vector(const Node& at) const {
    Eigen::Vector3d v = vector<3>(at);
    const double largest = v.cwiseAbs().maxCoeff();
    if (!(largest > 0.0)) fail_expected(at, "a non-zero vector");
    v /= largest;
    return v.normalized();
  }

  // {"rgb": [r, g, b], "space": "srgb", "upsampling": "jakob2019"}: linear RGB in [0, 1]
  // in the space, upsampled to a reflectance (spectral/upsampling/upsampling.hpp).
  Material read_rgb_material(const Node& at, const Node& value) const {
    const std::string expected = "an array of 3 numbers in [0, 1] (linear RGB)";
    if (!value.json.is_array() || value.json.size() != 3) fail_expected(value, expected);
    Eigen::Vector3d rgb;
    for (std::size_t i = 0; i < 3; ++i) rgb[static_cast<Eigen::Index>(i)] = number(Node{value.json[i], value.path.index(i)}, kUnitInterval);
    std::string space = "srgb";
    if (const auto v = member(at, "space")) space = string(*v, "an RGB space name (srgb, rec2020, acescg, display-p3)");
    UpsamplingMethod method = UpsamplingMethod::Jakob2019;
    if (const auto v = member(at, "upsampling")) {
      try {
        method = parse_upsampling_method(string(*v, "an upsampling method (" + upsampling_method_names() + ")"));
      } catch (const InvalidArgument& e) {
        fail(*v, e.what());
      }
    }
    Material material;
    try {
      material.reflectance = rgb_to_spectrum(rgb, space, method);
    } catch (const InvalidArgument& e) {
      fail(at, e.what());
    }
    material.description = "rgb " + value.json.dump() + " in " + space + " by " + to_string(method);
    material.reflectance.set_name(material.description);
    return material;
  }

  // --- files ------------------------------------------------------------------------------

  std::string resolve(const std::string& name) const {
    std::filesystem::path p(name);
    if (p.is_relative() && !base_directory_.empty()) p = std::filesystem::path(base_directory_) / p;
    return p.lexically_normal().string();
  }

  // The spectral file named at `at`, resolved against the scene's folder.
  std::pair<std::string, SpectralTable> read_table(const Node& at) {
    const std::string path = resolve(string(at, "a file name"));
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) fail(at, "no such file: " + path);
    if (!std::filesystem::is_regular_file(path, ec)) fail(at, "not a regular file: " + path);
    try {
      SpectralTable table = read_spectral_file(path);
      for (const std::string& warning : table.warnings) warn(at, warning);
      return {path, std::move(table)};
    } catch (const Error& e) {
      fail(at, e.what());
    }
  }

  // The column named by `column` (optional when the table has one) of table, read for owner.
  std::pair<std::string, SpectralDistribution> pick_column(const Node& owner, const std::optional<Node>& column,
                                                           const MultiSpectralDistributions& table) const {
    if (column) {
      const std::string label = string(*column, "a column name");
      try {
        return {label, table.channel(label)};
      } catch (const InvalidArgument& e) {
        fail(*column, e.what());
      }
    }
    if (table.channel_count() != 1)
      fail(owner, "the table has " + std::to_string(table.channel_count()) + " columns (" + joined(table.labels(), 30) +
                      "); choose one with \"column\"");
    return {table.labels().front(), table.channel(0)};
  }

  void no_column_with(const std::optional<Node>& column, const std::string& key) const {
    if (column) fail(*column, "\"column\" goes with \"file\" or \"dataset\", not with \"" + key + "\"");
  }

  // --- the sections -----------------------------------------------------------------------

  void read_wavelengths(const Node& at) {
    expect_keys(at, {"start_nm", "end_nm", "interval_nm"});
    SpectralShape shape = scene_.wavelengths;
    if (const auto v = member(at, "start_nm")) shape.start_nm = number(*v, kPositive);
    if (const auto v = member(at, "end_nm")) shape.end_nm = number(*v, kPositive);
    if (const auto v = member(at, "interval_nm")) shape.interval_nm = number(*v, kPositive);
    try {
      shape.validate();
    } catch (const InvalidArgument& e) {
      fail(at, e.what());
    }
    const double bands = std::floor((shape.end_nm - shape.start_nm) / shape.interval_nm + 0.5) + 1.0;
    if (bands > static_cast<double>(kMaxBands))
      fail(at, "the grid " + shape.to_string() + " has " + (std::ostringstream() << bands).str() + " bands; at most " +
                   std::to_string(kMaxBands) + " are allowed");
    scene_.wavelengths = shape;
  }

  void read_image(const Node& at) {
    expect_keys(at, {"width", "height", "levels"});
    if (const auto v = member(at, "width")) scene_.width = integer(*v, 1, kMaxImageSide);
    if (const auto v = member(at, "height")) scene_.height = integer(*v, 1, kMaxImageSide);
    if (const auto v = member(at, "levels")) scene_.levels = integer(*v, kMinLevels, kMaxLevels);
    const long long pixels = static_cast<long long>(scene_.width) * scene_.height;
    if (pixels > static_cast<long long>(kMaxScenePixels))
      fail(at, "width * height = " + std::to_string(pixels) + " pixels; at most 2^26 = " +
                   std::to_string(kMaxScenePixels) + " are allowed");
  }

  void read_camera(const Node& at) {
    expect_keys(at, {"centre", "view_width"});
    if (const auto v = member(at, "centre")) scene_.camera.centre = vector<2>(*v);
    if (const auto v = member(at, "view_width")) scene_.camera.view_width = number(*v, kPositive);
  }

  // <spectrum>: an illuminant name, {"file": ..., "column": ...} or {"constant": ...}.
  NamedSpectrum read_spectrum(const Node& at) {
    if (at.json.is_string()) {
      const std::string name = string(at, "an illuminant name");
      try {
        return {name, illuminant(name)};
      } catch (const InvalidArgument& e) {
        fail(at, e.what());
      }
    }
    if (!at.json.is_object())
      fail_expected(at, "an illuminant name, {\"file\": ...} or {\"constant\": ...}");
    expect_keys(at, {"file", "column", "constant"});
    const auto column = member(at, "column");
    const auto [key, value] = one_of(at, {"file", "constant"}, "\"file\" or \"constant\"");
    if (key == "constant") {
      no_column_with(column, key);
      const double v = number(value, kNonNegative);
      const std::string name = "constant " + value.json.dump();
      return {name, SpectralDistribution::constant(v, scene_.wavelengths, name)};
    }
    const auto [path, table] = read_table(value);
    auto [label, spectrum] = pick_column(at, column, table.distributions);
    return {"file " + path + ":" + label, std::move(spectrum)};
  }

  void read_lights(const Node& at) {
    if (!at.json.is_array()) fail_expected(at, "an array of lights");
    if (at.json.empty()) fail(at, "expected at least one light, found []");
    for (std::size_t i = 0; i < at.json.size(); ++i) {
      const Node node{at.json[i], at.path.index(i)};
      expect_keys(node, {"direction", "spectrum", "weight"});
      Light light;
      light.direction = light.direction.normalized();
      if (const auto v = member(node, "direction")) light.direction = unit_vector(*v);
      NamedSpectrum spectrum;
      if (const auto v = member(node, "spectrum"))
        spectrum = read_spectrum(*v);
      else
        spectrum = {"D65", illuminant("D65")};  // the default light (SCENES.md)
      light.spectrum_name = std::move(spectrum.name);
      light.spectrum = std::move(spectrum.spectrum);
      if (const auto v = member(node, "weight")) light.weight = number(*v, kNonNegative);
      scene_.lights.push_back(std::move(light));
    }
  }

  // I_a of eq. (9); without a spectrum the renderer takes the main light's.
  void read_ambient(const Node& at) {
    expect_keys(at, {"spectrum", "scale"});
    if (const auto v = member(at, "spectrum")) {
      auto spectrum = read_spectrum(*v);
      scene_.ambient_name = std::move(spectrum.name);
      scene_.ambient = std::move(spectrum.spectrum);
    }
    if (const auto v = member(at, "scale")) scene_.ambient_scale = number(*v, kNonNegative);
  }

  // <material>: {"dataset": ...}, {"file": ...} (each with an optional "column"),
  // {"constant": ...}, {"metal": ...} or {"rgb": [r, g, b]} (with optional "space" and
  // "upsampling").
  Material read_material(const Node& at) {
    if (!at.json.is_object())
      fail_expected(at, "a material ({\"dataset\": ...}, {\"file\": ...}, {\"constant\": ...}, {\"metal\": ...} or "
                        "{\"rgb\": [r, g, b]})");
    expect_keys(at, {"dataset", "file", "column", "constant", "metal", "rgb", "space", "upsampling"});
    const auto column = member(at, "column");
    const auto [key, value] = one_of(at, {"dataset", "file", "constant", "metal", "rgb"},
                                     "\"dataset\", \"file\", \"constant\", \"metal\" or \"rgb\"");
    for (const char* rgb_only : {"space", "upsampling"})
      if (key != "rgb")
        if (const auto v = member(at, rgb_only)) fail(*v, std::string("\"") + rgb_only + "\" applies to an \"rgb\" material only");
    Material material;
    if (key == "rgb") {
      no_column_with(column, key);
      return read_rgb_material(at, value);
    }
    if (key == "dataset") {
      const std::string name = string(value, "a dataset name");
      const std::optional<std::string> set_path = builtin_sample_set_path(name);
      const SpectralTable* table = nullptr;
      try {
        table = &dataset(set_path ? *set_path : name);
      } catch (const InvalidArgument& e) {
        fail(value, "unknown dataset \"" + name + "\": not a built-in sample set (" +
                        joined(builtin_sample_set_names()) + ") and " + e.what());
      }
      auto [label, reflectance] = pick_column(at, column, table->distributions);
      material.description = "dataset " + name + ":" + label;
      material.reflectance = std::move(reflectance);
    } else if (key == "file") {
      const auto [path, table] = read_table(value);
      auto [label, reflectance] = pick_column(at, column, table.distributions);
      material.description = "file " + path + ":" + label;
      material.reflectance = std::move(reflectance);
    } else if (key == "constant") {
      no_column_with(column, key);
      const double v = number(value, kUnitInterval);
      material.description = "constant " + value.json.dump();
      material.reflectance = SpectralDistribution::constant(v, scene_.wavelengths, material.description);
    } else {
      no_column_with(column, key);
      const std::string name = string(value, "a metal name");
      try {
        MultiSpectralDistributions nk = metal_ior(name);
        // R(λ) = F(λ, 0) of assumption 3, from n + ik.
        material.reflectance = normal_incidence_reflectance(nk);
        material.complex_index = std::move(nk);
      } catch (const InvalidArgument& e) {
        fail(value, e.what());
      }
      material.description = "metal " + name;
    }
    // Measured data may leave [0, 1] (constants cannot, metals' R₀ from n + ik does not).
    if (key == "dataset" || key == "file")
      if (const std::string range = reflectance_range_warning(material.reflectance); !range.empty())
        warn(at, "the reflectance " + material.description + " has " + range + "; it is used as given");
    return material;
  }

  Shape read_shape(const Node& at) const {
    expect_keys(at, {"sphere", "plane"});
    const auto [key, value] = one_of(at, {"sphere", "plane"}, "\"sphere\" or \"plane\"");
    if (key == "sphere") {
      expect_keys(value, {"centre", "radius"});
      Sphere sphere;
      if (const auto v = member(value, "centre")) sphere.centre = vector<3>(*v);
      if (const auto v = member(value, "radius")) sphere.radius = number(*v, kPositive);
      return sphere;
    }
    expect_keys(value, {"point", "normal"});
    Plane plane;
    if (const auto v = member(value, "point")) plane.point = vector<3>(*v);
    if (const auto v = member(value, "normal")) plane.normal = unit_vector(*v);
    return plane;
  }

  // eq. (13) lobes: [{"weight": w, "m": m}, ...] or {"eq14": {"m1", "m2", "share1"}}, whose
  // weights satisfy eq. (14), w1/m1² + w2/m2² = 1 − d, with the model's d.
  std::vector<BeckmannLobe> read_beckmann_lobes(const Node& at, double d) const {
    if (at.json.is_object()) {
      expect_keys(at, {"eq14"});
      const Node eq14 = required(at, "eq14");
      expect_keys(eq14, {"m1", "m2", "share1"});
      const double m1 = number(required(eq14, "m1"), kPositive);
      const double m2 = number(required(eq14, "m2"), kPositive);
      double share1 = 0.5;
      if (const auto v = member(eq14, "share1")) share1 = number(*v, kUnitInterval);
      try {
        const auto lobes = lobes_from_constraint(d, m1, m2, share1);
        return {lobes.begin(), lobes.end()};
      } catch (const InvalidArgument& e) {
        fail(eq14, e.what());
      }
    }
    if (!at.json.is_array()) fail_expected(at, "an array of lobes or {\"eq14\": ...}");
    if (at.json.empty()) fail(at, "expected at least one lobe, found []");
    std::vector<BeckmannLobe> lobes;
    for (std::size_t i = 0; i < at.json.size(); ++i) {
      const Node node{at.json[i], at.path.index(i)};
      expect_keys(node, {"weight", "m"});
      lobes.push_back({number(required(node, "weight"), kNonNegative), number(required(node, "m"), kPositive)});
    }
    return lobes;
  }

  // eq. (15), eq. (16) lobes: [{"a": a, "n": n}, ...].
  std::vector<CosineLobe> read_cosine_lobes(const Node& at) const {
    if (!at.json.is_array()) fail_expected(at, "an array of lobes");
    if (at.json.empty()) fail(at, "expected at least one lobe, found []");
    std::vector<CosineLobe> lobes;
    for (std::size_t i = 0; i < at.json.size(); ++i) {
      const Node node{at.json[i], at.path.index(i)};
      expect_keys(node, {"a", "n"});
      CosineLobe lobe;
      if (const auto v = member(node, "a")) lobe.a = number(*v, kNonNegative);
      if (const auto v = member(node, "n")) lobe.exponent = number(*v, kExponent);
      lobes.push_back(lobe);
    }
    return lobes;
  }

  // "lobes_per_light": an array with at most one entry per light.
  void check_per_light(const Node& at) const {
    if (!at.json.is_array()) fail_expected(at, "an array with one entry per light");
    if (at.json.empty()) fail(at, "expected at least one entry, found []");
    if (at.json.size() > scene_.lights.size())
      fail(at, "found " + std::to_string(at.json.size()) + " entries for " + std::to_string(scene_.lights.size()) +
                   (scene_.lights.size() == 1 ? " light" : " lights"));
  }

  Model read_model(const Node& at, const Material& material) const {
    if (!at.json.is_object()) fail_expected(at, "a model object with a \"type\"");
    const Node type_node = required(at, "type");
    const std::string type = string(type_node, "a model type");
    const std::string of_type = " of type \"" + type + "\"";
    Model model;
    if (type == "phong" || type == "phong-white") {
      // eq. (1), eq. (2) and eq. (3), eq. (4).
      model.kind = type == "phong" ? ModelKind::Phong : ModelKind::PhongWhiteHighlight;
      expect_keys(at, {"type", "d", "W", "n"}, of_type);
      if (const auto v = member(at, "d")) model.phong.d = number(*v, kUnitInterval);
      if (const auto v = member(at, "W")) model.phong.W = number(*v, kUnitInterval);
      if (const auto v = member(at, "n")) model.phong.n = number(*v, kExponent);
    } else if (type == "translucent") {
      // eq. (7), eq. (8) with Kay's eq. (6).
      model.kind = ModelKind::Translucent;
      expect_keys(at, {"type", "d", "w", "n", "t_h", "t_p", "filter"}, of_type);
      auto& p = model.translucency;
      if (const auto v = member(at, "d")) p.d = number(*v, kUnitInterval);
      if (const auto v = member(at, "w")) p.w = number(*v, kUnitInterval);
      if (const auto v = member(at, "n")) p.n = number(*v, kExponent);
      if (const auto v = member(at, "t_h")) p.t_h = number(*v, kUnitInterval);
      if (const auto v = member(at, "t_p")) p.t_p = number(*v, kNonNegative);
      if (const auto v = member(at, "filter")) p.filter = boolean(*v);
    } else if (type == "metal") {
      // eq. (9), eq. (10), eq. (11), eq. (12), facets of eq. (13).
      model.kind = ModelKind::MetalMicrofacet;
      expect_keys(at, {"type", "d", "lobes", "lobes_per_light", "fresnel", "normalised"}, of_type);
      auto& p = model.metal;
      if (const auto v = member(at, "d")) p.d = number(*v, kUnitInterval);
      if (const auto v = member(at, "lobes")) p.lobes = read_beckmann_lobes(*v, p.d);
      if (const auto v = member(at, "lobes_per_light")) {
        check_per_light(*v);
        if (v->json.size() != scene_.lights.size())
          fail(*v, "expected one entry per light (" + std::to_string(scene_.lights.size()) + "), found " +
                       std::to_string(v->json.size()));
        for (std::size_t e = 0; e < v->json.size(); ++e)
          p.lobes_per_light.push_back(read_beckmann_lobes(Node{v->json[e], v->path.index(e)}, p.d));
      }
      if (const auto v = member(at, "fresnel")) {
        try {
          p.fresnel = parse_fresnel_model(string(*v, "a Fresnel model name"));
        } catch (const InvalidArgument& e) {
          fail(*v, e.what());
        }
        // The exact conductor term needs n + ik; eq. (19) and Schlick work from R0.
        if (p.fresnel == FresnelModel::ExactConductor && !material.complex_index)
          fail(*v, "\"conductor\" needs the complex index n + ik of a {\"metal\": ...} material, but the material is " +
                       material.description);
      }
      if (const auto v = member(at, "normalised")) p.normalised = boolean(*v);
    } else if (type == "metal-half-vector" || type == "metal-mirror") {
      // eq. (15) and eq. (16).
      model.kind = type == "metal-half-vector" ? ModelKind::MetalHalfVector : ModelKind::MetalMirror;
      expect_keys(at, {"type", "d", "lobes_per_light"}, of_type);
      auto& p = model.metal;
      if (const auto v = member(at, "d")) p.d = number(*v, kUnitInterval);
      if (const auto v = member(at, "lobes_per_light")) {
        check_per_light(*v);
        for (std::size_t e = 0; e < v->json.size(); ++e)
          p.cosine_lobes_per_light.push_back(read_cosine_lobes(Node{v->json[e], v->path.index(e)}));
        // A light without an entry takes the last one.
        while (p.cosine_lobes_per_light.size() < scene_.lights.size())
          p.cosine_lobes_per_light.push_back(p.cosine_lobes_per_light.back());
      }
    } else {
      fail(type_node, "unknown model type \"" + type +
                          "\" (expected one of: phong, phong-white, translucent, metal, metal-half-vector, metal-mirror)");
    }
    return model;
  }

  void read_objects(const Node& at) {
    if (!at.json.is_array()) fail_expected(at, "an array of objects");
    if (at.json.empty()) fail(at, "expected at least one object, found []");
    for (std::size_t i = 0; i < at.json.size(); ++i) {
      const Node node{at.json[i], at.path.index(i)};
      expect_keys(node, {"name", "shape", "material", "model"});
      SceneObject object;
      if (const auto v = member(node, "name")) {
        if (!v->json.is_string()) fail_expected(*v, "a string");
        object.name = v->json.get<std::string>();
      }
      object.shape = read_shape(required(node, "shape"));
      object.material = read_material(required(node, "material"));
      object.model = read_model(required(node, "model"), object.material);
      scene_.objects.push_back(std::move(object));
    }
  }

  const Json& root_;
  const LineTable& lines_;
  const std::string& source_;
  const std::string& base_directory_;
  Scene scene_;
};

}  // namespace

Scene read_scene_json(std::string_view text, const std::string& source_name, const std::string& base_directory) {
  const std::string_view body = without_utf8_bom(text);
  if (std::all_of(body.begin(), body.end(), is_json_space))
    throw ParseError(source_name, 0, "empty file; expected a JSON object");
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());  // strict: no comments, nothing after the value
  } catch (const Json::parse_error& e) {
    throw json_locations::malformed_json(text, source_name, e.byte, e.what());
  } catch (const Json::exception& e) {  // a number out of double range: no position
    throw json_locations::unlocated_json_error(text, source_name, e.what());
  }
  const LineTable lines(text, source_name);
  return SceneReader(root, lines, source_name, base_directory).read();
}

Scene read_scene_file(const std::string& path) {
  return read_scene_json(read_text_file(path), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace specshade
