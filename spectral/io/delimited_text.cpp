#include "spectral/io/delimited_text.hpp"

#include <array>
#include <cstring>

#include "spectral/errors.hpp"
#include "spectral/io/text_input.hpp"

namespace specshade {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

}  // namespace

std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

bool DelimitedTextReader::next_record(std::vector<std::string_view>& fields, const std::string& source) {
  fields.clear();
  if (position_ >= text_.size()) return false;
  record_line_ = line_;
  const char* const begin = text_.data();
  const char* const end = begin + text_.size();
  const char* p = begin + position_;
  const char* record_end = nullptr;  // where the record's text ends (its line break or the end)
  const auto is_padding = [this](char c) { return (c == ' ' || c == '\t' || c == '\r') && c != separator_; };
  for (;;) {
    while (p < end && is_padding(*p) && *p != '\n') ++p;
    if (p < end && *p == '"') {
      const std::size_t quote_line = line_;
      const char* const start = ++p;
      bool has_doubled_quote = false;
      for (;; ++p) {
        if (p == end)
          throw ParseError(source, quote_line,
                           "a quoted field opened on this line is not closed; expected a closing '\"' (a '\"' inside "
                           "a quoted field is written '\"\"')");
        if (*p == '"') {
          if (p + 1 < end && p[1] == '"') {
            has_doubled_quote = true;
            ++p;
            continue;
          }
          break;
        }
        if (*p == '\n') ++line_;
      }
      std::string_view field(start, static_cast<std::size_t>(p - start));
      ++p;  // the closing quote
      if (has_doubled_quote) {
        std::string& unescaped = unescaped_.emplace_back();
        for (std::size_t i = 0; i < field.size(); ++i) {
          unescaped.push_back(field[i]);
          if (field[i] == '"') ++i;  // the second quote of ""
        }
        field = unescaped;
      }
      while (p < end && is_padding(*p)) ++p;
      if (p < end && *p != separator_ && *p != '\n')
        throw ParseError(source, line_,
                         "text after the closing quote of a field; expected the separator or the end of the line "
                         "(a '\"' inside a quoted field is written '\"\"')");
      fields.push_back(field);
    } else {
      const char* const start = p;
      while (p < end && *p != separator_ && *p != '\n') ++p;
      fields.push_back(trim_blanks(std::string_view(start, static_cast<std::size_t>(p - start))));
    }
    if (p == end) {
      record_end = end;
      break;
    }
    if (*p == separator_) {
      ++p;
      continue;
    }
    record_end = p;  // the '\n'
    ++p;
    ++line_;
    break;
  }
  const char* const record_begin = begin + position_;
  record_text_ = std::string_view(record_begin, static_cast<std::size_t>(record_end - record_begin));
  if (!record_text_.empty() && record_text_.back() == '\r') record_text_.remove_suffix(1);
  position_ = static_cast<std::size_t>(p - begin);
  return true;
}

char DelimitedTextReader::decimal_mark(std::string_view field) const {
  const bool comma_allowed = separator_ == ';' || separator_ == '\t';
  return comma_allowed && field.find(',') != std::string_view::npos ? ',' : '.';
}

bool DelimitedTextReader::next_number_record(std::span<const FieldKind> kinds, std::vector<double>& values,
                                             std::vector<std::string_view>* texts) {
  if (texts != nullptr) texts->clear();
  if (kinds.empty()) return false;
  return separator_ == kBlankSeparated ? scan_number_record<true>(kinds, values, texts)
                                       : scan_number_record<false>(kinds, values, texts);
}

