#include "spectral/io/cgats_writer.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>

#include "spectral/errors.hpp"
#include "spectral/io/text_input.hpp"

namespace specshade {

namespace {

bool is_word_char(char c, bool allow_dot) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         (allow_dot && c == '.');
}

bool is_word(std::string_view s, bool allow_dot) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [&](char c) { return is_word_char(c, allow_dot); });
}

bool is_reserved(std::string_view s) {
  for (std::string_view word : {"BEGIN_DATA_FORMAT", "END_DATA_FORMAT", "BEGIN_DATA", "END_DATA", "NUMBER_OF_FIELDS",
                                "NUMBER_OF_SETS", "KEYWORD"})
    if (s == word) return true;
  return false;
}

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& list, std::string_view s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// "text" with each '"' doubled; a line break cannot be written in a CGATS string.
std::string quoted(std::string_view text, std::string_view what) {
  if (text.find_first_of("\r\n") != std::string_view::npos)
    throw InvalidArgument("CGATS writer: " + std::string(what) + " contains a line break; expected one line of text");
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string number_text(double value, std::string_view what) {
  if (!std::isfinite(value))
    throw InvalidArgument("CGATS writer: " + std::string(what) + " is " + fmt::format("{}", value) +
                          "; expected a finite number");
  return fmt::format("{}", value);
}

// A keyword number as Argyll writes it ("%f": "380.000000"), unless that changes its value.
std::string keyword_number(double value) {
  std::string fixed = fmt::format("{:.6f}", value);
  const ParsedNumber back = parse_finite_number(fixed);
  return back.ok() && back.value == value ? fixed : fmt::format("{}", value);
}

void check(const CgatsTable& table) {
  if (!is_word(table.identifier, true))
    throw InvalidArgument("CGATS writer: identifier '" + table.identifier +
                          "'; expected letters, digits, '_' or '.' (e.g. CTI3, CGATS.17)");
  std::set<std::string_view> keywords;
  for (const auto& [name, value] : table.keywords) {
    if (!is_word(name, false) || is_reserved(name))
      throw InvalidArgument("CGATS writer: keyword '" + name +
                            "'; expected letters, digits and '_', not a CGATS structure word");
    if (!keywords.insert(name).second)
      throw InvalidArgument("CGATS writer: keyword '" + name + "' given twice; expected each once");
    (void)quoted(value, "the value of keyword " + name);
  }
  if (table.field_names.empty()) throw InvalidArgument("CGATS writer: no fields; expected at least one field name");
  std::set<std::string_view> fields;
  for (const std::string& name : table.field_names) {
    if (!is_word(name, true) || is_reserved(name))
      throw InvalidArgument("CGATS writer: field name '" + name +
                            "'; expected letters, digits, '_' and '.', not a CGATS structure word");
    if (!fields.insert(name).second)
      throw InvalidArgument("CGATS writer: field '" + name + "' given twice; expected distinct field names");
  }
  for (std::size_t r = 0; r < table.rows.size(); ++r)
    if (table.rows[r].size() != table.field_names.size())
      throw InvalidArgument("CGATS writer: set " + std::to_string(r + 1) + " has " +
                            std::to_string(table.rows[r].size()) + " values; expected " +
                            std::to_string(table.field_names.size()) + ", one per field");
}

}  // namespace

