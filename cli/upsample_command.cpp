// `specshade upsample (RGB_FILE | --rgb R,G,B) --space srgb --method jakob2019 -o spectra.csv`:
// linear RGB triples to reflectance spectra (spectral/upsampling/upsampling.hpp), written as
// the CSV `colour` reads (a wavelength column, one column per input, samples as columns).
// `specshade upsample --write-jakob-table SPACE OUT` fits the Jakob & Hanika table of SPACE
// and writes it as its data file (spectral/upsampling/jakob2019_table_file.hpp).
#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <set>

#include "cli/commands.hpp"
#include "cli/csv_output.hpp"
#include "cli/output_paths.hpp"
#include "spectral/ascii_case.hpp"
#include "spectral/errors.hpp"
#include "spectral/io/delimited_text.hpp"
#include "spectral/io/text_input.hpp"
#include "spectral/nearest_name.hpp"
#include "spectral/upsampling/jakob2019.hpp"
#include "spectral/upsampling/jakob2019_table_file.hpp"
#include "spectral/upsampling/upsampling.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace specshade::cli {

namespace {

struct UpsampleOptions {
  std::string rgb_file;
  std::vector<std::string> rgb;
  std::string space = "srgb";
  std::string method = "jakob2019";
  double interval_nm = 1.0;
  std::string output;
  std::vector<std::string> write_jakob_table;  // SPACE OUT
};

struct UpsampleInputs {
  std::vector<std::string> names;
  std::vector<Eigen::Vector3d> rgb;
};

// "R,G,B" as three finite numbers in [0, 1], or why not.
std::string upsample_parse_triple(const std::string& text, Eigen::Vector3d& rgb) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = text.find(',', begin);
    parts.push_back(text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (parts.size() != 3) return fmt::format("expected R,G,B (three numbers), got '{}'", text);
  for (int c = 0; c < 3; ++c) {
    const std::string_view token = trim_blanks(parts[static_cast<std::size_t>(c)]);
    const ParsedNumber number = parse_finite_number(token);
    if (!number.ok()) return number_problem_message(token, number.problem);
    if (number.value < 0.0 || number.value > 1.0)
      return fmt::format("linear RGB components must be in [0, 1], got {}", token);
    rgb[c] = number.value;
  }
  return {};
}

// RGB_FILE: CSV records name,r,g,b; an optional header whose first field is "name"; '#'
// comments and blank lines skipped. Throws ParseError(file, line, ...).
UpsampleInputs upsample_read_file(const std::string& path) {
  std::string text;
  const std::string source = path == "-" ? std::string("<stdin>") : path;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    if (std::cin.bad()) throw ParseError(source, 0, "read error");
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ParseError(source, 0, "cannot open the file");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw ParseError(source, 0, "read error");
  }
  DelimitedTextReader reader(text, ',');
  UpsampleInputs inputs;
  std::set<std::string> seen;
  std::vector<std::string_view> fields;
  bool first_record = true;
  for (;;) {
    std::string_view comment;
    while (reader.skip_blank_or_comment_line(comment)) {
    }
    if (!reader.next_record(fields, source)) break;
    const std::size_t line = reader.record_line();
    if (first_record && !fields.empty() && equals_ignoring_case(trim_blanks(fields[0]), "name")) {
      first_record = false;
      continue;
    }
    first_record = false;
    if (fields.size() != 4)
      throw ParseError(source, line, fmt::format("expected 4 fields name,r,g,b, found {}", fields.size()));
    const std::string name(trim_blanks(fields[0]));
    if (name.empty()) throw ParseError(source, line, "empty name");
    if (!seen.insert(name).second) throw ParseError(source, line, fmt::format("duplicate name '{}'", name));
    Eigen::Vector3d rgb;
    for (int c = 0; c < 3; ++c) {
      const std::string_view token = trim_blanks(fields[static_cast<std::size_t>(c) + 1]);
      const ParsedNumber number = parse_finite_number(token);
      if (!number.ok()) throw ParseError(source, line, number_problem_message(token, number.problem));
      if (number.value < 0.0 || number.value > 1.0)
        throw ParseError(source, line,
                         fmt::format("{}: linear RGB components must be in [0, 1], got {}", name, token));
      rgb[c] = number.value;
    }
    inputs.names.push_back(name);
    inputs.rgb.push_back(rgb);
  }
  if (inputs.rgb.empty()) throw ParseError(source, 0, "no RGB records (expected lines name,r,g,b)");
  return inputs;
}

UpsampleInputs upsample_inputs(const UpsampleOptions& o) {
  if (!o.rgb_file.empty()) return upsample_read_file(o.rgb_file);
  UpsampleInputs inputs;
  for (const std::string& text : o.rgb) {
    Eigen::Vector3d rgb;
    const std::string problem = upsample_parse_triple(text, rgb);
    if (!problem.empty()) throw InvalidArgument("--rgb: " + problem);  // checked at parse time already
    inputs.names.push_back(text);
    inputs.rgb.push_back(rgb);
  }
  return inputs;
}

