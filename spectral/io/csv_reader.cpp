#include "spectral/io/csv_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include "spectral/ascii_case.hpp"
#include "spectral/errors.hpp"
#include "spectral/io/delimited_text.hpp"
#include "spectral/io/text_input.hpp"

namespace specshade {

namespace {

using Fields = std::vector<std::string_view>;

// Shortest form (%g): 3.8e-07 and 0.38, which std::to_string would print as 0.000000.
std::string format_number(double value) { return fmt::format("{:g}", value); }

// A header cell that names a wavelength column ("wavelength_nm", "Wavelength (nm)", "nm").
bool names_wavelength_column(std::string_view cell) {
  const std::string name = ascii_lower(cell);
  if (name.rfind("wavelength", 0) == 0 || name.rfind("lambda", 0) == 0 || name.rfind("\xCE\xBB", 0) == 0) return true;
  return name == "nm" || name == "wl" || name == "wl_nm" || name == "wl (nm)";
}

struct HeaderWavelength {
  double wavelength_nm;
  std::string prefix;  // lower case, e.g. "spec_"; empty for a bare number
};

// A header cell read as a wavelength: 380, 380nm, 380 nm, nm380, R380, SPEC_380, spectral_380.
std::optional<HeaderWavelength> header_wavelength(std::string_view cell) {
  std::string_view s = cell;
  if (s.size() > 2 && ascii_lower(s[s.size() - 1]) == 'm' && ascii_lower(s[s.size() - 2]) == 'n')
    s = trim_blanks(s.substr(0, s.size() - 2));
  std::size_t digits = 0;
  while (digits < s.size() && !(s[digits] >= '0' && s[digits] <= '9') && s[digits] != '.') ++digits;
  const std::string prefix = ascii_lower(s.substr(0, digits));
  static constexpr std::array<std::string_view, 12> kPrefixes{
      "", "nm", "nm_", "r", "r_", "spec_", "spectral_", "spectrum_", "wl", "wl_", "lambda_", "\xCE\xBB"};
  if (std::find(kPrefixes.begin(), kPrefixes.end(), prefix) == kPrefixes.end()) return std::nullopt;
  const ParsedNumber number = parse_finite_number(trim_blanks(s.substr(digits)));
  if (!number.ok()) return std::nullopt;
  return HeaderWavelength{number.value, prefix};
}

// Where the wavelengths of a samples-as-rows header are: its columns [first, last).
struct WavelengthRun {
  std::size_t first = 0, last = 0;
};

// The longest run of cells that read as increasing wavelengths with one prefix (from 100 nm
// for a prefixed name, so that sample names such as TCS01 are not wavelengths).
std::optional<WavelengthRun> wavelength_run(const Fields& header) {
  WavelengthRun best;
  for (std::size_t first = 0; first < header.size();) {
    const auto start = header_wavelength(header[first]);
    if (!start || (!start->prefix.empty() && start->wavelength_nm < 100.0)) {
      ++first;
      continue;
    }
    std::size_t last = first + 1;
    double previous = start->wavelength_nm;
    for (; last < header.size(); ++last) {
      const auto next = header_wavelength(header[last]);
      if (!next || next->prefix != start->prefix || !(next->wavelength_nm > previous)) break;
      previous = next->wavelength_nm;
    }
    if (last - first > best.last - best.first) best = {first, last};
    first = last;
  }
  if (best.last - best.first < 3) return std::nullopt;
  return best;
}

// The column of a samples-as-rows header holding the sample names, among the label columns
// [0, count): the first named as in the preference list, else the first.
std::size_t name_column(const Fields& header, std::size_t count) {
  for (std::string_view wanted : {"name", "sample_name", "samplename", "sample name", "sample", "label", "patch",
                                  "patch_name", "id", "sample_id", "sampleid"})
    for (std::size_t i = 0; i < count; ++i)
      if (ascii_lower(header[i]) == wanted) return i;
  return 0;
}

std::vector<std::string> copy_fields(const Fields& fields) { return {fields.begin(), fields.end()}; }

std::string joined(const std::vector<std::string>& cells, std::string_view separator) {
  std::string out;
  for (const auto& cell : cells) out.append(out.empty() ? "" : separator).append(cell);
  return out;
}

class SpectralCsvParser {
 public:
  SpectralCsvParser(std::string_view text, const std::string& source, SpectralCsvLayout layout)
      : input_(without_utf8_bom(text)),
        source_(source),
        layout_(layout),
        separator_(detect_separator(input_)),
        reader_(input_, separator_) {
    table_.source = source;
  }

  SpectralTable parse() {
    find_header();
    if (rows_layout_) read_samples_as_rows();
    else read_samples_as_columns();
    return finish();
  }

