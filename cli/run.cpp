#include <exception>
#include <vector>

#include "cli/commands.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"specshade: spectral colorimetry and the cost of the RGB shortcut"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "specshade " SPECSHADE_VERSION);
  const std::vector<Command> commands{add_colour_command(app), add_delta_e_command(app), add_light_command(app), add_render_command(app), add_compare_command(app), add_atlas_command(app), add_bench_command(app), add_plot_command(app), add_upsample_command(app), add_figures_command(app), add_image_command(app), add_datasets_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForVersion&) {
    out << "specshade " SPECSHADE_VERSION "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help of a subcommand
      const auto selected = app.get_subcommands();
      out << (selected.empty() ? app.help() : selected.front()->help());
      return 0;
    }
    err << "specshade: " << e.what() << "\n";
    return 2;
  }
  try {
    for (const Command& command : commands)
      if (command.subcommand->parsed()) command.run(out, err);
  } catch (const LimitExceeded& e) {
    err << "specshade: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    err << "specshade: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace specshade::cli
