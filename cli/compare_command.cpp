// `specshade compare SCENE --report OUT_DIR [--json METRICS.json] [--exr DIR]`: the scene on
// both paths, ΔE00 pixel by pixel, absolute and adapted (analysis/comparison.hpp), in a
// self-contained HTML report.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "image/atomic_write.hpp"
#include "image/exr_io.hpp"
#include "cli/commands.hpp"
#include "cli/display_options.hpp"
#include "cli/output_chromaticities.hpp"
#include "cli/output_paths.hpp"
#include "analysis/comparison.hpp"
#include "analysis/comparison_json.hpp"
#include "analysis/figure_sheets.hpp"
#include "report/heat_map.hpp"
#include "report/html_report.hpp"
#include "report/nice_numbers.hpp"
#include "shading/scene/scene_json.hpp"
#include "report/svg_plot.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

namespace {

struct CompareOptions {
  std::string scene;
  std::string report;
  std::string json;
  std::string exr;
  std::string lights = "white";
  double scale = 10.0;
  bool auto_scale = false;
  DisplayOptions display{"colorimetric"};
};

std::string report_number(double v) { return fmt::format("{:.4g}", v); }

std::vector<std::string> row(const std::string& name, const std::string& white, const ErrorStatistics& st) {
  return {name, white, report_number(st.mean), report_number(st.median), report_number(st.p95), report_number(st.max),
          fmt::format("{:.2f} %", 100 * st.share_above_1)};
}

std::string xy_text(const Eigen::Vector3d& XYZ) {
  return fmt::format("x {:.4f}, y {:.4f}", XYZ.x() / XYZ.sum(), XYZ.y() / XYZ.sum());
}

std::vector<double> covered(const std::vector<double>& values, const std::vector<std::uint8_t>& mask) {
  std::vector<double> out;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (mask[i]) out.push_back(values[i]);
  return out;
}

std::size_t count_above(const std::vector<double>& values, const std::vector<std::uint8_t>& mask, double scale) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < values.size(); ++i) n += mask[i] && values[i] > scale ? 1 : 0;
  return n;
}

// The colour-bar scale: fixed (default 10 ΔE00), or with --auto-scale the round number at or
// above the largest ΔE00 of the three comparisons.
double map_scale(const CompareOptions& o, const SceneComparison& c) {
  if (!o.auto_scale) return o.scale;
  double worst = 0.0;
  for (const ErrorSplit* s : {&c.total, &c.light_assumption, &c.spectral_products})
    worst = std::max({worst, s->absolute.statistics.max, s->adapted.statistics.max});
  return worst > 0.0 ? nice_number(worst, false) : 1.0;
}

ReportImage delta_E_map(const ErrorMeasure& m, const Scene& scene, const std::vector<std::uint8_t>& coverage,
                        double scale, const std::string& caption) {
  const std::size_t above = count_above(m.delta_E00, coverage, scale);
  return report_image(heat_map_with_colour_bar(m.delta_E00, scene.width, scene.height, scale, "ΔE00"),
                      fmt::format("{}; 0 to {}{}", caption, report_number(scale),
                                  above == 0 ? std::string() : fmt::format(", {} pixels above, shown at {}", above, report_number(scale))));
}