 private:
  // A cell read as a number, in the decimal mark the reader gives it (',' where the
  // separator allows it and the cell has one).
  ParsedNumber number(std::string_view cell) const { return reader_.number(cell); }

  // The next record that is not blank or a comment; comments before the header are read as
  // metadata. False at the end.
  bool next_record() {
    for (;;) {
      std::string_view comment;
      if (reader_.skip_blank_or_comment_line(comment)) {
        if (!header_found_ && !comment.empty()) read_comment(comment);
        continue;
      }
      if (!reader_.next_record(fields_, source_)) return false;
      if (fields_.size() == 1 && fields_[0].empty()) continue;  // a line of blanks
      return true;
    }
  }

  void read_comment(std::string_view body) {
    const std::size_t colon = body.find(':');
    if (colon != std::string_view::npos && colon > 0 && body.substr(0, colon).find(' ') == std::string_view::npos)
      table_.metadata[std::string(trim_blanks(body.substr(0, colon)))] = std::string(trim_blanks(body.substr(colon + 1)));
  }

  // The header is a row of wavelengths (samples as rows) or the last line of names before the
  // first row that starts with a number (samples as columns); lines above it are metadata.
  void find_header() {
    struct Line {
      std::vector<std::string> cells;
      std::size_t line;
    };
    std::optional<Line> pending;  // the line of names that is the header if numbers follow
    std::vector<Line> above;      // lines above the header
    bool first_row_pending = false;
    while (next_record()) {
      const bool starts_with_number = number(fields_.front()).ok();
      if (layout_ != SpectralCsvLayout::SamplesAsColumns && !names_wavelength_column(fields_.front())) {
        const auto run = wavelength_run(fields_);
        // A line that starts with a number is a header only if all of it is wavelengths from
        // 100 nm (else it is a headerless row: wavelength, values).
        if (run && (!starts_with_number || (run->first == 0 && run->last == fields_.size() &&
                                            header_wavelength(fields_.front())->wavelength_nm >= 100.0))) {
          if (pending) above.push_back(std::move(*pending));
          pending.reset();
          rows_layout_ = true;
          run_ = *run;
          header_cells_ = copy_fields(fields_);
          header_line_ = reader_.record_line();
          break;
        }
      }
      if (starts_with_number) {
        if (layout_ == SpectralCsvLayout::SamplesAsRows)
          throw ParseError(source_, pending ? pending->line : reader_.record_line(),
                           "expected a header of wavelengths for samples as rows (e.g. 'name,380,390,...'); "
                           "without --layout rows the file is read as samples as columns");
        if (pending) {
          header_cells_ = std::move(pending->cells);
          header_line_ = pending->line;
          has_header_ = true;
          pending.reset();
        }
        first_row_pending = true;
        break;
      }
      if (pending) above.push_back(std::move(*pending));
      pending = Line{copy_fields(fields_), reader_.record_line()};
    }
    header_found_ = true;
    if (pending) {  // names, and no row of numbers after them
      if (pending->cells.size() < 2)
        throw ParseError(source_, pending->line,
                         "expected a header 'wavelength_nm,<sample>...' (samples as columns) or 'name,380,390,...' "
                         "(samples as rows) with at least 2 columns");
      if (!above.empty())
        throw ParseError(source_, above.front().line,
                         "no line starts with a number; expected a header 'wavelength_nm,<sample>...' and rows "
                         "'wavelength_nm,value...' (samples as columns), or a header of wavelengths 'name,380,390,...' "
                         "and a row per sample (samples as rows)");
      throw ParseError(source_, pending->line,
                       "header but no data rows; expected rows 'wavelength_nm,value...' (or, for samples as rows, a "
                       "header of wavelengths 'name,380,390,...')");
    }
    if (!rows_layout_ && !first_row_pending)
      throw ParseError(source_, 0, "empty file; expected a header 'wavelength_nm,<sample>...' and rows of numbers");
    if (!above.empty()) {
      std::vector<std::string> shown;
      for (const auto& line : above) {
        if (line.cells.size() >= 2 && !line.cells[0].empty())
          table_.metadata.emplace(line.cells[0], joined({line.cells.begin() + 1, line.cells.end()}, ", "));
        if (shown.size() < 3) shown.push_back("'" + joined(line.cells, std::string(1, separator_)) + "'");
      }
      table_.notes.push_back(fmt::format(
          "{}:{}: skipped {} line{} above the header on line {} ({}{}), kept as metadata; prefix metadata lines with "
          "'#' to say so",
          source_, above.front().line, above.size(), above.size() == 1 ? "" : "s", header_line_, joined(shown, ", "),
          above.size() > shown.size() ? ", ..." : ""));
    }
    if (!rows_layout_) {
      if (has_header_) {
        if (header_cells_.size() < 2)
          throw ParseError(source_, header_line_, "expected a header 'wavelength_nm,<sample>...' with at least 2 columns");
        for (std::size_t i = 1; i < header_cells_.size(); ++i) {
          if (header_cells_[i].empty())
            throw ParseError(source_, header_line_, "column " + std::to_string(i + 1) + " of the header has no name");
          labels_.push_back(header_cells_[i]);
        }
      } else {
        for (std::size_t i = 1; i < fields_.size(); ++i) labels_.push_back(std::to_string(i));
        if (labels_.empty())
          throw ParseError(source_, reader_.record_line(), "expected at least 2 columns (wavelength_nm, value)");
      }
    }
  }

