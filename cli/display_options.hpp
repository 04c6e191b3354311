#pragma once
// The command line's display options, the same for every command that shows a render:
//   --display paper|colorimetric   how CIE RGB reaches the screen (image/display.hpp)
//   --adopted-white light|<name>   the white the viewer is adapted to (analysis/adopted_white.hpp)
//   --adaptation bradford|cat02|von-kries|xyz-scaling|none   from that white to the display's

#include <CLI/CLI.hpp>
#include <string>

#include "analysis/figure_sheets.hpp"

namespace specshade::cli {

struct DisplayOptions {
  std::string mode;  // the command's default: colorimetric for render and compare, paper for figures
  std::string adopted_white = "light";
  std::string adaptation = "bradford";
};

// Adds the three options to `command` with o's values as the defaults.
void add_display_options(CLI::App* command, DisplayOptions& o);

// The settings the options ask for, levels per channel for the paper display. Throws
// InvalidArgument for an unknown white, naming the option and the valid forms.
DisplaySettings display_settings(const DisplayOptions& o, int levels);

}  // namespace specshade::cli