// kBlanks: blank-separated text; else fields separated by separator_.
template <bool kBlanks>
bool DelimitedTextReader::scan_number_record(std::span<const FieldKind> kinds, std::vector<double>& values,
                                             std::vector<std::string_view>* texts) {
  const char* const begin = text_.data();
  const char* const end = begin + text_.size();
  const char* p = begin + position_;
  const std::size_t values_before = values.size();
  const char separator = separator_;
  // Blanks around a field: between fields of blank-separated text, padding otherwise.
  const auto is_padding = [&](char c) {
    if constexpr (kBlanks) return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
    else return (c == ' ' || c == '\t' || c == '\r') && c != separator;
  };
  // Where a field ends: a separator (kBlanks: a blank), the line break or the end of the text.
  const auto ends_field = [&](const char* q) { return q == end || *q == '\n' || *q == separator || is_padding(*q); };
  const auto fail = [&] {
    values.resize(values_before);
    if (texts != nullptr) texts->clear();
    return false;
  };
  for (std::size_t field = 0;; ++field) {
    while (p < end && is_padding(*p)) ++p;
    if constexpr (kBlanks) {
      // Fields end at the line break or at a comment.
      if (p == end || *p == '\n' || *p == '#') {
        if (field != kinds.size()) return fail();
        break;
      }
      if (field == kinds.size()) return fail();
    }
    if (kinds[field] == FieldKind::Text) {
      const char* const start = p;
      if (p < end && *p == '"') {
        if constexpr (!kBlanks) return fail();
        const char* close = p + 1;
        while (close < end && *close != '"' && *close != '\n') ++close;
        // Not closed on its line, or with a doubled quote to unescape.
        if (close == end || *close == '\n' || (close + 1 < end && close[1] == '"')) return fail();
        p = close + 1;
      } else if constexpr (kBlanks) {
        while (!ends_field(p)) ++p;
      } else {  // blanks inside the field are part of it
        while (p < end && *p != separator && *p != '\n') ++p;
      }
      if (texts != nullptr) texts->push_back(trim_blanks(std::string_view(start, static_cast<std::size_t>(p - start))));
    } else {
      double value = 0;
      const char* stop = parse_finite_number_prefix(p, end, last_decimal_mark_, value);
      if (stop == nullptr || !ends_field(stop)) {
        // Not a number in the last number's mark: in the mark of this field, if that differs.
        const char* field_end = p;
        while (!ends_field(field_end)) ++field_end;
        const char mark = decimal_mark(std::string_view(p, static_cast<std::size_t>(field_end - p)));
        if (mark == last_decimal_mark_) return fail();
        last_decimal_mark_ = mark;
        stop = parse_finite_number_prefix(p, end, mark, value);
        if (stop != field_end) return fail();
      }
      values.push_back(value);
      p = stop;
    }
    if constexpr (kBlanks) {
      if (!ends_field(p)) return fail();  // e.g. "A1"0.5: the caller splits that
    } else {
      while (p < end && is_padding(*p)) ++p;
      const bool last_field = p == end || *p == '\n';
      if (last_field != (field + 1 == kinds.size())) return fail();
      if (last_field) break;
      if (*p != separator) return fail();
      ++p;
    }
  }
  if constexpr (kBlanks) {
    if (p < end && *p == '#') {  // the comment, to the end of the line
      const void* const newline = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
      p = newline == nullptr ? end : static_cast<const char*>(newline);
    }
  }
  record_line_ = line_;
  const char* const record_begin = begin + position_;
  record_text_ = std::string_view(record_begin, static_cast<std::size_t>(p - record_begin));
  if (!record_text_.empty() && record_text_.back() == '\r') record_text_.remove_suffix(1);
  if (p < end) {  // the '\n'
    ++p;
    ++line_;
  }
  position_ = static_cast<std::size_t>(p - begin);
  return true;
}

bool DelimitedTextReader::next_line(std::string_view& line) {
  if (position_ >= text_.size()) return false;
  record_line_ = line_;
  std::size_t newline = text_.find('\n', position_);
  if (newline == std::string_view::npos) newline = text_.size();
  line = text_.substr(position_, newline - position_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  record_text_ = line;
  position_ = newline == text_.size() ? newline : newline + 1;
  if (newline != text_.size()) ++line_;
  return true;
}

bool DelimitedTextReader::skip_blank_or_comment_line(std::string_view& comment) {
  std::size_t p = position_;
  while (p < text_.size() && is_blank(text_[p])) ++p;
  if (p < text_.size() && text_[p] != '\n' && text_[p] != '#') return false;
  if (p >= text_.size()) {
    if (p == position_) return false;  // the end of the text
    comment = {};
    position_ = p;
    return true;
  }
  std::size_t newline = text_.find('\n', p);
  if (newline == std::string_view::npos) newline = text_.size();
  comment = text_[p] == '#' ? trim_blanks(text_.substr(p + 1, newline - p - 1)) : std::string_view();
  position_ = newline == text_.size() ? newline : newline + 1;
  if (newline != text_.size()) ++line_;
  return true;
}

char detect_separator(std::string_view text) {
  // ',' is also the decimal mark of the files that use ';' or tab, so those two are looked
  // for first: the separator is the one present on most of the first lines.
  constexpr std::size_t kLinesLooked = 50;
  constexpr std::size_t kBytesLooked = 1 << 16;  // of a file of long lines, the first part
  text = text.substr(0, kBytesLooked);
  std::array<std::size_t, 2> lines_with{0, 0};  // ';', tab
  std::size_t lines = 0;
  std::size_t position = 0;
  while (position < text.size() && lines < kLinesLooked) {
    std::size_t newline = text.find('\n', position);
    if (newline == std::string_view::npos) newline = text.size();
    const std::string_view line = trim_blanks(text.substr(position, newline - position));
    position = newline + 1;
    if (line.empty() || line.front() == '#') continue;
    ++lines;
    bool quoted = false;
    std::array<bool, 2> has{false, false};
    for (const char c : line) {
      if (c == '"') quoted = !quoted;
      if (quoted) continue;
      has[0] = has[0] || c == ';';
      has[1] = has[1] || c == '\t';
    }
    lines_with[0] += has[0] ? 1 : 0;
    lines_with[1] += has[1] ? 1 : 0;
  }
  if (lines == 0) return ',';
  if (2 * lines_with[0] > lines) return ';';
  if (2 * lines_with[1] > lines) return '\t';
  return ',';
}

}  // namespace specshade