CgatsTable spectral_cgats_table(const MultiSpectralDistributions& samples, const SpectralCgatsOptions& options) {
  const auto shape = samples.shape();
  if (!shape || samples.size() < 2)
    throw InvalidArgument(
        "CGATS writer: the spectra are not on a uniform grid of at least two wavelengths; expected one "
        "(resample them with aligned())");
  if (!(options.spectral_norm > 0) || !std::isfinite(options.spectral_norm))
    throw InvalidArgument("CGATS writer: SPECTRAL_NORM " + fmt::format("{}", options.spectral_norm) +
                          "; expected a positive finite number");
  const std::size_t samples_count = samples.channel_count();
  for (const CgatsComputedField& f : options.computed_fields)
    if (f.values.size() != samples_count)
      throw InvalidArgument("CGATS writer: computed field '" + f.name + "' has " + std::to_string(f.values.size()) +
                            " values; expected " + std::to_string(samples_count) + ", one per sample");

  CgatsTable table;
  table.identifier = options.identifier;
  const std::string descriptor = options.descriptor.empty() ? samples.name() : options.descriptor;
  if (!descriptor.empty()) table.keywords.emplace_back("DESCRIPTOR", descriptor);
  if (!options.originator.empty()) table.keywords.emplace_back("ORIGINATOR", options.originator);
  if (!options.created.empty()) table.keywords.emplace_back("CREATED", options.created);
  for (const auto& keyword : options.keywords) table.keywords.push_back(keyword);
  const auto& w = samples.wavelengths_nm();
  table.keywords.emplace_back("SPECTRAL_BANDS", std::to_string(w.size()));
  table.keywords.emplace_back("SPECTRAL_START_NM", keyword_number(w.front()));
  table.keywords.emplace_back("SPECTRAL_END_NM", keyword_number(w.back()));
  table.keywords.emplace_back("SPECTRAL_NORM", keyword_number(options.spectral_norm));

  table.field_names = {"SAMPLE_ID", "SAMPLE_NAME"};
  for (std::size_t i = 0; i < w.size(); ++i) {
    std::string name = fmt::format("SPEC_{:03d}", std::lround(w[i]));
    if (i > 0 && table.field_names.back() == name)
      throw InvalidArgument("CGATS writer: wavelengths " + fmt::format("{} and {}", w[i - 1], w[i]) +
                            " nm both round to field " + name +
                            "; expected an interval of at least 1 nm (Argyll names bands by integer nm)");
    table.field_names.push_back(std::move(name));
  }
  for (const CgatsComputedField& f : options.computed_fields) table.field_names.push_back(f.name);

  const auto& labels = samples.labels();
  table.rows.reserve(samples_count);
  for (std::size_t c = 0; c < samples_count; ++c) {
    std::vector<CgatsValue> row;
    row.reserve(table.field_names.size());
    row.emplace_back(static_cast<double>(c + 1));
    row.emplace_back(labels[c]);
    for (Eigen::Index r = 0; r < samples.values().rows(); ++r)
      row.emplace_back(samples.values()(r, static_cast<Eigen::Index>(c)) * options.spectral_norm);
    for (const CgatsComputedField& f : options.computed_fields) row.emplace_back(f.values[c]);
    table.rows.push_back(std::move(row));
  }
  return table;
}

void write_cgats(std::ostream& output, const CgatsTable& table) {
  check(table);
  std::string out = table.identifier + "\n\n";
  for (const auto& [name, value] : table.keywords) {
    if (!contains(kStandardCgatsKeywords, name)) out += "KEYWORD \"" + name + "\"\n";
    out += name + " " + quoted(value, "the value of keyword " + name) + "\n";
  }
  out += "\n";
  for (const std::string& name : table.field_names)
    if (!contains(kStandardCgatsFields, name)) out += "KEYWORD \"" + name + "\"\n";
  out += "NUMBER_OF_FIELDS " + std::to_string(table.field_names.size()) + "\nBEGIN_DATA_FORMAT\n";
  for (std::size_t i = 0; i < table.field_names.size(); ++i) out += (i ? " " : "") + table.field_names[i];
  out += "\nEND_DATA_FORMAT\n\nNUMBER_OF_SETS " + std::to_string(table.rows.size()) + "\nBEGIN_DATA\n";
  // The whole text first: a value that cannot be written throws before anything is output.
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    for (std::size_t i = 0; i < table.rows[r].size(); ++i) {
      if (i) out += ' ';
      const CgatsValue& v = table.rows[r][i];
      const auto what = [&] { return "set " + std::to_string(r + 1) + ", field " + table.field_names[i]; };
      out += std::holds_alternative<double>(v) ? number_text(std::get<double>(v), what())
                                                : quoted(std::get<std::string>(v), what());
    }
    out += '\n';
  }
  out += "END_DATA\n";
  output << out;
}

std::string cgats_text(const CgatsTable& table) {
  std::ostringstream out;
  write_cgats(out, table);
  return std::move(out).str();
}

void write_cgats_file(const std::string& path, const CgatsTable& table) {
  const std::string text = cgats_text(table);  // invalid tables throw before the file is created
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(path + ": cannot open file for writing");
  out << text;
  out.flush();
  if (!out) throw Error(path + ": write error");
}

}  // namespace specshade
