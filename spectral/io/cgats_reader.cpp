#include "spectral/io/cgats_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "spectral/ascii_case.hpp"
#include "spectral/errors.hpp"
#include "spectral/io/delimited_text.hpp"
#include "spectral/io/text_input.hpp"

namespace specshade {

namespace {

struct Token {
  std::string text;
  bool quoted = false;
};

struct Keyword {
  std::string value;
  std::size_t line = 0;
};

struct Field {
  std::string name;
  std::size_t line = 0;
};

struct SpectralField {
  std::size_t column = 0;
  double wavelength_nm = 0;
};

// A value of a spectral field that is not a finite number.
struct BadValue {
  std::size_t set = 0;  // 0-based
  std::size_t line = 0;
  std::size_t column = 0;
  std::string text;
  NumberProblem problem = NumberProblem::None;
};

// One table: identifier, keywords, data format and data (ISO 28178 clause 5).
struct Table {
  std::string identifier;
  std::map<std::string, Keyword> keywords;
  std::vector<Field> fields;
  std::size_t format_begin_line = 0;
  std::size_t format_end_line = 0;
  std::optional<std::size_t> number_of_fields;
  std::size_t number_of_fields_line = 0;
  std::optional<std::size_t> number_of_sets;
  std::size_t number_of_sets_line = 0;
  std::size_t data_begin_line = 0;
  std::size_t data_end_line = 0;

  // What the data format says of the data (from END_DATA_FORMAT on):
  std::vector<SpectralField> spectral;     // the spectral fields by wavelength (stable sort)
  std::vector<std::size_t> spectral_slot;  // of each of them, its place among the spectral fields in column order
  std::vector<FieldKind> kinds;            // Number for the spectral fields, Text for the others
  std::optional<std::size_t> label_column;  // SAMPLE_NAME, else SAMPLE_ID
  std::size_t label_text = 0;              // the label column's place among the Text fields

