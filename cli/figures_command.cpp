// `specshade figures --out DIR`: the paper's figures 5-13 as labelled contact sheets, PNG for
// viewing and linear OpenEXR (CIE 1931 RGB, chromaticities attribute set).
#include <chrono>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/display_options.hpp"
#include "cli/output_chromaticities.hpp"
#include "cli/output_paths.hpp"
#include "image/exr_io.hpp"
#include "analysis/figure_sheets.hpp"
#include "image/png_io.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

namespace {

struct FiguresOptions {
  std::string out = "figures";
  std::string path = "rgb";
  DisplayOptions display{"paper"};  // the paper's own display: these are its figures
  int tile = 160;
  std::vector<std::string> only;
};

}  // namespace

Command add_figures_command(CLI::App& app) {
  auto o = std::make_shared<FiguresOptions>();
  auto* sub = app.add_subcommand("figures", "Render the paper's figures 5-13 as labelled contact sheets (PNG and EXR)");
  sub->add_option("--out", o->out, "Output directory (created if missing)")->capture_default_str();
  sub->add_option("--path", o->path, "Evaluation path: rgb (the paper's) or spectral")
      ->check(CLI::IsMember({"rgb", "spectral"}))
      ->capture_default_str();
  add_display_options(sub, o->display);
  sub->add_option("--tile", o->tile, "Tile size in pixels")->check(CLI::Range(16, 2048))->capture_default_str();
  sub->add_option("--only", o->only, "Only these figures (fig05 ... fig13)");
  return {sub, [o](std::ostream& out, std::ostream& err) {
            namespace fs = std::filesystem;
            check_output_directory("--out", o->out);
            create_output_directory(o->out, "output");
            RenderOptions render_options;
            render_options.path = parse_evaluation_path(o->path);
            const DisplaySettings display = display_settings(o->display, 32);  // PAPER.md §1: 5 bits per channel
            const auto start = std::chrono::steady_clock::now();
            std::size_t written = 0, clipped = 0;
            for (const PaperFigure& figure : paper_figures(o->tile)) {
              if (!o->only.empty() && std::find(o->only.begin(), o->only.end(), figure.id) == o->only.end()) continue;
              const FigureSheet sheet = render_figure_sheet(figure, render_options, display);
              const std::string base = (fs::path(o->out) / figure.id).string();
              write_png_rgb8(base + ".png", sheet.display.image,
                             {{{"Software", "specshade"}, {"Title", figure.title}, {"Comment", figure.notes}}});
              write_exr_rgb(base + ".exr", sheet.linear, ExrPixelType::Float, CIE_RGB_chromaticities());
              out << base << ".png  " << figure.title << "\n";
              clipped += sheet.clipped_pixels;
              ++written;
            }
            if (written == 0) throw InvalidArgument("--only: no such figure (expected fig05 ... fig13)");
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            err << "specshade figures: " << written << " sheets on the " << o->path << " path, " << o->display.mode
                << " display, in " << seconds << " s; " << clipped << " pixels clipped by the display\n";
          }};
}

}  // namespace specshade::cli
