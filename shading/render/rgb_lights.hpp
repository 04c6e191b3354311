#pragma once
// Which light spectra the RGB path integrates C_0 and C_s with (the spectral and exact paths
// always use every light's own spectrum):
// - Actual: each light's own spectrum — eq. (2) is then exact for one-light models;
// - Main: every light and the ambient take the main light's spectrum (I_e = a_e I_w,
//   I_a = d I_w with I_w the main light: the paper's assumptions 1 and 2);
// - White: every light is white, the equal-energy E (the paper's white-light assumption:
//   C_s white, C_0 the object's colour under E).

#include <string>
#include <string_view>

namespace specshade {

enum class RGBLights { Actual, Main, White };

// "actual", "main", "white". Throws InvalidArgument for another name.
RGBLights parse_rgb_lights(std::string_view name);
std::string to_string(RGBLights lights);

}  // namespace specshade
