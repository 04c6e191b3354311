// `specshade colour`: colours of measured spectra (XYZ, xy, L*a*b*, linear RGB).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/colour_options.hpp"
#include "cli/commands.hpp"
#include "cli/csv_output.hpp"
#include "cli/output_paths.hpp"
#include "cli/spectral_inputs.hpp"
#include "report/chromaticity_diagram.hpp"
#include "report/html_report.hpp"
#include "report/spectra_plot.hpp"
#include "spectral/errors.hpp"
#include "spectral/io/cgats_writer.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade::cli {

namespace {

struct ColourCommandOptions {
  ColourOptions colour;
  std::string format = "csv";
  std::string output;
  std::string report;
  std::vector<std::string> files;
};

// The colours of every sample under one illuminant.
struct ColoursUnder {
  std::string illuminant;
  Eigen::Vector3d white_XYZ;
  std::vector<SampleColour> colours;
};


// Rows sample by sample, each under every illuminant in the order given.
std::string to_csv(const std::vector<ColoursUnder>& results, const std::string& settings_lines) {
  std::string out = settings_lines + "sample,illuminant,X,Y,Z,x,y,L,a,b,R,G,B,out_of_gamut\n";
  for (std::size_t i = 0; i < results.front().colours.size(); ++i)
    for (const auto& under : results) {
      const SampleColour& c = under.colours[i];
      out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(c.sample), csv_field(under.illuminant),
                         csv_number(c.XYZ.x()), csv_number(c.XYZ.y()), csv_number(c.XYZ.z()), csv_number(c.xy.x()),
                         csv_number(c.xy.y()), csv_number(c.Lab.x()), csv_number(c.Lab.y()), csv_number(c.Lab.z()),
                         csv_number(c.RGB.x()), csv_number(c.RGB.y()), csv_number(c.RGB.z()), c.out_of_gamut ? 1 : 0);
    }
  return out;
}

// The samples' spectra as ArgyllCMS writes a .ti3 (spec2cie's layout), with XYZ_X ... LAB_B
// and the linear RGB appended, so that Argyll's tools read them. One illuminant.
std::string to_cgats(const MultiSpectralDistributions& samples, const ColoursUnder& under, const ColourSettings& s) {
  SpectralCgatsOptions options;
  options.descriptor = "specshade colour: " + under.illuminant + ", " + to_string(s.observer) + ", " + to_string(s.method);
  options.keywords = {{"DEVICE_CLASS", "OUTPUT"}, {"INSTRUMENT_TYPE_SPECTRAL", "YES"}};
  const auto field = [&](const std::string& name, auto value_of) {
    CgatsComputedField f{name, {}};
    for (const auto& c : under.colours) f.values.push_back(value_of(c));
    options.computed_fields.push_back(std::move(f));
  };
  field("XYZ_X", [](const SampleColour& c) { return c.XYZ.x(); });
  field("XYZ_Y", [](const SampleColour& c) { return c.XYZ.y(); });
  field("XYZ_Z", [](const SampleColour& c) { return c.XYZ.z(); });
  field("LAB_L", [](const SampleColour& c) { return c.Lab.x(); });
  field("LAB_A", [](const SampleColour& c) { return c.Lab.y(); });
  field("LAB_B", [](const SampleColour& c) { return c.Lab.z(); });
  field("RGB_R", [](const SampleColour& c) { return c.RGB.x(); });
  field("RGB_G", [](const SampleColour& c) { return c.RGB.y(); });
  field("RGB_B", [](const SampleColour& c) { return c.RGB.z(); });
  const auto grid = samples.shape() ? samples : samples.aligned({std::ceil(samples.wavelengths_nm().front()),
                                                                  std::floor(samples.wavelengths_nm().back()), 1.0});
  return cgats_text(spectral_cgats_table(grid, options));
}

std::string to_json(const std::vector<ColoursUnder>& results, const ColourSettings& s) {
  using nlohmann::json;
  json illuminants = json::array();
  for (const auto& under : results)
    illuminants.push_back({{"name", under.illuminant},
                           {"white_XYZ", {under.white_XYZ.x(), under.white_XYZ.y(), under.white_XYZ.z()}}});
  json settings{{"illuminants", illuminants},
                {"observer", to_string(s.observer)},
                {"method", to_string(s.method)},
                {"interval_nm", s.shape.interval_nm},
                {"range_nm", {s.shape.start_nm, s.shape.end_nm}},
                {"space", s.space},
                {"adaptation", to_string(s.adaptation)},
                {"emissive", s.emissive}};
  json samples = json::array();
  for (std::size_t i = 0; i < results.front().colours.size(); ++i)
    for (const auto& under : results) {
      const SampleColour& c = under.colours[i];
      samples.push_back({{"sample", c.sample},
                         {"illuminant", under.illuminant},
                         {"XYZ", {c.XYZ.x(), c.XYZ.y(), c.XYZ.z()}},
                         {"xy", {c.xy.x(), c.xy.y()}},
                         {"Lab", {c.Lab.x(), c.Lab.y(), c.Lab.z()}},
                         {"RGB", {c.RGB.x(), c.RGB.y(), c.RGB.z()}},
                         {"out_of_gamut", c.out_of_gamut}});
    }
  return json{{"settings", settings}, {"samples", samples}}.dump(2) + "\n";
}

