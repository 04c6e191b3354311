#include "shading/render/rgb_lights.hpp"

#include <array>

#include "spectral/enum_names.hpp"

namespace specshade {

namespace {

constexpr std::array kRGBLightsNames{EnumName<RGBLights>{RGBLights::Actual, "actual"},
                                     EnumName<RGBLights>{RGBLights::Main, "main"},
                                     EnumName<RGBLights>{RGBLights::White, "white"}};

}  // namespace

RGBLights parse_rgb_lights(std::string_view name) { return parse_enum(name, kRGBLightsNames, "RGB light assumption"); }

std::string to_string(RGBLights lights) { return enum_name(lights, kRGBLightsNames); }

}  // namespace specshade
