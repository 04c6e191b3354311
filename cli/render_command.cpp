// `specshade render SCENE --path spectral|rgb|exact|auto -o OUT.exr [--png OUT.png]
// [--explain] [--tolerance DE00]`: one scene, one path.
#include <chrono>
#include <memory>
#include <variant>

#include "cli/commands.hpp"
#include "cli/output_chromaticities.hpp"
#include "cli/output_paths.hpp"
#include "image/exr_io.hpp"
#include "analysis/figure_sheets.hpp"
#include "image/png_io.hpp"
#include "shading/render/render_plan.hpp"
#include "shading/scene/scene_json.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

namespace {

struct RenderCommandOptions {
  std::string scene;
  std::string path = "spectral";
  std::string output;
  std::string png;
  std::string spectral_exr;
  std::string display = "paper";
  bool half = false;
  bool explain = false;
  double tolerance = 1e-3;
};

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
  sub->add_option("-o,--output", o->output, "Linear OpenEXR output (CIE 1931 RGB, chromaticities attribute set)")->required();
  sub->add_option("--png", o->png, "Also write a PNG for viewing through the display mode");
  sub->add_option("--display", o->display, "PNG display: paper (CIE RGB shown directly, N levels) or colorimetric (sRGB via OpenColorIO)")
      ->check(CLI::IsMember({"paper", "colorimetric"}))
      ->capture_default_str();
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
            check_output_file("-o", o->output);
            if (!o->png.empty()) check_output_file("--png", o->png);
            if (!o->spectral_exr.empty()) check_output_file("--spectral-exr", o->spectral_exr);
            const auto start = std::chrono::steady_clock::now();
            const Render r = render(scene, options);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            write_exr_rgb(o->output, r.cie_rgb, o->half ? ExrPixelType::Half : ExrPixelType::Float, CIE_RGB_chromaticities());
            out << o->output << "\n";
            std::size_t clipped = 0;
            if (!o->png.empty()) {
              DisplaySettings display;
              display.mode = parse_display_mode(o->display);
              display.levels = scene.levels;
              const DisplayedRender shown = display_render(r.cie_rgb, display);
              write_png_rgb8(o->png, shown.image, {{{"Software", "specshade"}}});
              clipped = shown.clipped_pixels;
              out << o->png << "\n";
            }
            if (r.spectrum) {
              write_spectral_exr(o->spectral_exr, *r.spectrum, r.cie_rgb, CIE_RGB_chromaticities());
              out << o->spectral_exr << "\n";
            }
            err << "specshade render: " << scene.width << " x " << scene.height << " on the " << to_string(options.path)
                << " path in " << seconds << " s (set-up " << r.setup_seconds << " s, pixels " << r.pixel_seconds << " s";
            if (std::holds_alternative<ExactPath>(options.path)) err << ", " << r.fresnel_tables << " Fresnel tables";
            err << ")";
            if (!o->png.empty()) err << "; " << clipped << " pixels clipped by the " << o->display << " display";
            err << "\n";
          }};
}

}  // namespace specshade::cli
