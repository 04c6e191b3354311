#include "spectral/io/csv_reader.hpp"

#include <fmt/format.h>
#include <sstream>
#include <vector>

#include "spectral/errors.hpp"
#include "spectral/io/text_input.hpp"

namespace specshade {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

std::vector<std::string_view> split(std::string_view line, char separator) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(separator, start);
    cells.push_back(trim(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return cells;
}

// Shortest form (%g): 3.8e-07 and 0.38, which std::to_string would print as 0.000000.
std::string format_number(double value) { return fmt::format("{:g}", value); }

char detect_separator(std::string_view header) {
  for (char c : {',', ';', '\t'})
    if (header.find(c) != std::string_view::npos) return c;
  return ',';
}

SpectralTable parse_spectral_csv(std::string_view text_with_bom, const std::string& source) {
  const std::string_view input = without_utf8_bom(text_with_bom);
  SpectralTable table;
  table.source = source;
  std::vector<std::string> labels;
  std::vector<double> wavelengths;
  std::vector<std::vector<double>> rows;
  char separator = ',';
  bool have_header = false;
  std::size_t line_number = 0;
  std::size_t header_line = 0;
  std::size_t first_data_line = 0;

  // Lines as std::getline splits them: at '\n', a final line without one included.
  for (std::size_t position = 0; position < input.size();) {
    const std::size_t newline = input.find('\n', position);
    const std::string_view line =
        input.substr(position, newline == std::string_view::npos ? std::string_view::npos : newline - position);
    position = newline == std::string_view::npos ? input.size() : newline + 1;
    ++line_number;
    const std::string_view text = trim(line);
    if (text.empty()) continue;
    if (text.front() == '#') {
      if (have_header) continue;
      const std::string_view body = trim(text.substr(1));
      const std::size_t colon = body.find(':');
      if (colon != std::string_view::npos && colon > 0 && body.substr(0, colon).find(' ') == std::string_view::npos)
        table.metadata[std::string(trim(body.substr(0, colon)))] = std::string(trim(body.substr(colon + 1)));
      continue;
    }
    if (!have_header) {
      separator = detect_separator(text);
      const auto cells = split(text, separator);
      header_line = line_number;
      have_header = true;
      if (!parse_finite_number(cells[0]).ok()) {  // a header row of names
        if (cells.size() < 2)
          throw ParseError(source, line_number, "expected a header 'wavelength_nm,<sample>...' with at least 2 columns");
        for (std::size_t i = 1; i < cells.size(); ++i) {
          if (cells[i].empty())
            throw ParseError(source, line_number, "column " + std::to_string(i + 1) + " of the header has no name");
          labels.emplace_back(cells[i]);
        }
        continue;
      }
      // No header: columns are named by their number.
      for (std::size_t i = 1; i < cells.size(); ++i) labels.push_back(std::to_string(i));
      if (labels.empty()) throw ParseError(source, line_number, "expected at least 2 columns (wavelength_nm, value)");
    }
    const auto cells = split(text, separator);
    if (cells.size() != labels.size() + 1)
      throw ParseError(source, line_number, "expected " + std::to_string(labels.size() + 1) + " columns (as in the header on line " +
                                                std::to_string(header_line) + "), found " + std::to_string(cells.size()));
    std::vector<double> values(labels.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const ParsedNumber parsed = parse_finite_number(cells[i]);
      if (!parsed.ok()) {
        const std::string column = i == 0 ? std::string("wavelength_nm") : "'" + labels[i - 1] + "'";
        throw ParseError(source, line_number, "column " + column + ": " + number_problem_message(cells[i], parsed.problem));
      }
      const double value = parsed.value;
      if (i == 0) {
        if (!wavelengths.empty() && !(value > wavelengths.back()))
          throw ParseError(source, line_number, "wavelength " + std::string(cells[0]) + " nm " +
                                                    (value == wavelengths.back() ? "repeats" : "decreases from") + " the previous row's " +
                                                    std::to_string(wavelengths.back()) + " nm; expected strictly increasing wavelengths");
        wavelengths.push_back(value);
      } else {
        values[i - 1] = value;
      }
    }
    if (rows.empty()) first_data_line = line_number;
    rows.push_back(std::move(values));
  }
  if (!have_header) throw ParseError(source, 0, "empty file; expected a header 'wavelength_nm,<sample>...' and rows of numbers");
  if (rows.empty()) throw ParseError(source, header_line, "header but no data rows; expected rows 'wavelength_nm,value...'");
  if (wavelengths.back() <= 20.0)
    throw ParseError(source, first_data_line,
                     "wavelengths " + format_number(wavelengths.front()) + " to " + format_number(wavelengths.back()) +
                         " look like micrometres or metres; expected nanometres (e.g. 380-780)");

  Eigen::MatrixXd values(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(labels.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < labels.size(); ++c)
      values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];

  Interpolation interpolation = Interpolation::Auto;
  Extrapolation extrapolation = Extrapolation::Constant;
  try {
    if (const auto v = table.metadata_value("interpolation")) interpolation = parse_interpolation(*v);
    if (const auto v = table.metadata_value("extrapolation")) extrapolation = parse_extrapolation(*v);
  } catch (const InvalidArgument& e) {
    throw ParseError(source, 0, std::string("metadata: ") + e.what());
  }
  std::string name = table.metadata_value("title").value_or(source);
  table.distributions = MultiSpectralDistributions(std::move(wavelengths), std::move(values), std::move(labels),
                                                   std::move(name), interpolation, extrapolation);
  return table;
}

}  // namespace

SpectralTable read_spectral_csv(std::istream& input, const std::string& source) {
  std::ostringstream contents;
  contents << input.rdbuf();
  if (input.bad()) throw ParseError(source, 0, "read error");
  return parse_spectral_csv(contents.view(), source);
}

SpectralTable read_spectral_csv_text(std::string_view text, const std::string& source_name) {
  return parse_spectral_csv(text, source_name);
}

SpectralTable read_spectral_csv_file(const std::string& path) { return parse_spectral_csv(read_text_file(path), path); }

}  // namespace specshade
