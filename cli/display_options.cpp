#include "cli/display_options.hpp"

#include "spectral/illuminants.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

void add_display_options(CLI::App* command, DisplayOptions& o) {
  command
      ->add_option("--display", o.mode,
                   "colorimetric (XYZ-correct sRGB through OpenColorIO, adapted from --adopted-white) or paper (the "
                   "paper's normalised CIE RGB shown directly on the device's primaries, N levels)")
      ->check(CLI::IsMember({"paper", "colorimetric"}))
      ->capture_default_str();
  command
      ->add_option("--adopted-white", o.adopted_white,
                   "Colorimetric display: the white the viewer is adapted to — light (the perfect diffuser under the "
                   "scene's main light, so neutral surfaces show neutral), or an illuminant (E, D65, A, ...)")
      ->capture_default_str();
  command
      ->add_option("--adaptation", o.adaptation,
                   "Colorimetric display: chromatic adaptation from the adopted white to the display's D65")
      ->check(CLI::IsMember({"bradford", "cat02", "von-kries", "xyz-scaling", "none"}))
      ->capture_default_str();
}

DisplaySettings display_settings(const DisplayOptions& o, int levels) {
  DisplaySettings settings;
  settings.mode = parse_display_mode(o.mode);
  settings.levels = levels;
  settings.adaptation = parse_chromatic_adaptation(o.adaptation);
  settings.adopted_white = o.adopted_white;
  if (o.adopted_white == "light") return settings;  // resolved per scene (adopted_white.hpp)
  try {
    (void)illuminant(o.adopted_white);  // a bad name fails before anything is rendered
  } catch (const InvalidArgument& e) {
    throw InvalidArgument("--adopted-white: expected light (the scene's main light) or an illuminant name; " +
                          std::string(e.what()));
  }
  return settings;
}

}  // namespace specshade::cli
