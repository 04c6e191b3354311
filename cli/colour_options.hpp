#pragma once
// The options that say how measured spectra become colours, shared by `colour` and
// `delta-e`: illuminants (one or several), observer, tristimulus method, interval, range, RGB
// space, chromatic adaptation, emissive samples; and how sample files are read (--layout,
// --scale).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli/spectral_inputs.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade::cli {

struct ColourOptions {
  std::vector<std::string> illuminants{"D65"};  // --illuminant D65,A,F11
  std::string illuminant_column;
  std::string observer = "cie1931-2";
  std::string method = "astm-e308";
  double interval_nm = 5.0;
  std::string range = "360-780";
  std::string space = "srgb";
  std::string adaptation = "none";
  bool emissive = false;
  std::string layout = "auto";
  double scale = 0;  // 0: not given
};

// The tristimulus method's option is --method, or the name given (delta-e's --method is the
// colour difference formula).
void add_colour_options(CLI::App& command, ColourOptions& options, const std::string& method_option = "--method");

// The settings the options name. Throws InvalidArgument for a malformed --range or interval.
ColourSettings colour_settings(const ColourOptions& options);

// How to read sample files under these options (reflectances unless --emissive).
SampleReading sample_reading(const ColourOptions& options);

// One illuminant of the list, its diagnostics into `diagnostics`.
struct NamedIlluminant {
  std::string name;  // as given
  SpectralDistribution sd;
};
std::vector<NamedIlluminant> load_illuminants(const ColourOptions& options, InputDiagnostics& diagnostics);

// "# key: value" lines naming the settings, for the top of CSV output.
std::string settings_comment_lines(const ColourOptions& options, const ColourSettings& settings);

// Notes for samples whose data do not cover the range of the settings: how they were extended.
void note_range_extension(const MultiSpectralDistributions& samples, const std::string& source, const ColourSettings& settings,
                          InputDiagnostics& diagnostics);

}  // namespace specshade::cli