// DIR/index.html: the spectra, their chromaticities under the first illuminant and the table.
void write_colour_report(const std::string& directory, const std::vector<std::string>& sources,
                         const MultiSpectralDistributions& samples, const std::vector<NamedIlluminant>& lights,
                         const std::vector<ColoursUnder>& results, const ColourSettings& s) {
  std::string source_names;
  for (const auto& source : sources) source_names.append(source_names.empty() ? "" : ", ").append(source);
  HtmlReport report("specshade colour: " + source_names);
  std::string illuminants;
  for (const auto& light : lights) illuminants.append(illuminants.empty() ? "" : ", ").append(light.name);
  report.add_paragraph(fmt::format("{} samples under {}; {}, {}, {:g}-{:g} nm at {:g} nm; RGB linear {}, adaptation {}.",
                                   samples.channel_count(), illuminants, to_string(s.observer), to_string(s.method),
                                   s.shape.start_nm, s.shape.end_nm, s.shape.interval_nm, s.space, to_string(s.adaptation)));
  report.add_svg(spectra_svg_plot(samples, samples.labels(), s.emissive));
  std::optional<SpectralDistribution> light;
  if (!s.emissive) light = lights.front().sd;
  ChromaticityDiagramStyle style;
  if (light) style.white = illuminant_white(*light, lights.front().name);
  report.add_paragraph(s.emissive ? std::string("Chromaticities of the light sources (CIE 1931 2°, 360-830 nm at 1 nm).")
                                  : "Chromaticities under " + lights.front().name +
                                        " (CIE 1931 2°, 360-830 nm at 1 nm; the table uses the settings above).");
  report.add_svg(svg_chromaticity_diagram(spectra_chromaticities(samples, samples.labels(), light),
                                          ChromaticityDiagram::CIE1931_xy, style));
  const auto f = [](double v) { return fmt::format("{:.4f}", v); };
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < results.front().colours.size(); ++i)
    for (const auto& under : results) {
      const SampleColour& c = under.colours[i];
      rows.push_back({c.sample, under.illuminant, f(c.XYZ.x()), f(c.XYZ.y()), f(c.XYZ.z()), f(c.xy.x()), f(c.xy.y()),
                      f(c.Lab.x()), f(c.Lab.y()), f(c.Lab.z()), f(c.RGB.x()), f(c.RGB.y()), f(c.RGB.z()),
                      c.out_of_gamut ? "yes" : ""});
    }
  report.add_heading("Colours");
  report.add_table({"sample", "illuminant", "X", "Y", "Z", "x", "y", "L*", "a*", "b*", "R", "G", "B", "out of gamut"},
                   std::move(rows));
  report.write((std::filesystem::path(directory) / "index.html").string());
}

}  // namespace

Command add_colour_command(CLI::App& app) {
  auto o = std::make_shared<ColourCommandOptions>();
  auto* sub = app.add_subcommand("colour", "Colours (XYZ, xy, L*a*b*, linear RGB) of measured spectra");
  sub->alias("color");
  add_colour_options(*sub, o->colour);
  sub->add_option("--format", o->format, "csv, json or cgats (the spectra with XYZ_X ... LAB_B appended, as ArgyllCMS spec2cie)")
      ->check(CLI::IsMember({"csv", "json", "cgats"}))
      ->capture_default_str();
  sub->add_option("-o,--output", o->output, "Write to this file (atomically; '-' or none: standard output)");
  sub->add_option("--report", o->report,
                  "Also write DIR/index.html: the spectra, their xy diagram and the table (self-contained HTML)");
  sub->add_option("FILE", o->files,
                  "Spectral files (CSV in either layout, CGATS .sp/.ti3, CxF3), '-' for standard input, or a built-in "
                  "set: colorchecker, colorchecker-ohta, cri-tcs, cie224-ces (default: colorchecker)");
  return {sub, [o](std::ostream& out, std::ostream& err) {
            check_output_file("-o", o->output.empty() ? "-" : o->output);
            if (!o->report.empty()) check_output_directory("--report", o->report);
            const ColourSettings settings = colour_settings(o->colour);
            InputDiagnostics diagnostics;
            const auto lights = load_illuminants(o->colour, diagnostics);
            std::vector<ColourCalculator> calculators;
            for (const auto& light : lights) calculators.emplace_back(light.sd, settings);
            const std::vector<std::string> sources = o->files.empty() ? std::vector<std::string>{"colorchecker"} : o->files;
            const MultiSpectralDistributions samples = load_samples(sources, sample_reading(o->colour), diagnostics);
            std::string source_names;
            for (const auto& source : sources) source_names.append(source_names.empty() ? "" : ", ").append(source);
            note_range_extension(samples, source_names, settings, diagnostics);
            print_diagnostics(err, diagnostics);
            std::vector<ColoursUnder> results;
            for (std::size_t i = 0; i < lights.size(); ++i)
              results.push_back({lights[i].name, calculators[i].white_XYZ(), calculators[i].colours(samples)});
            if (o->format == "cgats" && results.size() != 1)
              throw InvalidArgument("--format cgats: one illuminant per file (a CGATS table has one XYZ_X column)");
            const std::string text = o->format == "json"    ? to_json(results, settings)
                                     : o->format == "cgats" ? to_cgats(samples, results.front(), settings)
                                                            : to_csv(results, settings_comment_lines(o->colour, settings));
            write_text_output(o->output, text, out);
            if (!o->report.empty()) {
              create_output_directory(o->report, "report");
              write_colour_report(o->report, sources, samples, lights, results, settings);
            }
          }};
}

}  // namespace specshade::cli
