#include "cli/colour_options.hpp"

#include <fmt/format.h>

#include <charconv>

#include "spectral/ascii_case.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/colour/chromatic_adaptation.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

namespace {

std::pair<double, double> parse_range(const std::string& text) {
  const auto fail = [&text] { return InvalidArgument("--range: expected START-END in nm (e.g. 360-780), got '" + text + "'"); };
  const auto dash = text.find('-', 1);
  if (dash == std::string::npos) throw fail();
  auto number = [&](std::string_view s) {
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) throw fail();
    return v;
  };
  const double start = number(std::string_view(text).substr(0, dash));
  const double end = number(std::string_view(text).substr(dash + 1));
  if (!(start < end)) throw InvalidArgument("--range: START must be below END, got '" + text + "'");
  return {start, end};
}

// A CLI11 check by the library's own parser (which accepts aliases and any case, and names the
// nearest valid name in its error).
template <class Parse>
CLI::Validator parsed_by(Parse parse, const std::string& what) {
  return CLI::Validator(
      [parse](std::string& value) {
        try {
          parse(value);
          return std::string();
        } catch (const InvalidArgument& e) {
          return std::string(e.what());
        }
      },
      what);
}

}  // namespace

void add_colour_options(CLI::App& sub, ColourOptions& o, const std::string& method_option) {
  sub.add_option("--illuminant", o.illuminants,
                 "A, C, D50, D55, D65, D75, E, F1..F12 (or FL1..FL12), FL3.1..FL3.15, LED-B1.., D<kelvin>, BB<kelvin>, "
                 "or a file; several separated by commas give a row per sample and illuminant")
      ->delimiter(',')
      ->allow_extra_args(false)  // one word per --illuminant: the files follow
      ->capture_default_str();
  sub.add_option("--illuminant-column", o.illuminant_column, "Column of an illuminant file with several");
  sub.add_option("--observer", o.observer, "cie1931-2 (also 2, 1931_2) or cie1964-10 (also 10, 1964_10)")
      ->check(parsed_by([](const std::string& s) { parse_observer(s); }, "OBSERVER"))
      ->capture_default_str();
  sub.add_option(method_option, o.method, "Tristimulus method: astm-e308 or integration")
      ->check(parsed_by([](const std::string& s) { parse_tristimulus_method(s); }, "METHOD"))
      ->capture_default_str();
  sub.add_option("--interval", o.interval_nm, "Interval in nm (astm-e308: 1, 5, 10 or 20)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_option("--range", o.range, "Wavelength range START-END in nm")->capture_default_str();
  sub.add_option("--space", o.space, "RGB space: cie-rgb, srgb, rec709, display-p3, rec2020, acescg, aces2065-1, xyz")
      ->check(CLI::IsMember(rgb_colour_space_names(), CLI::ignore_case))
      ->capture_default_str();
  sub.add_option("--adaptation", o.adaptation,
                 "Chromatic adaptation to the space's white: none, xyz-scaling, von-kries, bradford, cat02")
      ->check(parsed_by([](const std::string& s) { parse_chromatic_adaptation(s); }, "ADAPTATION"))
      ->capture_default_str();
  sub.add_flag("--emissive", o.emissive, "Samples are light sources: normalise each to its own Y = 100");
  sub.add_option("--layout", o.layout, "CSV layout: auto (from the header), rows (a sample per row) or columns")
      ->check(CLI::IsMember({"auto", "rows", "columns"}))
      ->capture_default_str();
  sub.add_option("--scale", o.scale,
                 "Multiply every sample value by FACTOR (0.01 for percent; default: reflectances that look like "
                 "percent are divided by 100, with a note)")
      ->check(CLI::PositiveNumber);
}

ColourSettings colour_settings(const ColourOptions& o) {
  ColourSettings settings;
  settings.observer = parse_observer(o.observer);
  settings.method = parse_tristimulus_method(o.method);
  const auto [start, end] = parse_range(o.range);
  settings.shape = SpectralShape{start, end, o.interval_nm};
  settings.shape.validate();
  settings.space = ascii_lower(o.space);
  settings.adaptation = parse_chromatic_adaptation(o.adaptation);
  settings.emissive = o.emissive;
  return settings;
}

SampleReading sample_reading(const ColourOptions& o) {
  SampleReading reading;
  reading.reflectances = !o.emissive;
  if (o.scale > 0) reading.scale = o.scale;
  reading.layout = parse_spectral_csv_layout(o.layout);
  return reading;
}

std::vector<NamedIlluminant> load_illuminants(const ColourOptions& o, InputDiagnostics& diagnostics) {
  if (o.illuminants.empty()) throw InvalidArgument("--illuminant: no illuminant given");
  std::vector<NamedIlluminant> lights;
  for (const auto& name : o.illuminants) lights.push_back({name, load_illuminant(name, o.illuminant_column, &diagnostics)});
  return lights;
}

std::string settings_comment_lines(const ColourOptions& o, const ColourSettings& s) {
  std::string illuminants;
  for (const auto& name : o.illuminants) illuminants.append(illuminants.empty() ? "" : ",").append(name);
  return fmt::format(
      "# illuminant: {}\n# observer: {}\n# method: {}\n# interval_nm: {:g}\n# range_nm: {:g}-{:g}\n# space: {}\n"
      "# adaptation: {}\n# emissive: {}\n# XYZ: perfect diffuser Y = 100{}; RGB: linear, Y = 1\n",
      illuminants, to_string(s.observer), to_string(s.method), s.shape.interval_nm, s.shape.start_nm, s.shape.end_nm,
      s.space, to_string(s.adaptation), s.emissive ? "true" : "false", s.emissive ? " (each source its own)" : "");
}

void note_range_extension(const MultiSpectralDistributions& samples, const std::string& source, const ColourSettings& settings,
                          InputDiagnostics& diagnostics) {
  const double first = samples.wavelengths_nm().front(), last = samples.wavelengths_nm().back();
  if (first <= settings.shape.start_nm && last >= settings.shape.end_nm) return;
  const bool zero = samples.extrapolation() == Extrapolation::Zero;
  diagnostics.notes.push_back(fmt::format(
      "{}: the data cover {:g}-{:g} nm; extended to {:g}-{:g} nm {}", source, first, last,
      std::min(first, settings.shape.start_nm), std::max(last, settings.shape.end_nm),
      zero ? "with zeros (the file's extrapolation: zero)"
           : "by repeating the end values (constant extrapolation, CIE 167:2005)"));
}

}  // namespace specshade::cli
