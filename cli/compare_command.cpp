// `specshade compare SCENE --report OUT_DIR [--json METRICS.json]`: the scene on both paths,
// ΔE00 pixel by pixel, in a self-contained HTML report.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "image/atomic_write.hpp"
#include "cli/commands.hpp"
#include "cli/output_paths.hpp"
#include "analysis/comparison.hpp"
#include "analysis/figure_sheets.hpp"
#include "report/heat_map.hpp"
#include "report/html_report.hpp"
#include "shading/scene/scene_json.hpp"
#include "report/svg_plot.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

namespace {

struct CompareOptions {
  std::string scene;
  std::string report;
  std::string json;
  std::string lights = "white";
};

std::string number(double v) { return fmt::format("{:.4g}", v); }

nlohmann::json metrics(const ErrorSplit& s) {
  const auto& st = s.statistics;
  return {{"reference", s.reference},
          {"test", s.test},
          {"dE00", {{"mean", st.mean}, {"median", st.median}, {"p95", st.p95}, {"max", st.max}}},
          {"pixels", st.count},
          {"pixels_above_1", static_cast<std::size_t>(std::llround(st.share_above_1 * static_cast<double>(st.count)))},
          {"share_above_1", st.share_above_1}};
}

std::vector<std::string> row(const ErrorSplit& s) {
  const auto& st = s.statistics;
  return {s.name, number(st.mean), number(st.median), number(st.p95), number(st.max), fmt::format("{:.2f} %", 100 * st.share_above_1)};
}

std::vector<double> covered(const std::vector<double>& values, const std::vector<std::uint8_t>& mask) {
  std::vector<double> out;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (mask[i]) out.push_back(values[i]);
  return out;
}

void write_report(const std::string& directory, const std::string& scene_path, const Scene& scene, const SceneComparison& c) {
  HtmlReport report("specshade compare: " + std::filesystem::path(scene_path).filename().string());
  report.add_paragraph("The scene rendered on the spectral path (S(λ) per pixel, every light with its own spectrum) "
                       "and on the paper's RGB shortcut with " + to_string(c.assumption) +
                       " lights, compared pixel by pixel with CIEDE2000 on the normalised CIE RGB values "
                       "(CIELAB relative to the display white E). Images are shown in sRGB through OpenColorIO.");
  DisplaySettings display;
  display.mode = DisplayMode::Colorimetric;
  const double scale = std::max(1.0, std::ceil(c.total.statistics.max));
  report.add_side_by_side({report_image(displayed_image(display_render(c.spectral.cie_rgb, display)), "spectral (reference)"),
                           report_image(displayed_image(display_render(c.rgb_assumed.cie_rgb, display)),
                                        "RGB shortcut (" + to_string(c.assumption) + " lights)"),
                           report_image(heat_map_with_colour_bar(c.total.delta_E00, scene.width, scene.height, scale, "dE00"),
                                        "ΔE00, 0 to " + number(scale))});
  SvgPlotStyle style;
  style.title = "ΔE00 of the covered pixels";
  style.x_label = "ΔE00";
  style.y_label = "pixels";
  report.add_svg(svg_histogram(covered(c.total.delta_E00, c.spectral.coverage), 40, scale, style));
  report.add_heading("Statistics (covered pixels)");
  report.add_table({"comparison", "mean", "median", "p95", "max", "> 1 ΔE00"},
                   {row(c.total), row(c.light_assumption), row(c.spectral_products)});
  report.add_heading("Which approximation causes the error");
  if (c.approximations.empty()) {
    report.add_paragraph("None: every λ-dependent factor of this scene is one light spectrum times one material "
                         "spectrum, so eq. (1) → (2) is exact and the RGB path equals the spectral one to rounding "
                         "(max ΔE00 " + number(c.total.statistics.max) + ").");
  } else {
    std::vector<std::vector<std::string>> rows;
    for (const auto& a : c.approximations) rows.push_back({a.name, a.description});
    report.add_table({"approximation", "where"}, rows);
    report.add_paragraph("The light assumption alone accounts for a mean ΔE00 of " + number(c.light_assumption.statistics.mean) +
                         "; the spectral products that no RGB light choice captures (Fresnel per wavelength, filters) for " +
                         number(c.spectral_products.statistics.mean) + ".");
  }
  report.add_heading("Settings");
  std::vector<std::vector<std::string>> settings{
      {"scene", scene_path},
      {"image", fmt::format("{} × {}", scene.width, scene.height)},
      {"wavelengths", scene.wavelengths.to_string()},
      {"RGB light assumption", to_string(c.assumption)},
      {"render time", fmt::format("spectral {:.3f} s, rgb {:.3f} s", c.seconds_spectral, c.seconds_rgb)}};
  for (std::size_t e = 0; e < scene.lights.size(); ++e)
    settings.push_back({"light " + std::to_string(e),
                        fmt::format("{}, a = {}, direction ({:.3f}, {:.3f}, {:.3f})", scene.lights[e].spectrum_name,
                                    scene.lights[e].weight, scene.lights[e].direction.x(), scene.lights[e].direction.y(),
                                    scene.lights[e].direction.z())});
  for (const auto& o : scene.objects) settings.push_back({"object " + o.name, o.material.description});
  report.add_table({"setting", "value"}, settings);
  report.write((std::filesystem::path(directory) / "index.html").string());
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  auto* sub = app.add_subcommand("compare", "Render a scene on both paths and report the ΔE00 of the RGB shortcut");
  sub->add_option("SCENE", o->scene, "Scene file (JSON; see shading/SCENES.md)")->required();
  sub->add_option("--report", o->report, "Directory for the HTML report (created if missing)")->required();
  sub->add_option("--json", o->json, "Also write the metrics as JSON");
  sub->add_option("--lights", o->lights, "Light assumption of the RGB shortcut: white (the paper's), main or actual")
      ->check(CLI::IsMember({"white", "main", "actual"}))
      ->capture_default_str();
  return {sub, [o](std::ostream& out, std::ostream& err) {
            const Scene scene = read_scene_file(o->scene);
            for (const auto& warning : scene.warnings) err << "specshade: warning: " << warning << "\n";
            check_output_directory("--report", o->report);
            if (!o->json.empty()) check_output_file("--json", o->json);
            const SceneComparison c = compare_scene(scene, parse_rgb_lights(o->lights));
            std::error_code ec;
            std::filesystem::create_directories(o->report, ec);
            if (!std::filesystem::is_directory(o->report))
              throw Error(o->report + ": cannot create the report directory: " + ec.message());
            write_report(o->report, o->scene, scene, c);
            if (!o->json.empty()) {
              nlohmann::json approximations = nlohmann::json::array();
              for (const auto& a : c.approximations) approximations.push_back({{"name", a.name}, {"description", a.description}});
              const nlohmann::json j{{"scene", o->scene},
                                     {"rgb_lights", to_string(c.assumption)},
                                     {"comparisons",
                                      {{"spectral_vs_rgb", metrics(c.total)},
                                       {"light_assumption", metrics(c.light_assumption)},
                                       {"spectral_products", metrics(c.spectral_products)}}},
                                     {"approximations", approximations}};
              write_file_atomically(o->json, j.dump(2) + "\n");
            }
            out << (std::filesystem::path(o->report) / "index.html").string() << "\n";
            const auto& st = c.total.statistics;
            err << fmt::format("specshade compare: ΔE00 mean {:.4g}, p95 {:.4g}, max {:.4g}, {:.2f} % of {} pixels above 1 "
                               "(spectral vs rgb with {} lights)\n",
                               st.mean, st.p95, st.max, 100 * st.share_above_1, st.count, to_string(c.assumption));
          }};
}

}  // namespace specshade::cli