  // The data: per set, the values of the spectral fields in column order and the label.
  std::size_t sets = 0;
  std::vector<double> values;
  std::vector<std::string> labels;  // when there is a label column
  // The first value of a spectral field that is not a finite number, set by set and in a set
  // by wavelength; reported once the table is read, after the errors of its structure.
  std::optional<BadValue> bad_value;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Whitespace-separated tokens of one line. A token starting with '"' is a string up to the
// next lone '"' ("" inside stands for one quote); '#' at the start of a token begins a
// comment running to the end of the line.
std::vector<Token> tokenize(std::string_view line, const std::string& source, std::size_t line_number) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    if (is_space(line[i])) {
      ++i;
      continue;
    }
    if (line[i] == '#') break;
    Token token;
    if (line[i] == '"') {
      token.quoted = true;
      const std::size_t open = i++;
      for (;;) {
        if (i >= line.size())
          throw ParseError(source, line_number,
                           "unterminated quoted string starting at column " + std::to_string(open + 1) +
                               "; expected a closing '\"' on the same line");
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            token.text += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        token.text += line[i++];
      }
    } else {
      while (i < line.size() && !is_space(line[i])) token.text += line[i++];
    }
    tokens.push_back(std::move(token));
  }
  return tokens;
}

bool is_reserved_word(std::string_view text) {
  for (const char* word : {"BEGIN_DATA_FORMAT", "END_DATA_FORMAT", "BEGIN_DATA", "END_DATA", "NUMBER_OF_FIELDS",
                           "NUMBER_OF_SETS", "KEYWORD"})
    if (text == word) return true;
  return false;
}

bool is_reserved(const Token& t) { return !t.quoted && is_reserved_word(t.text); }

bool is_word(const Token& t, std::string_view word) { return !t.quoted && t.text == word; }

// A whole token as a finite number (text_input.hpp), or nullopt.
std::optional<double> parse_number(std::string_view text) {
  const ParsedNumber parsed = parse_finite_number(text);
  if (!parsed.ok()) return std::nullopt;
  return parsed.value;
}

std::optional<std::size_t> parse_count(std::string_view text) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// The wavelength of a spectral field: SPEC_<nm> (Argyll), SPECTRAL_<nm>, SPECTRAL_NM<nm>,
// SPECTRAL_NM_<nm>, nm<nm>, NM_<nm> (i1Profiler); <nm> digits with an optional decimal part.
std::optional<double> spectral_wavelength_nm(std::string_view name) {
  for (std::string_view prefix : {"SPECTRAL_NM_", "SPECTRAL_NM", "SPECTRAL_", "SPEC_", "NM_", "NM"}) {
    if (name.size() <= prefix.size() || !equals_ignoring_case(name.substr(0, prefix.size()), prefix)) continue;
    const std::string_view number = name.substr(prefix.size());
    std::size_t digits = 0, dots = 0;
    for (char c : number) {
      if (std::isdigit(static_cast<unsigned char>(c))) ++digits;
      else if (c == '.') ++dots;
      else return std::nullopt;
    }
    if (digits == 0 || dots > 1 || number.front() == '.' || number.back() == '.') return std::nullopt;
    return parse_number(number);
  }
  return std::nullopt;
}

std::optional<std::size_t> find_field(const Table& t, std::initializer_list<std::string_view> names) {
  for (std::string_view name : names)
    for (std::size_t i = 0; i < t.fields.size(); ++i)
      if (equals_ignoring_case(t.fields[i].name, name)) return i;
  return std::nullopt;
}

// The spectral fields of a data format, sorted by wavelength (stable: equal wavelengths, an
// error reported later, in column order).
std::vector<SpectralField> sorted_spectral_fields(const std::vector<Field>& fields) {
  std::vector<SpectralField> spectral;
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (const auto nm = spectral_wavelength_nm(fields[i].name)) spectral.push_back({i, *nm});
  std::stable_sort(spectral.begin(), spectral.end(),
                   [](const SpectralField& a, const SpectralField& b) { return a.wavelength_nm < b.wavelength_nm; });
  return spectral;
}

// How the sets of t are read, from its data format: which fields are numbers and where their
// values go, and which field labels the set.
void prepare_data(Table& t) {
  t.spectral = sorted_spectral_fields(t.fields);
  t.kinds.assign(t.fields.size(), FieldKind::Text);
  for (const SpectralField& f : t.spectral) t.kinds[f.column] = FieldKind::Number;
  std::vector<std::size_t> slot_of_column(t.fields.size(), 0);
  for (std::size_t column = 0, slot = 0; column < t.fields.size(); ++column)
    if (t.kinds[column] == FieldKind::Number) slot_of_column[column] = slot++;
  t.spectral_slot.clear();
  for (const SpectralField& f : t.spectral) t.spectral_slot.push_back(slot_of_column[f.column]);
  const auto label_field = find_field(t, {"SAMPLE_NAME", "SampleName", "Sample_Name"});
  t.label_column = label_field ? label_field : find_field(t, {"SAMPLE_ID", "SampleID", "Sample_ID"});
  if (t.label_column)
    t.label_text = static_cast<std::size_t>(
        std::count(t.kinds.begin(), t.kinds.begin() + static_cast<std::ptrdiff_t>(*t.label_column), FieldKind::Text));
}

// %g: at most 6 significant digits, as the keywords and field names of a file usually are.
std::string format_nm_6_digits(double nm) { return fmt::format("{:g}", nm); }

std::string field_list(const std::vector<Field>& fields) {
  std::string list;
  const std::size_t shown = std::min<std::size_t>(fields.size(), 12);
  for (std::size_t i = 0; i < shown; ++i) list += (i ? ", " : "") + fields[i].name;
  if (fields.size() > shown) list += ", ... (" + std::to_string(fields.size()) + " fields)";
  return list.empty() ? "none" : list;
}

class Parser {
 public:
  explicit Parser(const std::string& source) : source_(source) {}

  // Reads tables up to and including the first with spectral fields (later tables are not
  // read). Returns all tables read; the last is the spectral one, if any.
  std::vector<Table> parse(std::string_view text_with_bom) {
    // Lines as std::getline splits them: at '\n', a final line without one included. A set
    // of plain fields is read in place (read_set_in_place); every other line is tokenized.
    const std::string_view text = without_utf8_bom(text_with_bom);
    text_size_ = text.size();
    DelimitedTextReader reader(text, DelimitedTextReader::kBlankSeparated);
    std::string_view line;
    for (;;) {
      if (state_ == State::Data && read_set_in_place(reader)) continue;
      if (!reader.next_line(line)) break;
      line_number_ = reader.record_line();
      const auto tokens = tokenize(line, source_, line_number_);
      if (tokens.empty()) continue;
      any_content_ = true;
      process(tokens);
      if (state_ == State::AfterData && has_spectral_fields(tables_.back())) return std::move(tables_);
    }
    finish();
    return std::move(tables_);
  }

