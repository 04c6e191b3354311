#pragma once
// Records of delimiter-separated text (CSV, semicolon-separated, TSV) as RFC 4180 defines
// them: records end at LF or CRLF, fields are separated by one separator character, and a
// field in double quotes may hold separators, line breaks and doubled quotes ("" is one ").
// Beyond RFC 4180, as spreadsheets export: spaces and tabs around a field (outside its
// quotes) are not part of it, a lone CR before LF is dropped, and the separator may be ';'
// or tab.
//
// Blank-separated text (separator kBlankSeparated), the data of CGATS.17 (ISO 28178): fields
// are separated by runs of blanks (space, tab, CR, VT, FF), a field that starts with '"' is a
// string up to the next lone '"' on the same line, and '#' at the start of a field begins a
// comment that runs to the end of the line. Of such text the reader reads rows of numbers
// (next_number_record) and whole lines (next_line); the lines next_number_record refuses are
// the caller's to split, with its own messages (next_record and skip_blank_or_comment_line
// are for the separators above).
//
// One pass over the text, no copy of a field but of a quoted one holding "" (rare): the
// fields are views into the text, valid while the text and the reader live.

#include <cstddef>
#include <deque>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/io/text_input.hpp"

namespace specshade {

// What next_number_record reads a field as.
enum class FieldKind : unsigned char {
  Text,    // a view of the field, whatever it holds
  Number,  // a number, parsed in place
};

class DelimitedTextReader {
 public:
  // The separator of blank-separated text.
  static constexpr char kBlankSeparated = ' ';

  // separator: ',', ';', tab or kBlankSeparated.
  DelimitedTextReader(std::string_view text, char separator) : text_(text), separator_(separator) {}

  // The next record's fields into fields (cleared first); false at the end of the text. A
  // blank line is a record of one empty field. Throws ParseError(source, line, ...) for a
  // quote left open at the end of the text.
  bool next_record(std::vector<std::string_view>& fields, const std::string& source);

  // Consumes the next line if it is blank or, after blanks, starts with '#' (a comment):
  // true, with comment set to the comment's text ('#' and blanks at either end removed; empty
  // for a blank line). False, consuming nothing, at a record or at the end of the text.
  bool skip_blank_or_comment_line(std::string_view& comment);

  // The next line as written into line, without its line break (LF, or CRLF); false at the
  // end of the text. A last line without a line break is a line. Its number is record_line().
  bool next_line(std::string_view& line);

  bool at_end() const { return position_ >= text_.size(); }

  // The fast path of a row of numbers: reads the next record straight from the text when it
  // has exactly kinds.size() fields, each of its kind, and they are simple: a Number field an
  // unquoted number by parse_finite_number_prefix (text_input.hpp) in the decimal mark of
  // decimal_mark below, followed only by blanks; a Text field unquoted or, in blank-separated
  // text, quoted on one line without a doubled quote (and followed by a blank or the end of
  // the line). It appends the numbers to values and the Text fields (trimmed; a quoted one
  // with its quotes, so that "END_DATA" is told from END_DATA) to texts (cleared first), and
  // returns true. Otherwise it returns false, consuming nothing and leaving values as it was:
  // the caller then reads the record another way (next_record), which tells what is wrong
  // with it. A blank line, or a comment line of blank-separated text, is never such a record.
  bool next_number_record(std::span<const FieldKind> kinds, std::vector<double>& values,
                          std::vector<std::string_view>* texts = nullptr);

  // The decimal mark of field, a number of this text: ',' where the field holds one and the
  // separator is ';' or tab (the files of locales that write 0,5), else '.'. Every number the
  // reader parses, on either path, is read in this mark.
  char decimal_mark(std::string_view field) const;
  // field (a field of next_record, trimmed) read as a number in its decimal mark.
  ParsedNumber number(std::string_view field) const { return parse_finite_number(field, decimal_mark(field)); }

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
  // The decimal mark of next_number_record's last number: tried first on the next (a file of
  // decimal commas parses each number once).
  char last_decimal_mark_ = '.';
  std::string_view record_text_;
  std::deque<std::string> unescaped_;  // quoted fields with "" in them, kept for the views

  template <bool kBlanks>
  bool scan_number_record(std::span<const FieldKind> kinds, std::vector<double>& values,
                          std::vector<std::string_view>* texts);
};

// The separator of text: ';' if it occurs (outside quotes) on more than half of the first 50
// lines that are not blank or '#' comments (within the first 64 KiB), else tab by the same rule, else ','. (';' and tab
// first, because their files write ',' as the decimal mark.)
char detect_separator(std::string_view text);

// s without spaces, tabs and CRs at either end.
std::string_view trim_blanks(std::string_view s);

}  // namespace specshade
