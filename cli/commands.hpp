#pragma once
// The subcommands of the specshade program. Each adds itself to the CLI11 application and
// runs when selected; all write their results to the given stream (or a file, atomically).

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>
#include <stdexcept>

#include "cli/run.hpp"

namespace specshade::cli {

// Thrown by a command that has written its results when they fail a limit the user set (e.g.
// `delta-e --fail-above`): the program prints the message and exits with status 3.
class LimitExceeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Command {
  CLI::App* subcommand;                                       // owned by the application
  std::function<void(std::ostream& out, std::ostream& err)> run;  // runs when it was chosen
};

Command add_colour_command(CLI::App& app);
Command add_delta_e_command(CLI::App& app);
Command add_light_command(CLI::App& app);
Command add_datasets_command(CLI::App& app);
Command add_figures_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_atlas_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_plot_command(CLI::App& app);
Command add_upsample_command(CLI::App& app);
Command add_image_command(CLI::App& app);

}  // namespace specshade::cli
