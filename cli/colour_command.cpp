// `specshade colour`: colours of measured spectra (XYZ, xy, L*a*b*, linear RGB).
#include <fmt/format.h>

#include <charconv>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "image/atomic_write.hpp"
#include "cli/commands.hpp"
#include "cli/output_paths.hpp"
#include "cli/spectral_inputs.hpp"
#include "spectral/errors.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade::cli {

namespace {

struct ColourOptions {
  std::string illuminant = "D65";
  std::string illuminant_column;
  std::string observer = "cie1931-2";
  std::string method = "astm-e308";
  double interval_nm = 5.0;
  std::string range = "360-780";
  std::string space = "srgb";
  std::string adaptation = "none";
  bool emissive = false;
  std::string format = "csv";
  std::string output;
  std::vector<std::string> files;
};

std::pair<double, double> parse_range(const std::string& text) {
  const auto dash = text.find('-', 1);
  auto number = [&](std::string_view s) {
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty())
      throw InvalidArgument("--range: expected START-END in nm (e.g. 360-780), got '" + text + "'");
    return v;
  };
  if (dash == std::string::npos) throw InvalidArgument("--range: expected START-END in nm (e.g. 360-780), got '" + text + "'");
  const double start = number(std::string_view(text).substr(0, dash));
  const double end = number(std::string_view(text).substr(dash + 1));
  if (!(start < end)) throw InvalidArgument("--range: START must be below END, got '" + text + "'");
  return {start, end};
}

std::string csv_number(double v) { return fmt::format("{:.10g}", v); }

std::string to_csv(const std::vector<SampleColour>& colours) {
  std::string out = "sample,X,Y,Z,x,y,L,a,b,R,G,B,out_of_gamut\n";
  for (const auto& c : colours) {
    std::string name = c.sample;
    if (name.find_first_of(",\"") != std::string::npos) {
      std::string quoted = "\"";
      for (char ch : name) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      name = quoted + "\"";
    }
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", name, csv_number(c.XYZ.x()), csv_number(c.XYZ.y()),
                       csv_number(c.XYZ.z()), csv_number(c.xy.x()), csv_number(c.xy.y()), csv_number(c.Lab.x()), csv_number(c.Lab.y()),
                       csv_number(c.Lab.z()), csv_number(c.RGB.x()), csv_number(c.RGB.y()), csv_number(c.RGB.z()),
                       c.out_of_gamut ? 1 : 0);
  }
  return out;
}

std::string to_json(const std::vector<SampleColour>& colours, const ColourOptions& o, const ColourCalculator& calc) {
  using nlohmann::json;
  const auto& s = calc.settings();
  json settings{{"illuminant", o.illuminant},
                {"observer", to_string(s.observer)},
                {"method", to_string(s.method)},
                {"interval_nm", s.shape.interval_nm},
                {"range_nm", {s.shape.start_nm, s.shape.end_nm}},
                {"space", s.space},
                {"adaptation", to_string(s.adaptation)},
                {"emissive", s.emissive},
                {"white_XYZ", {calc.white_XYZ().x(), calc.white_XYZ().y(), calc.white_XYZ().z()}}};
  json samples = json::array();
  for (const auto& c : colours)
    samples.push_back({{"sample", c.sample},
                       {"XYZ", {c.XYZ.x(), c.XYZ.y(), c.XYZ.z()}},
                       {"xy", {c.xy.x(), c.xy.y()}},
                       {"Lab", {c.Lab.x(), c.Lab.y(), c.Lab.z()}},
                       {"RGB", {c.RGB.x(), c.RGB.y(), c.RGB.z()}},
                       {"out_of_gamut", c.out_of_gamut}});
  return json{{"settings", settings}, {"samples", samples}}.dump(2) + "\n";
}

}  // namespace

Command add_colour_command(CLI::App& app) {
  auto o = std::make_shared<ColourOptions>();
  auto* sub = app.add_subcommand("colour", "Colours (XYZ, xy, L*a*b*, linear RGB) of measured spectra");
  sub->alias("color");
  sub->add_option("--illuminant", o->illuminant,
                  "A, C, D50, D55, D65, D75, E, F1..F12, FL3.1..FL3.15, LED-B1.., D<kelvin>, BB<kelvin>, or a file")
      ->capture_default_str();
  sub->add_option("--illuminant-column", o->illuminant_column, "Column of an illuminant file with several");
  sub->add_option("--observer", o->observer, "cie1931-2 or cie1964-10")
      ->check(CLI::IsMember({"cie1931-2", "cie1964-10"}))
      ->capture_default_str();
  sub->add_option("--method", o->method, "astm-e308 or integration")
      ->check(CLI::IsMember({"astm-e308", "integration"}))
      ->capture_default_str();
  sub->add_option("--interval", o->interval_nm, "Interval in nm (astm-e308: 1, 5, 10 or 20)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--range", o->range, "Wavelength range START-END in nm")->capture_default_str();
  sub->add_option("--space", o->space, "RGB space: cie-rgb, srgb, rec709, display-p3, rec2020, acescg, aces2065-1, xyz")
      ->check(CLI::IsMember(rgb_colour_space_names()))
      ->capture_default_str();
  sub->add_option("--adaptation", o->adaptation, "Chromatic adaptation to the space's white: none, xyz-scaling, von-kries, bradford, cat02")
      ->check(CLI::IsMember({"none", "xyz-scaling", "von-kries", "bradford", "cat02"}))
      ->capture_default_str();
  sub->add_flag("--emissive", o->emissive, "Samples are light sources: normalise each to its own Y = 100");
  sub->add_option("--format", o->format, "csv or json")->check(CLI::IsMember({"csv", "json"}))->capture_default_str();
  sub->add_option("-o,--output", o->output, "Write to this file (atomically) instead of standard output");
  sub->add_option("FILE", o->files,
                  "Spectral files (CSV: wavelength_nm then one column per sample; CGATS .sp/.ti3) or a built-in set: "
                  "colorchecker, colorchecker-ohta, cri-tcs (default: colorchecker)");
  return {sub, [o](std::ostream& out, std::ostream& err) {
            if (!o->output.empty()) check_output_file("-o", o->output);
            ColourSettings settings;
            settings.observer = parse_observer(o->observer);
            settings.method = parse_tristimulus_method(o->method);
            const auto [start, end] = parse_range(o->range);
            settings.shape = SpectralShape{start, end, o->interval_nm};
            settings.shape.validate();
            settings.space = o->space;
            settings.adaptation = parse_chromatic_adaptation(o->adaptation);
            settings.emissive = o->emissive;
            std::vector<std::string> file_warnings;
            const auto light = load_illuminant(o->illuminant, o->illuminant_column, &file_warnings);
            const ColourCalculator calculator(light, settings);
            // Without --emissive the samples are reflectances: values outside [0, 1] warn.
            std::vector<std::string> warnings;
            const auto samples = load_samples(o->files.empty() ? std::vector<std::string>{"colorchecker"} : o->files,
                                              o->emissive ? nullptr : &warnings, &file_warnings);
            for (const auto& warning : file_warnings) err << "specshade: warning: " << warning << "\n";
            for (const auto& warning : warnings)
              err << "specshade: warning: " << warning << "; read as reflectances (use --emissive for light sources), "
                  << "used as given\n";
            const auto colours = calculator.colours(samples);
            const std::string text = o->format == "json" ? to_json(colours, *o, calculator) : to_csv(colours);
            if (o->output.empty()) out << text;
            else write_file_atomically(o->output, text);
          }};
}

}  // namespace specshade::cli
