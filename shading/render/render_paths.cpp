#include "shading/render/render_paths.hpp"

#include <array>
#include <type_traits>

#include "shading/render/approximations.hpp"
#include "spectral/enum_names.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

// The alternatives of RenderPath, in their order in the variant.
enum class PathName : std::size_t { Spectral, RGB, Exact };
static_assert(std::is_same_v<std::variant_alternative_t<0, RenderPath>, SpectralPath>);
static_assert(std::is_same_v<std::variant_alternative_t<1, RenderPath>, RGBPath>);
static_assert(std::is_same_v<std::variant_alternative_t<2, RenderPath>, ExactPath>);

constexpr std::array kPathNames{EnumName<PathName>{PathName::Spectral, "spectral"},
                                EnumName<PathName>{PathName::RGB, "rgb"},
                                EnumName<PathName>{PathName::Exact, "exact"}};
static_assert(kPathNames.size() == std::variant_size_v<RenderPath>);

}  // namespace

RenderPath parse_evaluation_path(std::string_view name) {
  switch (parse_enum(name, kPathNames, "evaluation path")) {
    case PathName::Spectral: return SpectralPath{};
    case PathName::RGB: return RGBPath{};
    case PathName::Exact: return ExactPath{};
  }
  throw Error("evaluation path '" + std::string(name) + "' has no options type");
}

std::string to_string(const RenderPath& path) { return enum_name(static_cast<PathName>(path.index()), kPathNames); }

RenderPath automatic_path(const Scene& scene) {
  if (scene_approximations(scene, RGBLights::Actual).empty()) return RGBPath{};
  return ExactPath{};
}

}  // namespace specshade
