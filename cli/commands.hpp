#pragma once
// The subcommands of the specshade program. Each adds itself to the CLI11 application and
// runs when selected; all write their results to the given stream (or a file, atomically).

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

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

// Runs the program on argv; returns the exit status (0 success, 1 error in the input or
// computation, 2 bad command line). Errors go to err as "specshade: ...".
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace specshade::cli