void write_report(const std::string& directory, const std::string& scene_path, const Scene& scene,
                  const SceneComparison& c, const CompareOptions& o, const DisplaySettings& display) {
  HtmlReport report("specshade compare: " + std::filesystem::path(scene_path).filename().string());
  report.add_paragraph(
      "The scene rendered on the spectral path (S(λ) per pixel, every light with its own spectrum) and on the "
      "paper's RGB shortcut with " + to_string(c.assumption) +
      " lights, compared pixel by pixel with CIEDE2000 on the normalised CIE RGB values, two ways. "
      "Absolute: both renders in CIELAB relative to one white, the display white E — the difference of the two "
      "images as numbers, which counts the colour of a non-white light where one render has it and the other not. "
      "Adapted: each render relative to the white of what it renders (the spectral render to the main light's "
      "white, the RGB render under white lights to E) — the error an observer adapted to each image would see.");
  const std::string shown =
      display.mode == DisplayMode::Paper
          ? "Shown on the paper's display (normalised CIE RGB on the device primaries)."
          : "Shown in sRGB through OpenColorIO, both adapted from the same white (" + display.adopted_white +
                ", " + to_string(display.adaptation) + ") to D65, so they differ on screen as they do absolutely.";
  report.add_paragraph(shown);
  report.add_side_by_side({report_image(displayed_image(display_render(c.spectral.cie_rgb, scene, display)), "spectral (reference)"),
                           report_image(displayed_image(display_render(c.rgb_assumed.cie_rgb, scene, display)),
                                        "RGB shortcut (" + to_string(c.assumption) + " lights)")});
  const double scale = map_scale(o, c);
  const std::vector<std::uint8_t>& coverage = c.spectral.coverage;
  for (const ErrorSplit* s : {&c.total, &c.light_assumption, &c.spectral_products}) {
    report.add_heading("ΔE00: " + s->name);
    report.add_side_by_side({delta_E_map(s->absolute, scene, coverage, scale, "absolute (white E)"),
                             delta_E_map(s->adapted, scene, coverage, scale, "adapted (each render's own white)")});
  }
  report.add_heading("Distribution (covered pixels)");
  for (const auto& [measure, label] : {std::pair{&c.total.absolute, "absolute"}, std::pair{&c.total.adapted, "adapted"}}) {
    SvgPlotStyle style;
    style.title = std::string("ΔE00 of the covered pixels, ") + label + ": " + c.total.name;
    style.x_label = "ΔE00";
    style.y_label = "pixels (log)";
    style.log_y = true;  // the bin at 0 would swamp the rest on a linear axis
    // To the largest value, rounded up to a step of 1, 2 or 5 × 10^k (24.3 -> 25), at least the map's scale.
    const double largest = std::max(measure->statistics.max, 1e-9);
    const double step = nice_number(largest / 5.0, true);
    const double histogram_max = std::max(scale, std::ceil(largest / step) * step);
    report.add_svg(svg_histogram(covered(measure->delta_E00, coverage), 40, histogram_max, style));
  }
  report.add_heading("Statistics (covered pixels)");
  std::vector<std::vector<std::string>> rows;
  for (const ErrorSplit* s : {&c.total, &c.light_assumption, &c.spectral_products}) {
    rows.push_back(row(s->name, "absolute: E", s->absolute.statistics));
    rows.push_back(row("", "adapted: " + xy_text(s->adapted.reference_white_XYZ) + " / " + xy_text(s->adapted.test_white_XYZ),
                       s->adapted.statistics));
  }
  report.add_table({"comparison", "white (reference / test)", "mean", "median", "p95", "max", "> 1 ΔE00"}, rows);
  report.add_heading("Per object: " + c.total.name);
  std::vector<std::vector<std::string>> object_rows;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ErrorStatistics& a = c.total.absolute.per_object[i];
    const ErrorStatistics& b = c.total.adapted.per_object[i];
    object_rows.push_back({scene.objects[i].name, std::to_string(a.count), report_number(a.mean), report_number(a.p95), report_number(a.max),
                           report_number(b.mean), report_number(b.p95), report_number(b.max)});
  }
  report.add_table({"object", "pixels in front", "absolute mean", "absolute p95", "absolute max", "adapted mean",
                    "adapted p95", "adapted max"},
                   object_rows);
  report.add_heading("Which approximation causes the error");
  if (c.approximations.empty()) {
    report.add_paragraph("None: every λ-dependent factor of this scene is one light spectrum times one material "
                         "spectrum, so eq. (1) → (2) is exact and the RGB path equals the spectral one to rounding "
                         "(max ΔE00 " + report_number(c.total.absolute.statistics.max) + ").");
  } else {
    std::vector<std::vector<std::string>> approximation_rows;
    for (const auto& a : c.approximations) approximation_rows.push_back({a.name, a.description});
    report.add_table({"approximation", "where"}, approximation_rows);
    report.add_paragraph("The light assumption alone accounts for a mean ΔE00 of " +
                         report_number(c.light_assumption.absolute.statistics.mean) + " absolute, " +
                         report_number(c.light_assumption.adapted.statistics.mean) +
                         " adapted; the spectral products that no RGB light choice captures (Fresnel per wavelength, "
                         "filters) for " + report_number(c.spectral_products.absolute.statistics.mean) + ".");
  }
  report.add_heading("Settings");
  std::vector<std::vector<std::string>> settings{
      {"scene", scene_path},
      {"image", fmt::format("{} × {}", scene.width, scene.height)},
      {"wavelengths", scene.wavelengths.to_string()},
      {"RGB light assumption", to_string(c.assumption)},
      {"display", display.mode == DisplayMode::Paper ? "paper" : "colorimetric sRGB, adopted white " + display.adopted_white + ", " + to_string(display.adaptation)},
      {"ΔE00 map scale", o.auto_scale ? "automatic: " + report_number(scale) : report_number(scale)},
      {"render time", fmt::format("spectral {:.3f} s, rgb {:.3f} s", c.seconds_spectral, c.seconds_rgb)}};
  for (std::size_t e = 0; e < scene.lights.size(); ++e)
    settings.push_back({"light " + std::to_string(e),
                        fmt::format("{}, a = {}, direction ({:.3f}, {:.3f}, {:.3f})", scene.lights[e].spectrum_name,
                                    scene.lights[e].weight, scene.lights[e].direction.x(), scene.lights[e].direction.y(),
                                    scene.lights[e].direction.z())});
  for (const auto& object : scene.objects) settings.push_back({"object " + object.name, object.material.description});
  report.add_table({"setting", "value"}, settings);
  report.write((std::filesystem::path(directory) / "index.html").string());
}