  void check_increasing(double wavelength_nm, std::string_view cell, std::size_t line) {
    if (!wavelengths_.empty() && !(wavelength_nm > wavelengths_.back()))
      throw ParseError(source_, line,
                       "wavelength " + std::string(cell) + " nm " +
                           (wavelength_nm == wavelengths_.back() ? "repeats" : "decreases from") + " the previous " +
                           (rows_layout_ ? "column's " : "row's ") + format_number(wavelengths_.back()) +
                           " nm; expected strictly increasing wavelengths");
  }

  // Samples as columns: the current record is the first data row. Rows of plain numbers
  // take the reader's fast path (next_number_record); any other row, and any row the fast
  // path refuses, is read field by field, which says what is wrong with it.
  void read_samples_as_columns() {
    const std::size_t columns = labels_.size() + 1;
    first_data_line_ = reader_.record_line();
    // Room for as many rows as there are bytes for rows like the first (no copies as it grows).
    const std::size_t row_bytes = std::max<std::size_t>(reader_.record_text().size(), 1);
    values_.reserve(labels_.size() * (input_.size() / row_bytes + 1));
    read_columns_row(columns);
    const std::vector<FieldKind> kinds(columns, FieldKind::Number);
    std::vector<double> row;
    row.reserve(columns);
    for (;;) {
      std::string_view comment;
      while (reader_.skip_blank_or_comment_line(comment)) {
      }
      if (reader_.at_end()) break;
      const auto mark = reader_.mark();
      row.clear();
      if (reader_.next_number_record(kinds, row) && row[0] > wavelengths_.back()) {
        wavelengths_.push_back(row[0]);
        values_.insert(values_.end(), row.begin() + 1, row.end());
        continue;
      }
      reader_.rewind(mark);
      if (!next_record()) break;
      read_columns_row(columns);
    }
  }

  // The current record (fields_) as a row: wavelength, then one value per sample.
  void read_columns_row(std::size_t columns) {
    const std::size_t line = reader_.record_line();
    if (fields_.size() != columns)
      throw ParseError(source_, line,
                       "expected " + std::to_string(columns) + " columns (as in the " +
                           (has_header_ ? "header on line " + std::to_string(header_line_)
                                        : "first row, line " + std::to_string(first_data_line_)) +
                           "), found " + std::to_string(fields_.size()));
    for (std::size_t i = 0; i < columns; ++i) {
      const ParsedNumber parsed = number(fields_[i]);
      if (!parsed.ok()) {
        const std::string column = i == 0 ? std::string("wavelength_nm") : "'" + labels_[i - 1] + "'";
        throw ParseError(source_, line, "column " + column + ": " + number_problem_message(fields_[i], parsed.problem));
      }
      if (i == 0) {
        check_increasing(parsed.value, fields_[0], line);
        wavelengths_.push_back(parsed.value);
      } else {
        values_.push_back(parsed.value);
      }
    }
  }