  static bool has_spectral_fields(const Table& table) {
    return std::any_of(table.fields.begin(), table.fields.end(),
                       [](const Field& f) { return spectral_wavelength_nm(f.name).has_value(); });
  }

 private:
  enum class State { Start, Header, Format, Data, AfterData };

  void process(const std::vector<Token>& tokens) {
    switch (state_) {
      case State::Start:
      case State::AfterData:
        tables_.emplace_back();
        state_ = State::Header;
        // A new table opens with its file identifier: one word on a line (CGATS.17, CTI3, SPECT, ...).
        if (tokens.size() == 1 && !tokens[0].quoted && !is_reserved(tokens[0])) {
          tables_.back().identifier = tokens[0].text;
          return;
        }
        header(tokens);
        return;
      case State::Header:
        header(tokens);
        return;
      case State::Format:
        format(tokens, 0);
        return;
      case State::Data:
        data(tokens);
        return;
    }
  }

  Table& table() { return tables_.back(); }

  // A set whose fields are plain — the spectral ones numbers, the others unquoted words or
  // strings without "" — straight from the text (DelimitedTextReader::next_number_record):
  // true when it was one. Anything else (END_DATA, a wrong count, a value that is not a
  // number, a comment alone) is left to data(), which says what is wrong.
  bool read_set_in_place(DelimitedTextReader& reader) {
    Table& t = table();
    const auto mark = reader.mark();
    const std::size_t values_before = t.values.size();
    if (!reader.next_number_record(t.kinds, t.values, &texts_)) return false;
    if (t.kinds[0] == FieldKind::Text && is_reserved_word(texts_[0])) {  // END_DATA, or a misplaced keyword
      t.values.resize(values_before);
      reader.rewind(mark);
      return false;
    }
    line_number_ = reader.record_line();
    if (t.sets == 0) {
      // Room for as many sets as there are bytes for sets like the first (NUMBER_OF_SETS at
      // most), so that the values are not copied as they grow.
      const std::size_t remaining = text_size_ - reader.mark().position;
      std::size_t sets = remaining / (reader.record_text().size() + 1) + 2;
      if (t.number_of_sets) sets = std::min(sets, *t.number_of_sets);
      t.values.reserve(sets * t.spectral.size());
      if (t.label_column) t.labels.reserve(sets);
    }
    if (t.label_column) {
      std::string_view label = texts_[t.label_text];
      if (!label.empty() && label.front() == '"') label = label.substr(1, label.size() - 2);  // a quoted string
      t.labels.emplace_back(label);
    }
    ++t.sets;
    return true;
  }

