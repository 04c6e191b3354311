#pragma once
// Records of delimiter-separated text (CSV, semicolon-separated, TSV) as RFC 4180 defines
// them: records end at LF or CRLF, fields are separated by one separator character, and a
// field in double quotes may hold separators, line breaks and doubled quotes ("" is one ").
// Beyond RFC 4180, as spreadsheets export: spaces and tabs around a field (outside its
// quotes) are not part of it, a lone CR before LF is dropped, and the separator may be ';'
// or tab.
//
// One pass over the text, no copy of a field but of a quoted one holding "" (rare): the
// fields are views into the text, valid while the text and the reader live.

#include <cstddef>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace specshade {

class DelimitedTextReader {
 public:
  DelimitedTextReader(std::string_view text, char separator) : text_(text), separator_(separator) {}

  // The next record's fields into fields (cleared first); false at the end of the text. A
  // blank line is a record of one empty field. Throws ParseError(source, line, ...) for a
  // quote left open at the end of the text.
  bool next_record(std::vector<std::string_view>& fields, const std::string& source);

  // Consumes the next line if it is blank or, after blanks, starts with '#' (a comment):
  // true, with comment set to the comment's text ('#' and blanks at either end removed; empty
  // for a blank line). False, consuming nothing, at a record or at the end of the text.
  bool skip_blank_or_comment_line(std::string_view& comment);

  bool at_end() const { return position_ >= text_.size(); }

  // The fast path of a row of numbers: reads the next record straight from the text when it
  // has exactly field_count fields, the first leading_text_fields of them unquoted text (their
  // views, trimmed, into leading_text) and the others each an unquoted number by
  // parse_finite_number_prefix (text_input.hpp; with ',' as the decimal mark where a number
  // stops at ',' and the separator is not ','), padded only by blanks, and appends the
  // numbers to values. Returns false otherwise, consuming nothing and leaving values as it
  // was: the caller then reads the record with next_record, which tells what is wrong.
  bool next_number_record(std::vector<double>& values, std::size_t field_count, std::size_t leading_text_fields = 0,
                          std::vector<std::string_view>* leading_text = nullptr);

  // Where the reader is, to come back to (a record the caller wants to read again).
  struct Mark {
    std::size_t position, line;
  };
  Mark mark() const { return {position_, line_}; }
  void rewind(Mark m) { position_ = m.position, line_ = m.line; }

  // The line on which the last record started (1-based), and that record's text as written
  // (without its line break), e.g. to read a comment line whole.
  std::size_t record_line() const { return record_line_; }
  std::string_view record_text() const { return record_text_; }

 private:
  std::string_view text_;
  char separator_;
  std::size_t position_ = 0;
  std::size_t line_ = 1;  // line of position_
  std::size_t record_line_ = 0;
  char decimal_mark_ = '.';  // of next_number_record's last number that needed a choice
  std::string_view record_text_;
  std::deque<std::string> unescaped_;  // quoted fields with "" in them, kept for the views
};

// The separator of text: ';' if it occurs (outside quotes) on more than half of the first 50
// lines that are not blank or '#' comments (within the first 64 KiB), else tab by the same rule, else ','. (';' and tab
// first, because their files write ',' as the decimal mark.)
char detect_separator(std::string_view text);

// s without spaces, tabs and CRs at either end.
std::string_view trim_blanks(std::string_view s);

}  // namespace specshade