// --write-jakob-table SPACE OUT: the table fitted here (not the shipped one), as its data file.
void write_jakob_table(const std::string& space_name, const std::string& path, std::ostream& err) {
  check_output_file("--write-jakob-table", path);
  const UpsamplingSpace& space = upsampling_space(ascii_lower(space_name));
  const auto start = std::chrono::steady_clock::now();
  const Jakob2019Table table(space, Jakob2019Options{});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_text_output(path, jakob2019_table_text(table), err);
  err << fmt::format("specshade: note: {}: the jakob2019 table of {} (3 x {}^3 nodes, fitted in {:.2f} s); the "
                     "library embeds it from data/{} at its next build\n",
                     path, space.name, table.options().resolution, seconds, jakob2019_table_path(space.name));
}

std::string upsample_csv(const MultiSpectralDistributions& spectra, const std::vector<double>& wavelengths_nm) {
  std::string text = "wavelength_nm";
  for (const std::string& label : spectra.labels()) text += "," + csv_field(label);
  text += "\n";
  std::vector<std::vector<double>> columns;
  for (std::size_t c = 0; c < spectra.channel_count(); ++c) columns.push_back(spectra.channel(c).sample(wavelengths_nm));
  for (std::size_t i = 0; i < wavelengths_nm.size(); ++i) {
    text += csv_number(wavelengths_nm[i]);
    for (const auto& column : columns) text += "," + csv_number(column[i]);
    text += "\n";
  }
  return text;
}

}  // namespace

Command add_upsample_command(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "upsample", "Reflectance spectra of linear RGB triples (spectral upsampling), as CSV that `colour` reads");
  auto o = std::make_shared<UpsampleOptions>();
  auto* file = sub->add_option("RGB_FILE", o->rgb_file, "CSV of name,r,g,b (linear RGB in [0, 1]; '-': standard input)");
  auto* rgb = sub->add_option("--rgb", o->rgb, "One linear RGB triple R,G,B in [0, 1] (repeatable)")
                  ->check(CLI::Validator(
                      [](std::string& value) {
                        Eigen::Vector3d parsed;
                        return upsample_parse_triple(value, parsed);
                      },
                      "R,G,B"));
  file->excludes(rgb);
  auto* table = sub->add_option("--write-jakob-table", o->write_jakob_table,
                                "Fit the jakob2019 coefficient table of SPACE and write it to OUT (its data file, "
                                "data/upsampling/jakob2019_SPACE.csv), instead of upsampling")
                    ->expected(2)
                    ->type_name("SPACE OUT")
                    ->check(CLI::IsMember(upsampling_space_names(), CLI::ignore_case).application_index(0));
  table->excludes(file)->excludes(rgb);
  sub->add_option("--space", o->space, "RGB colour space of the input")
      ->check(CLI::IsMember(upsampling_space_names(), CLI::ignore_case))
      ->capture_default_str();
  sub->add_option("--method", o->method, "Upsampling method: " + upsampling_method_names())
      ->check(CLI::IsMember({"jakob2019", "mallett2019", "smits1999"}, CLI::ignore_case))
      ->capture_default_str();
  sub->add_option("--interval", o->interval_nm, "Wavelength step of the output over 360-830 nm")
      ->check(CLI::IsMember({1.0, 2.0, 5.0, 10.0}))
      ->capture_default_str();
  sub->add_option("-o,--output", o->output, "Output CSV ('-' or none: standard output)");
  sub->callback([o] {
    if (o->rgb_file.empty() && o->rgb.empty() && o->write_jakob_table.empty())
      throw CLI::RequiredError("RGB_FILE, --rgb or --write-jakob-table");
  });
  return {sub, [o](std::ostream& out, std::ostream& err) {
            if (!o->write_jakob_table.empty())
              return write_jakob_table(o->write_jakob_table[0], o->write_jakob_table[1], err);
            if (!o->output.empty() && !is_standard_output(o->output)) check_output_file("--output", o->output);
            const UpsampleInputs inputs = upsample_inputs(*o);
            const UpsamplingMethod method = parse_upsampling_method(o->method);
            const std::string space = ascii_lower(o->space);
            const MultiSpectralDistributions spectra = rgb_to_spectra(inputs.rgb, space, method, inputs.names);
            const SpectralShape shape{kUpsamplingShape.start_nm, kUpsamplingShape.end_nm, o->interval_nm};
            write_text_output(o->output, upsample_csv(spectra, shape.wavelengths_nm()), out);
          }};
}

}  // namespace specshade::cli
