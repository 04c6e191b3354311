// `specshade render SCENE --path spectral|rgb|exact|auto [-o OUT.exr|OUT.png] [--png OUT.png]
// [--display ...] [--explain] [--tolerance DE00]`: one scene, one path. -o writes linear
// OpenEXR or, named .png, the displayed image; at least one of -o and --png is needed.
#include <chrono>
#include <filesystem>
#include <memory>
#include <variant>
#include <vector>

#include "cli/commands.hpp"
#include "cli/display_options.hpp"
#include "cli/output_chromaticities.hpp"
#include "cli/output_paths.hpp"
#include "image/exr_io.hpp"
#include "analysis/figure_sheets.hpp"
#include "image/png_io.hpp"
#include "shading/render/render_plan.hpp"
#include "shading/scene/scene_json.hpp"
#include "spectral/ascii_case.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

namespace {

struct RenderCommandOptions {
  std::string scene;
  std::string path = "spectral";
  std::string output;
  std::string png;
  std::string spectral_exr;
  DisplayOptions display{"colorimetric"};
  bool half = false;
  bool explain = false;
  double tolerance = 1e-3;
};

// An output name must end in one of `extensions` (any case), so that an EXR is never written
// under a .png name; an existing directory passes here and is refused by check_output_file
// with its own message.
CLI::Validator named_like(std::vector<std::string> extensions, const std::string& expected) {
  return CLI::Validator(
      [extensions, expected](std::string& path) -> std::string {
        if (std::filesystem::is_directory(path)) return {};
        const std::string e = lower_case_extension(path);
        for (const std::string& allowed : extensions)
          if (e == allowed) return {};
        return "expected a file name like " + expected + ", got " + path;
      },
      "");
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderCommandOptions>();
  auto* sub = app.add_subcommand("render", "Render a scene file on the spectral or the RGB path");
  sub->add_option("SCENE", o->scene, "Scene file (JSON; see shading/SCENES.md)")->required();
  sub->add_option("--path", o->path,
                  "spectral (S(λ) per pixel, integrated), rgb (the paper's shortcut), exact (the 1 nm spectral answer "
                  "from per-scene integrals, to --tolerance) or auto (rgb where it is exact for the scene, else exact)")
      ->check(CLI::IsMember({"spectral", "rgb", "exact", "auto"}))
      ->capture_default_str();
  sub->add_option("--tolerance", o->tolerance, "Exact path: ΔE00 tolerance against 1 nm brute force")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_flag("--explain", o->explain, "Print the render plan: what is evaluated and what is skipped, and why");
  sub->add_option("-o,--output", o->output,
                  "Output: OUT.exr for linear OpenEXR (CIE 1931 RGB, chromaticities attribute set) or OUT.png for the "
                  "displayed image")
      ->check(named_like({".exr", ".png"}, "OUT.exr (linear OpenEXR) or OUT.png (the displayed image)"));
  sub->add_option("--png", o->png, "Also write a PNG for viewing through the display")
      ->check(named_like({".png"}, "OUT.png"));
  sub->parse_complete_callback([o] {
    if (o->output.empty() && o->png.empty()) throw CLI::RequiredError("an output (-o OUT.exr, -o OUT.png or --png OUT.png)");
  });
  add_display_options(sub, o->display);
  sub->add_option("--spectral-exr", o->spectral_exr, "Spectral path: also write the spectrum of every pixel (Fichet et al. 2021 layout)");
  sub->add_flag("--half", o->half, "Write the EXR as half floats (default: 32-bit float)");
  return {sub, [o](std::ostream& out, std::ostream& err) {
            const Scene scene = read_scene_file(o->scene);
            for (const auto& warning : scene.warnings) err << "specshade: warning: " << warning << "\n";
            RenderOptions options;
            options.path = o->path == "auto" ? automatic_path(scene) : parse_evaluation_path(o->path);
            if (auto* exact = std::get_if<ExactPath>(&options.path)) exact->tolerance_delta_E00 = o->tolerance;
            if (o->path == "auto")
              err << "specshade render: --path auto chose " << to_string(options.path)
                  << (std::holds_alternative<RGBPath>(options.path) ? " (exact for this scene)\n"
                                                                    : " (the RGB path is not exact for this scene)\n");
            if (o->explain) err << explain_plan(scene, plan_render(scene), options.path);
            auto* spectral = std::get_if<SpectralPath>(&options.path);
            if (!o->spectral_exr.empty() && !spectral) throw InvalidArgument("--spectral-exr needs --path spectral");
            if (spectral) spectral->keep_spectrum = !o->spectral_exr.empty();
            const bool output_is_png = !o->output.empty() && lower_case_extension(o->output) == ".png";
            const DisplaySettings display = display_settings(o->display, scene.levels);
            if (!o->output.empty()) check_output_file("-o", o->output);
            if (!o->png.empty()) check_output_file("--png", o->png);
            if (!o->spectral_exr.empty()) check_output_file("--spectral-exr", o->spectral_exr);
            const auto start = std::chrono::steady_clock::now();
            const Render r = render(scene, options);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::size_t clipped = 0;
            std::vector<std::string> pngs;
            if (output_is_png) pngs.push_back(o->output);
            else if (!o->output.empty()) {
              write_exr_rgb(o->output, r.cie_rgb, o->half ? ExrPixelType::Half : ExrPixelType::Float, CIE_RGB_chromaticities());
              out << o->output << "\n";
            }
            if (!o->png.empty()) pngs.push_back(o->png);
            if (!pngs.empty()) {
              const DisplayedRender shown = display_render(r.cie_rgb, scene, display);
              for (const std::string& png : pngs) {
                write_png_rgb8(png, shown.image, {{{"Software", "specshade"}}});
                out << png << "\n";
              }
              clipped = shown.clipped_pixels;
            }
            if (r.spectrum) {
              write_spectral_exr(o->spectral_exr, *r.spectrum, r.cie_rgb, CIE_RGB_chromaticities());
              out << o->spectral_exr << "\n";
            }
            err << "specshade render: " << scene.width << " x " << scene.height << " on the " << to_string(options.path)
                << " path in " << seconds << " s (set-up " << r.setup_seconds << " s, pixels " << r.pixel_seconds << " s";
            if (std::holds_alternative<ExactPath>(options.path))
              err << ", " << r.fresnel_tables << " Fresnel tables (" << r.fresnel_table_evaluations
                  << " spectral evaluations, the largest " << r.largest_fresnel_table
                  << " intervals; looked up on dense tables of up to " << r.largest_dense_fresnel_table << " intervals)";
            err << ")";
            if (!pngs.empty()) err << "; " << clipped << " pixels clipped by the " << o->display.mode << " display";
            err << "\n";
          }};
}

}  // namespace specshade::cli