  void header(const std::vector<Token>& tokens) {
    Table& t = table();
    const Token& first = tokens[0];
    if (is_word(first, "BEGIN_DATA_FORMAT")) {
      if (t.format_begin_line != 0)
        throw ParseError(source_, line_number_,
                         "second BEGIN_DATA_FORMAT in one table (the first is on line " +
                             std::to_string(t.format_begin_line) + "); expected BEGIN_DATA");
      t.format_begin_line = line_number_;
      state_ = State::Format;
      format(tokens, 1);
      return;
    }
    if (is_word(first, "END_DATA_FORMAT"))
      throw ParseError(source_, line_number_,
                       "END_DATA_FORMAT without BEGIN_DATA_FORMAT; expected BEGIN_DATA_FORMAT before the field names");
    if (is_word(first, "BEGIN_DATA")) {
      if (t.format_end_line == 0)
        throw ParseError(source_, line_number_,
                         "BEGIN_DATA before any BEGIN_DATA_FORMAT; expected the field names between "
                         "BEGIN_DATA_FORMAT and END_DATA_FORMAT first");
      expect_alone(tokens, "BEGIN_DATA");
      t.data_begin_line = line_number_;
      state_ = State::Data;
      return;
    }
    if (is_word(first, "END_DATA"))
      throw ParseError(source_, line_number_, "END_DATA without BEGIN_DATA; expected BEGIN_DATA before the data sets");
    if (is_word(first, "NUMBER_OF_FIELDS")) {
      t.number_of_fields = count_value(tokens, "NUMBER_OF_FIELDS");
      t.number_of_fields_line = line_number_;
      if (t.format_end_line != 0) check_number_of_fields(t);
      return;
    }
    if (is_word(first, "NUMBER_OF_SETS")) {
      t.number_of_sets = count_value(tokens, "NUMBER_OF_SETS");
      t.number_of_sets_line = line_number_;
      return;
    }
    if (is_word(first, "KEYWORD")) {  // declaration of a non-standard keyword: nothing to keep
      if (tokens.size() != 2)
        throw ParseError(source_, line_number_, "expected KEYWORD \"NAME\" (one name), found " +
                                                    std::to_string(tokens.size() - 1) + " tokens after KEYWORD");
      return;
    }
    if (first.quoted || !(std::isalpha(static_cast<unsigned char>(first.text[0])) || first.text[0] == '_')) {
      if (t.format_end_line != 0)
        throw ParseError(source_, line_number_,
                         "data before BEGIN_DATA; expected BEGIN_DATA after END_DATA_FORMAT (line " +
                             std::to_string(t.format_end_line) + ")");
      throw ParseError(source_, line_number_,
                       "expected a keyword line NAME \"value\" or BEGIN_DATA_FORMAT, found '" + first.text + "'");
    }
    std::string value;
    for (std::size_t i = 1; i < tokens.size(); ++i) value += (i > 1 ? " " : "") + tokens[i].text;
    t.keywords[first.text] = Keyword{std::move(value), line_number_};
  }

  void format(const std::vector<Token>& tokens, std::size_t from) {
    Table& t = table();
    for (std::size_t i = from; i < tokens.size(); ++i) {
      const Token& token = tokens[i];
      if (is_word(token, "END_DATA_FORMAT")) {
        if (i + 1 != tokens.size())
          throw ParseError(source_, line_number_, "'" + tokens[i + 1].text + "' after END_DATA_FORMAT; expected a new line");
        t.format_end_line = line_number_;
        state_ = State::Header;
        if (t.fields.empty())
          throw ParseError(source_, line_number_,
                           "empty data format; expected field names between BEGIN_DATA_FORMAT (line " +
                               std::to_string(t.format_begin_line) + ") and END_DATA_FORMAT");
        if (t.number_of_fields) check_number_of_fields(t);
        prepare_data(t);
        return;
      }
      if (is_reserved(token))
        throw ParseError(source_, line_number_,
                         token.text + " inside the data format begun on line " + std::to_string(t.format_begin_line) +
                             "; expected END_DATA_FORMAT after the field names");
      t.fields.push_back(Field{token.text, line_number_});
    }
  }

  void data(const std::vector<Token>& tokens) {
    Table& t = table();
    if (is_word(tokens[0], "END_DATA")) {
      expect_alone(tokens, "END_DATA");
      t.data_end_line = line_number_;
      state_ = State::AfterData;
      if (t.number_of_sets && *t.number_of_sets != t.sets)
        throw ParseError(source_, t.number_of_sets_line,
                         "NUMBER_OF_SETS is " + std::to_string(*t.number_of_sets) + " but " +
                             std::to_string(t.sets) + " sets were found between BEGIN_DATA (line " +
                             std::to_string(t.data_begin_line) + ") and END_DATA (line " +
                             std::to_string(line_number_) + "); expected them to agree");
      return;
    }
    if (is_reserved(tokens[0]))
      throw ParseError(source_, line_number_,
                       tokens[0].text + " inside the data begun on line " + std::to_string(t.data_begin_line) +
                           "; expected END_DATA after the last set");
    if (tokens.size() != t.fields.size())
      throw ParseError(source_, line_number_,
                       "set " + std::to_string(t.sets + 1) + " has " + std::to_string(tokens.size()) +
                           " values; expected " + std::to_string(t.fields.size()) +
                           ", one per field of the data format (line " + std::to_string(t.format_begin_line) + ")");
    // The spectral values, by wavelength: the first that is not a number is the one reported.
    const std::size_t base = t.values.size();
    t.values.resize(base + t.spectral.size());
    for (std::size_t i = 0; i < t.spectral.size(); ++i) {
      const std::string& text = tokens[t.spectral[i].column].text;
      const ParsedNumber parsed = parse_finite_number(text);
      t.values[base + t.spectral_slot[i]] = parsed.value;
      if (!parsed.ok() && !t.bad_value)
        t.bad_value = BadValue{t.sets, line_number_, t.spectral[i].column, text, parsed.problem};
    }
    if (t.label_column) t.labels.push_back(tokens[*t.label_column].text);
    ++t.sets;
  }