std::vector<float> as_float(const std::vector<double>& values) { return {values.begin(), values.end()}; }

// --exr DIR: the two renders (linear CIE 1931 RGB) and every ΔE00 map as float OpenEXR.
std::vector<std::string> write_exrs(const std::string& directory, const Scene& scene, const SceneComparison& c) {
  namespace fs = std::filesystem;
  std::vector<std::string> written;
  const auto path = [&](const std::string& name) { return (fs::path(directory) / name).string(); };
  write_exr_rgb(path("spectral.exr"), c.spectral.cie_rgb, ExrPixelType::Float, CIE_RGB_chromaticities());
  written.push_back(path("spectral.exr"));
  write_exr_rgb(path("rgb.exr"), c.rgb_assumed.cie_rgb, ExrPixelType::Float, CIE_RGB_chromaticities());
  written.push_back(path("rgb.exr"));
  for (const auto& [s, key] : {std::pair{&c.total, "spectral_vs_rgb"}, std::pair{&c.light_assumption, "light_assumption"},
                               std::pair{&c.spectral_products, "spectral_products"}})
    for (const auto& [m, kind] : {std::pair{&s->absolute, "absolute"}, std::pair{&s->adapted, "adapted"}}) {
      const std::string name = fmt::format("dE00_{}_{}.exr", key, kind);
      write_exr_scalar(path(name), as_float(m->delta_E00), scene.width, scene.height,
                       fmt::format("CIEDE2000, {}, {}", s->name, kind));
      written.push_back(path(name));
    }
  return written;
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
  sub->add_option("--exr", o->exr, "Also write the two renders and the ΔE00 maps as float OpenEXR into this directory");
  sub->add_option("--scale", o->scale, "Top of the ΔE00 maps' colour bar; larger values are clipped and counted")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_flag("--auto-scale", o->auto_scale, "Scale the ΔE00 maps to the largest value (rounded up to 1, 2 or 5 × 10^k)");
  add_display_options(sub, o->display);
  return {sub, [o](std::ostream& out, std::ostream& err) {
            const Scene scene = read_scene_file(o->scene);
            for (const auto& warning : scene.warnings) err << "specshade: warning: " << warning << "\n";
            check_output_directory("--report", o->report);
            if (!o->exr.empty()) check_output_directory("--exr", o->exr);
            if (!o->json.empty()) check_output_file("--json", o->json);
            const DisplaySettings display = display_settings(o->display, scene.levels);  // fails before rendering
            const SceneComparison c = compare_scene(scene, parse_rgb_lights(o->lights));
            create_output_directory(o->report, "report");
            write_report(o->report, o->scene, scene, c, *o, display);
            std::vector<std::string> exrs;
            if (!o->exr.empty()) {
              create_output_directory(o->exr, "EXR");
              exrs = write_exrs(o->exr, scene, c);
            }
            if (!o->json.empty()) write_file_atomically(o->json, comparison_metrics_json(c, scene, o->scene));
            out << (std::filesystem::path(o->report) / "index.html").string() << "\n";
            for (const std::string& exr : exrs) out << exr << "\n";
            const auto& st = c.total.absolute.statistics;
            const auto& ad = c.total.adapted.statistics;
            err << fmt::format("specshade compare: ΔE00 absolute mean {:.4g}, p95 {:.4g}, max {:.4g}, {:.2f} % of {} pixels "
                               "above 1; adapted mean {:.4g}, p95 {:.4g}, max {:.4g} (spectral vs rgb with {} lights)\n",
                               st.mean, st.p95, st.max, 100 * st.share_above_1, st.count, ad.mean, ad.p95, ad.max,
                               to_string(c.assumption));
          }};
}

}  // namespace specshade::cli
