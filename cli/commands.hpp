#pragma once
// The subcommands of the specshade program. Each adds itself to the CLI11 application and
// runs when selected; all write their results to the given stream (or a file, atomically).

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

#include "cli/run.hpp"

namespace specshade::cli {

struct Command {
  CLI::App* subcommand;                                       // owned by the application
  std::function<void(std::ostream& out, std::ostream& err)> run;  // runs when it was chosen
};

Command add_colour_command(CLI::App& app);
Command add_datasets_command(CLI::App& app);
Command add_figures_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_atlas_command(CLI::App& app);
Command add_bench_command(CLI::App& app);

}  // namespace specshade::cli
