#pragma once
// Where a value of a scene file is: its JSON path, and the line it starts on — what the
// scene reader's messages "FILE:LINE: PATH: MESSAGE" (scene_json.hpp) are made of — and the
// ParseError for text that nlohmann's parser rejects.

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>

#include "spectral/errors.hpp"

namespace specshade::json_locations {

// Objects and arrays nested deeper than this are rejected (the format nests 7 levels).
inline constexpr int kMaxDepth = 64;

// The path of a value: for messages ("objects[1].model.n") and, as an RFC 6901 JSON pointer
// ("/objects/1/model/n"), the key of the line table. The root has empty paths.
struct JsonPath {
  std::string display;
  std::string pointer;

  JsonPath key(std::string_view k) const;
  JsonPath index(std::size_t i) const;
  bool is_root() const { return pointer.empty(); }
};

// "in objects[0]" / "at the top level", for messages about an object's keys.
std::string where(const JsonPath& object);

// The whitespace of RFC 8259.
bool is_json_space(char c);

// The line (1-based) of the character at index in text.
std::size_t line_at(std::string_view text, std::size_t index);

// The line of every value and of every key of a text nlohmann's strict parser has accepted
// (so the scan need not re-validate), by JSON pointer. It also rejects what that parser
// accepts silently: a key given twice in one object (the parser keeps the last), and
// nesting deeper than kMaxDepth. text may start with a UTF-8 byte order mark; text and
// source must outlive the table.
class LineTable {
 public:
  LineTable(std::string_view text, const std::string& source);

  std::size_t value_line(const JsonPath& p) const { return lookup(values_, p); }
  std::size_t key_line(const JsonPath& p) const { return lookup(keys_, p); }  // the key naming p

 private:
  static std::size_t lookup(const std::unordered_map<std::string, std::size_t>& lines, const JsonPath& p);

  bool more() const { return at_ < text_.size(); }
  char peek() const { return more() ? text_[at_] : '\0'; }
  void advance();
  void skip_space();
  std::string string_token();
  void value(const JsonPath& path, int depth);

  std::string_view text_;
  const std::string& source_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
  std::unordered_map<std::string, std::size_t> values_, keys_;
};

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 3,
// column 1: " prefix (the position is reported as the ParseError's line).
std::string json_error_detail(const std::string& what);

// The ParseError for text that nlohmann's parser rejects at byte (1-based, its index of the
// character that failed; past the end for an unexpected end of input).
ParseError malformed_json(std::string_view text, const std::string& source, std::size_t byte, const std::string& what);

// The ParseError for an error nlohmann reports without a position — a number out of double
// range (out_of_range.406 "number overflow parsing '1e400'") — on the line where the quoted
// text first occurs (0 when it does not).
ParseError unlocated_json_error(std::string_view text, const std::string& source, const std::string& what);

}  // namespace specshade::json_locations