  void finish() {
    if (!any_content_)
      throw ParseError(source_, 0,
                       "empty file; expected a CGATS file: identifier, keywords, BEGIN_DATA_FORMAT ... "
                       "END_DATA_FORMAT and BEGIN_DATA ... END_DATA");
    const Table& t = table();
    switch (state_) {
      case State::Format:
        throw ParseError(source_, line_number_,
                         "end of file inside the data format begun on line " + std::to_string(t.format_begin_line) +
                             "; expected END_DATA_FORMAT");
      case State::Data:
        throw ParseError(source_, line_number_,
                         "end of file inside the data begun on line " + std::to_string(t.data_begin_line) +
                             "; expected END_DATA after the last set");
      case State::Header:
        if (t.format_end_line != 0)
          throw ParseError(source_, line_number_,
                           "end of file after END_DATA_FORMAT (line " + std::to_string(t.format_end_line) +
                               "); expected BEGIN_DATA ... END_DATA");
        throw ParseError(source_, line_number_,
                         "end of file without BEGIN_DATA_FORMAT; expected the field names between "
                         "BEGIN_DATA_FORMAT and END_DATA_FORMAT, then BEGIN_DATA ... END_DATA");
      case State::Start:
      case State::AfterData:
        return;
    }
  }

  void expect_alone(const std::vector<Token>& tokens, const std::string& word) {
    if (tokens.size() != 1)
      throw ParseError(source_, line_number_, "'" + tokens[1].text + "' after " + word + "; expected a new line");
  }

  std::size_t count_value(const std::vector<Token>& tokens, const std::string& word) {
    const auto n = tokens.size() == 2 ? parse_count(tokens[1].text) : std::nullopt;
    if (!n)
      throw ParseError(source_, line_number_,
                       word + ": expected one whole number, found '" + (tokens.size() > 1 ? tokens[1].text : "") + "'");
    return *n;
  }

  void check_number_of_fields(const Table& t) {
    if (*t.number_of_fields != t.fields.size())
      throw ParseError(source_, t.number_of_fields_line,
                       "NUMBER_OF_FIELDS is " + std::to_string(*t.number_of_fields) + " but the data format (lines " +
                           std::to_string(t.format_begin_line) + "-" + std::to_string(t.format_end_line) + ") lists " +
                           std::to_string(t.fields.size()) + " fields; expected them to agree");
  }

