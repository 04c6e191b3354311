// `specshade plot FILE... -o OUT.svg|OUT.html [--chromaticity[=xy|uv|both]] [--illuminant NAME]
// [--emissive]`: the spectra of the samples (reflectance factors, or relative spectral power
// with --emissive, each light scaled to peak 1) with a legend of their names and, with
// --chromaticity, the CIE 1931 xy and / or CIE 1976 u'v' diagram (report/chromaticity_diagram.hpp)
// with the samples' chromaticities: reflectances under --illuminant, lights their own, CIE 1931
// 2° observer, 360-830 nm at 1 nm by summation (CIE 015:2018 §7). An .svg holds the panels in
// one image, a .png the same image rasterised (report/svg_raster.hpp) at twice its size; an
// .html page holds them and a table of x, y, u', v' (and CCT, Duv of lights).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <vector>

#include "cli/commands.hpp"
#include "cli/output_paths.hpp"
#include "cli/spectral_inputs.hpp"
#include "image/atomic_write.hpp"
#include "report/chromaticity_diagram.hpp"
#include "report/html_report.hpp"
#include "report/spectra_plot.hpp"
#include "report/svg_raster.hpp"
#include "report/svg_plot.hpp"
#include "spectral/ascii_case.hpp"
#include "spectral/colour/cct.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

namespace {

struct PlotCommandOptions {
  std::vector<std::string> files;
  std::string output;
  std::string chromaticity;  // empty: no diagram; xy, uv or both
  std::string illuminant = "D65";
  std::string illuminant_column;
  bool emissive = false;
};

CLI::Validator plot_output_name() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        if (std::filesystem::is_directory(path)) return {};  // refused by check_output_file, with its message
        const std::string e = lower_case_extension(path);
        if (e == ".svg" || e == ".html" || e == ".htm" || e == ".png") return {};
        return "expected OUT.svg, OUT.png or OUT.html, got " + path;
      },
      "");
}

std::string plot_sources_text(const std::vector<std::string>& files) {
  std::string text;
  for (const auto& f : files) text += (text.empty() ? "" : ", ") + std::filesystem::path(f).filename().string();
  return text;
}

// Legend names: load_samples prefixes labels with their source ("DIR/F5.sp:1") when there
// are several; the file name alone says as much here, and a file's only sample is its name.
std::vector<std::string> plot_labels(const MultiSpectralDistributions& samples, const std::vector<std::string>& sources) {
  std::vector<std::string> labels = samples.labels();
  if (sources.size() < 2) return labels;
  for (const std::string& source : sources) {
    const std::string prefix = source + ":";
    const std::string name = std::filesystem::path(source).filename().string();
    const auto from_source = [&](const std::string& label) { return label.rfind(prefix, 0) == 0; };
    const auto count = std::count_if(labels.begin(), labels.end(), from_source);
    for (std::string& label : labels)
      if (from_source(label)) label = count == 1 ? name : name + ":" + label.substr(prefix.size());
  }
  return labels;
}

}  // namespace