  // Samples as rows: wavelengths from the header; each record a sample.
  void read_samples_as_rows() {
    for (std::size_t i = run_.first; i < run_.last; ++i) {
      const double wavelength_nm = header_wavelength(header_cells_[i])->wavelength_nm;
      check_increasing(wavelength_nm, header_cells_[i], header_line_);
      wavelengths_.push_back(wavelength_nm);
    }
    first_data_line_ = header_line_;
    const Fields header(header_cells_.begin(), header_cells_.end());
    const std::size_t name_at = name_column(header, run_.first);
    if (run_.last < header_cells_.size())
      table_.notes.push_back(fmt::format("{}:{}: columns after the wavelengths ignored: {}", source_, header_line_,
                                         joined({header_cells_.begin() + static_cast<std::ptrdiff_t>(run_.last),
                                                 header_cells_.end()},
                                                ", ")));
    // Without columns after the wavelengths, rows of unquoted labels and plain numbers take
    // the reader's fast path; other rows, and rows it refuses, are read field by field.
    const bool fast = run_.last == header_cells_.size();
    std::vector<FieldKind> kinds(header_cells_.size(), FieldKind::Number);
    std::fill(kinds.begin(), kinds.begin() + static_cast<std::ptrdiff_t>(run_.first), FieldKind::Text);
    std::vector<std::string_view> labels;
    for (;;) {
      if (fast) {
        std::string_view comment;
        while (reader_.skip_blank_or_comment_line(comment)) {
        }
        if (reader_.at_end()) break;
        const auto mark = reader_.mark();
        if (reader_.next_number_record(kinds, values_, &labels)) {
          std::string name = run_.first > 0 ? std::string(labels[name_at]) : std::string();
          labels_.push_back(name.empty() ? "line " + std::to_string(reader_.record_line()) : std::move(name));
          continue;
        }
        reader_.rewind(mark);
      }
      if (!next_record()) break;
      const std::size_t line = reader_.record_line();
      if (fields_.size() != header_cells_.size())
        throw ParseError(source_, line,
                         "expected " + std::to_string(header_cells_.size()) + " columns (as in the header on line " +
                             std::to_string(header_line_) + "), found " + std::to_string(fields_.size()));
      std::string name = run_.first > 0 ? std::string(fields_[name_at]) : std::string();
      if (name.empty()) name = "line " + std::to_string(line);
      for (std::size_t i = run_.first; i < run_.last; ++i) {
        const ParsedNumber parsed = number(fields_[i]);
        if (!parsed.ok())
          throw ParseError(source_, line, "sample '" + name + "' at " + std::string(header_cells_[i]) + ": " +
                                              number_problem_message(fields_[i], parsed.problem));
        values_.push_back(parsed.value);
      }
      labels_.push_back(std::move(name));
    }
    if (labels_.empty())
      throw ParseError(source_, header_line_,
                       "header but no data rows; expected rows 'name,value...' below the header of wavelengths");
  }

  SpectralTable finish() {
    if (wavelengths_.back() <= 20.0)
      throw ParseError(source_, first_data_line_,
                       "wavelengths " + format_number(wavelengths_.front()) + " to " + format_number(wavelengths_.back()) +
                           " look like micrometres or metres; expected nanometres (e.g. 380-780)");
    const auto rows = static_cast<Eigen::Index>(wavelengths_.size());
    const auto columns = static_cast<Eigen::Index>(labels_.size());
    // values_ holds the file's rows: wavelength-major for samples as columns, sample-major
    // (one spectrum after the other, i.e. Eigen's column-major order) for samples as rows.
    Eigen::MatrixXd values =
        rows_layout_ ? Eigen::MatrixXd(Eigen::Map<const Eigen::MatrixXd>(values_.data(), rows, columns))
                     : Eigen::MatrixXd(Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                           values_.data(), rows, columns));
    Interpolation interpolation = Interpolation::Auto;
    Extrapolation extrapolation = Extrapolation::Constant;
    try {
      if (const auto v = table_.metadata_value("interpolation")) interpolation = parse_interpolation(*v);
      if (const auto v = table_.metadata_value("extrapolation")) extrapolation = parse_extrapolation(*v);
    } catch (const InvalidArgument& e) {
      throw ParseError(source_, 0, std::string("metadata: ") + e.what());
    }
    std::string name = table_.metadata_value("title").value_or(source_);
    table_.distributions = MultiSpectralDistributions(std::move(wavelengths_), std::move(values), std::move(labels_),
                                                      std::move(name), interpolation, extrapolation);
    return std::move(table_);
  }

  std::string_view input_;
  const std::string& source_;
  SpectralCsvLayout layout_;
  char separator_;
  DelimitedTextReader reader_;
  Fields fields_;
  SpectralTable table_;
  bool header_found_ = false;
  bool has_header_ = false;
  bool rows_layout_ = false;
  WavelengthRun run_;
  std::vector<std::string> header_cells_;
  std::size_t header_line_ = 0;
  std::size_t first_data_line_ = 0;
  std::vector<std::string> labels_;
  std::vector<double> wavelengths_;
  std::vector<double> values_;
};

}  // namespace

SpectralCsvLayout parse_spectral_csv_layout(std::string_view name) {
  if (name == "auto") return SpectralCsvLayout::Auto;
  if (name == "columns") return SpectralCsvLayout::SamplesAsColumns;
  if (name == "rows") return SpectralCsvLayout::SamplesAsRows;
  throw InvalidArgument("unknown layout '" + std::string(name) + "'; expected auto, columns or rows");
}

SpectralTable read_spectral_csv_text(std::string_view text, const std::string& source_name, SpectralCsvLayout layout) {
  return SpectralCsvParser(text, source_name, layout).parse();
}

SpectralTable read_spectral_csv_file(const std::string& path, SpectralCsvLayout layout) {
  return read_spectral_csv_text(read_text_file(path), path, layout);
}

}  // namespace specshade