  const std::string& source_;
  std::vector<Table> tables_;
  std::vector<std::string_view> texts_;  // of read_set_in_place
  std::size_t text_size_ = 0;
  State state_ = State::Start;
  std::size_t line_number_ = 0;
  bool any_content_ = false;
};

std::optional<double> keyword_number(const Table& t, const std::string& key, const std::string& source) {
  const auto it = t.keywords.find(key);
  if (it == t.keywords.end()) return std::nullopt;
  const auto value = parse_number(it->second.value);
  if (!value) throw ParseError(source, it->second.line, key + ": expected a number, found '" + it->second.value + "'");
  return value;
}

// Measurements of light sources rather than of reflectance or transmittance (Argyll spotread
// MEAS_TYPE, dispread DEVICE_CLASS): their values are not percentages.
bool is_emissive(const Table& t) {
  for (const char* key : {"MEAS_TYPE", "DEVICE_CLASS", "INSTRUMENT_MODE"}) {
    const auto it = t.keywords.find(key);
    if (it == t.keywords.end()) continue;
    std::string v = it->second.value;
    std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    if (v.find("EMISSI") != std::string::npos || v.find("AMBIENT") != std::string::npos ||
        v.find("DISPLAY") != std::string::npos || v.find("ILLUMINA") != std::string::npos)
      return true;
  }
  return false;
}

// The wavelengths, sorted, with SPECTRAL_START_NM / SPECTRAL_END_NM / SPECTRAL_BANDS checked
// against them. Argyll names fields by the wavelength rounded to 1 nm (SPEC_383 for 383.33 nm
// at 3.33 nm resolution), so names agree within 0.5 nm and, when all three keywords agree
// with the fields, the exact grid is taken from the keywords. Where a keyword contradicts the
// field names (files ArgyllCMS ships: GTIPlus.sp has SPECTRAL_BANDS 80 over 40 fields;
// Office.sp and Trulux.sp SPECTRAL_START_NM 380 over fields from SPEC_355), the field names,
// which say for each column what it holds, are used, and a warning names the contradiction.
std::vector<SpectralField> spectral_fields(const Table& t, const std::string& source,
                                           std::vector<std::string>& warnings) {
  std::vector<SpectralField> fields = t.spectral;
  for (std::size_t i = 1; i < fields.size(); ++i)
    if (fields[i].wavelength_nm == fields[i - 1].wavelength_nm) {
      const Field& a = t.fields[std::min(fields[i].column, fields[i - 1].column)];
      const Field& b = t.fields[std::max(fields[i].column, fields[i - 1].column)];
      throw ParseError(source, b.line,
                       "duplicate wavelength " + format_nm_6_digits(fields[i].wavelength_nm) + " nm: fields '" + a.name +
                           "' and '" + b.name + "'; expected each wavelength once");
    }

  const auto keyword_line = [&](const std::string& key) { return t.keywords.at(key).line; };
  const auto start = keyword_number(t, "SPECTRAL_START_NM", source);
  const auto end = keyword_number(t, "SPECTRAL_END_NM", source);
  const auto bands = keyword_number(t, "SPECTRAL_BANDS", source);
  const std::string first_name = t.fields[fields.front().column].name;
  const std::string last_name = t.fields[fields.back().column].name;
  bool keywords_agree = true;
  const auto contradiction = [&](const std::string& key, const std::string& what) {
    keywords_agree = false;
    warnings.push_back(source + ":" + std::to_string(keyword_line(key)) + ": " + what +
                       "; the wavelengths of the field names are used");
  };
  if (bands && *bands != static_cast<double>(fields.size()))
    contradiction("SPECTRAL_BANDS", "SPECTRAL_BANDS is " + format_nm_6_digits(*bands) + " but the data format has " +
                                        std::to_string(fields.size()) + " spectral fields");
  if (start && !(std::abs(*start - fields.front().wavelength_nm) <= 0.5))
    contradiction("SPECTRAL_START_NM", "SPECTRAL_START_NM is " + format_nm_6_digits(*start) + " but the spectral fields start at " +
                                           format_nm_6_digits(fields.front().wavelength_nm) + " nm ('" + first_name + "')");
  if (end && !(std::abs(*end - fields.back().wavelength_nm) <= 0.5))
    contradiction("SPECTRAL_END_NM", "SPECTRAL_END_NM is " + format_nm_6_digits(*end) + " but the spectral fields end at " +
                                         format_nm_6_digits(fields.back().wavelength_nm) + " nm ('" + last_name + "')");
  if (keywords_agree && start && end && fields.size() > 1 && !(*end > *start))
    throw ParseError(source, keyword_line("SPECTRAL_END_NM"),
                     "SPECTRAL_END_NM " + format_nm_6_digits(*end) + " is not above SPECTRAL_START_NM " + format_nm_6_digits(*start) +
                         "; expected the first and last wavelengths of " + std::to_string(fields.size()) + " bands");
  if (keywords_agree && start && end && bands && fields.size() > 1) {
    const double step = (*end - *start) / static_cast<double>(fields.size() - 1);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const double nm = i + 1 == fields.size() ? *end : *start + step * static_cast<double>(i);
      if (!(std::abs(nm - fields[i].wavelength_nm) <= 0.5))
        throw ParseError(source, t.fields[fields[i].column].line,
                         "field '" + t.fields[fields[i].column].name + "' is not on the grid " + format_nm_6_digits(*start) +
                             "-" + format_nm_6_digits(*end) + " nm in " + format_nm_6_digits(*bands) + " bands (expected " +
                             format_nm_6_digits(nm) + " nm) of SPECTRAL_START_NM / SPECTRAL_END_NM / SPECTRAL_BANDS");
      fields[i].wavelength_nm = nm;
    }
  }
  return fields;
}