Command add_plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotCommandOptions>();
  auto* sub = app.add_subcommand("plot", "Plot spectra and, with --chromaticity, CIE chromaticity diagrams (SVG or HTML)");
  std::string builtin;
  for (const auto& name : builtin_sample_set_names()) builtin += (builtin.empty() ? "" : ", ") + name;
  sub->add_option("FILE", o->files, "Spectral files (CSV, CGATS .sp/.ti3, CxF) or built-in sets: " + builtin)->required();
  sub->add_option("-o,--output", o->output,
                  "OUT.svg (the panels in one image), OUT.png (that image rasterised at twice its size) or OUT.html "
                  "(the panels and a table of chromaticities)")
      ->required()
      ->check(plot_output_name());
  sub->add_flag("--chromaticity{xy}", o->chromaticity,
                "Add chromaticity diagrams: --chromaticity or --chromaticity=xy (CIE 1931 x, y), --chromaticity=uv "
                "(CIE 1976 u', v') or --chromaticity=both (with '=': a separate word is read as a FILE)")
      ->check(CLI::IsMember({"xy", "uv", "both"}));
  auto* illuminant =
      sub->add_option("--illuminant", o->illuminant,
                      "Reflectances: the illuminant of their chromaticities (A, C, D50, D65, F1..F12, D<kelvin>, "
                      "BB<kelvin>, ... or a file)")
          ->capture_default_str();
  sub->add_option("--illuminant-column", o->illuminant_column, "Column of an illuminant file with several");
  sub->add_flag("--emissive", o->emissive, "Samples are light sources: relative spectral power, their own chromaticity");
  return {sub, [o, illuminant](std::ostream& out, std::ostream& err) {
            check_output_file("-o", o->output);
            if (!o->chromaticity.empty())
              for (const std::string& file : o->files)
                if ((file == "xy" || file == "uv" || file == "both") && !std::filesystem::exists(file))
                  throw InvalidArgument("'" + file + "' was read as a FILE: write --chromaticity=" + file);
            if (o->emissive && illuminant->count() > 0)
              throw InvalidArgument("--illuminant applies to reflectances, not to light sources (--emissive)");
            InputDiagnostics diagnostics;
            std::optional<SpectralDistribution> light;
            if (!o->emissive) light = load_illuminant(o->illuminant, o->illuminant_column, &diagnostics);
            SampleReading reading;
            reading.reflectances = !o->emissive;
            const MultiSpectralDistributions samples = load_samples(o->files, reading, diagnostics);
            const std::vector<std::string> labels = plot_labels(samples, o->files);
            print_diagnostics(err, diagnostics);
            if (samples.channel_count() > kSpectraPlotLegendMax)
              err << "specshade plot: " << samples.channel_count() << " samples: the spectra are drawn without a legend\n";

            const std::vector<ChromaticitySample> points = spectra_chromaticities(samples, labels, light);
            std::optional<ChromaticitySample> white;
            const std::string illuminant_name = std::filesystem::exists(o->illuminant)
                                                    ? std::filesystem::path(o->illuminant).stem().string()
                                                    : o->illuminant;
            if (light) white = illuminant_white(*light, illuminant_name);

            std::vector<std::string> panels{spectra_svg_plot(samples, labels, o->emissive)};
            std::vector<ChromaticityDiagram> diagrams;
            if (o->chromaticity == "xy" || o->chromaticity == "both") diagrams.push_back(ChromaticityDiagram::CIE1931_xy);
            if (o->chromaticity == "uv" || o->chromaticity == "both") diagrams.push_back(ChromaticityDiagram::CIE1976_uv);
            ChromaticityDiagramStyle style;
            style.white = white;
            for (ChromaticityDiagram d : diagrams) panels.push_back(svg_chromaticity_diagram(points, d, style));

            const std::string extension = lower_case_extension(o->output);
            const std::string image = panels.size() == 1 ? panels.front() : svg_grid(panels, 2);
            if (extension == ".svg") {
              write_file_atomically(o->output, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + image);
            } else if (extension == ".png") {
              const std::vector<std::uint8_t> png = display_image_png(rasterise_svg_plot(image, 2));
              write_file_atomically(o->output, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
            } else {
              HtmlReport report("specshade plot: " + plot_sources_text(o->files));
              report.add_paragraph(
                  o->emissive ? std::string("Light sources: relative spectral power (each scaled to its peak) and their "
                                            "chromaticities, CIE 1931 2° observer, 360–830 nm at 1 nm.")
                              : "Reflectances: spectral reflectance factors and their chromaticities under " +
                                    illuminant_name +
                                    ", CIE 1931 2° observer, 360–830 nm at 1 nm.");
              for (const auto& panel : panels) report.add_svg(panel);
              std::vector<std::string> header{"sample", "x", "y", "u′", "v′"};
              if (o->emissive) header.insert(header.end(), {"CCT (K)", "Duv"});
              std::vector<std::vector<std::string>> rows;
              std::vector<ChromaticitySample> table = points;
              if (white) table.push_back({white->label, white->xy, {}});
              for (const auto& p : table) {
                const Eigen::Vector2d uv = xy_to_Luv_uv(p.xy);
                std::vector<std::string> row{p.label, fmt::format("{:.4f}", p.xy.x()), fmt::format("{:.4f}", p.xy.y()),
                                             fmt::format("{:.4f}", uv.x()), fmt::format("{:.4f}", uv.y())};
                if (o->emissive) {
                  const CorrelatedColourTemperature cct = xy_to_CCT(p.xy);
                  row.push_back(fmt::format("{:.0f}", cct.cct_kelvin));
                  row.push_back(fmt::format("{:.4f}", cct.Duv));
                }
                rows.push_back(std::move(row));
              }
              report.add_heading("Chromaticities");
              report.add_table(std::move(header), std::move(rows));
              report.write(o->output);
            }
            out << o->output << "\n";
          }};
}

}  // namespace specshade::cli