SpectralTable to_spectral_table(Table&& t, const std::string& source) {
  std::vector<std::string> warnings;
  const auto fields = spectral_fields(t, source, warnings);
  if (t.sets == 0)
    throw ParseError(source, t.data_end_line,
                     "no data sets between BEGIN_DATA (line " + std::to_string(t.data_begin_line) +
                         ") and END_DATA; expected at least one set");
  if (const auto& bad = t.bad_value)
    throw ParseError(source, bad->line,
                     "set " + std::to_string(bad->set + 1) + ", field '" + t.fields[bad->column].name +
                         "': " + number_problem_message(bad->text, bad->problem));

  const std::size_t bands = fields.size();
  Eigen::MatrixXd values(static_cast<Eigen::Index>(bands), static_cast<Eigen::Index>(t.sets));
  for (std::size_t c = 0; c < t.sets; ++c) {
    const double* const set = t.values.data() + c * bands;
    double* const column = values.col(static_cast<Eigen::Index>(c)).data();
    for (std::size_t r = 0; r < bands; ++r) column[r] = set[t.spectral_slot[r]];
  }

  SpectralTable result;
  result.source = source;
  result.warnings = std::move(warnings);
  for (const auto& [key, keyword] : t.keywords) result.metadata[key] = keyword.value;
  if (!t.identifier.empty()) result.metadata["identifier"] = t.identifier;
  result.metadata["format"] = "cgats";

  // Scale (Argyll xspect: values are stored multiplied by SPECTRAL_NORM).
  if (const auto norm = keyword_number(t, "SPECTRAL_NORM", source)) {
    if (!(*norm > 0))
      throw ParseError(source, t.keywords.at("SPECTRAL_NORM").line,
                       "SPECTRAL_NORM is " + t.keywords.at("SPECTRAL_NORM").value + "; expected a positive number");
    values /= *norm;
  } else if (!is_emissive(t) && values.size() > 0 && values.maxCoeff() > 2.0) {
    result.notes.push_back(fmt::format("{}: values up to {:g} and no SPECTRAL_NORM: read as percent, divided by 100",
                                       source, values.maxCoeff()));
    values /= 100.0;
    result.metadata["scale"] = "percent";
  }

  std::vector<std::string> labels = t.label_column ? std::move(t.labels) : std::vector<std::string>(t.sets);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i].empty()) labels[i] = std::to_string(i + 1);

  std::vector<double> wavelengths;
  for (const auto& f : fields) wavelengths.push_back(f.wavelength_nm);
  std::string name = result.metadata_value("DESCRIPTOR").value_or(source);
  if (name.empty()) name = source;
  try {
    result.distributions = MultiSpectralDistributions(std::move(wavelengths), std::move(values), std::move(labels),
                                                      std::move(name));
  } catch (const InvalidArgument& e) {  // not expected: the checks above are those of the constructor
    throw ParseError(source, t.format_begin_line, e.what());
  }
  return result;
}

}  // namespace

SpectralTable read_cgats(std::istream& input, const std::string& source_name) {
  std::ostringstream contents;
  contents << input.rdbuf();
  if (input.bad()) throw ParseError(source_name, 0, "read error");
  return read_cgats_text(contents.view(), source_name);
}

SpectralTable read_cgats_text(std::string_view text, const std::string& source_name) {
  Parser parser(source_name);
  std::vector<Table> tables = parser.parse(text);
  if (tables.empty()) throw ParseError(source_name, 0, "no tables; expected spectral data");
  if (!Parser::has_spectral_fields(tables.back())) {
    const Table& first = tables.front();
    std::string hint;
    if (find_field(first, {"SPECTRAL_NM"}) && find_field(first, {"SPECTRAL_PCT", "SPECTRAL_DEC"}))
      hint = "; the SPECTRAL_NM + SPECTRAL_PCT/SPECTRAL_DEC layout (one wavelength per set) is not supported";
    throw ParseError(source_name, first.format_begin_line,
                     "no SPEC_<nm>/SPECTRAL_<nm> fields; expected spectral data (fields: " + field_list(first.fields) +
                         ")" + hint);
  }
  return to_spectral_table(std::move(tables.back()), source_name);
}

SpectralTable read_cgats_file(const std::string& path) { return read_cgats_text(read_text_file(path), path); }

}  // namespace specshade
