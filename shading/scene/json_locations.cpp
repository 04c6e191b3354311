#include "shading/scene/json_locations.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "spectral/io/text_input.hpp"

namespace specshade::json_locations {

JsonPath JsonPath::key(std::string_view k) const {
  std::string escaped;
  for (const char c : k) escaped += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return {display.empty() ? std::string(k) : display + "." + std::string(k), pointer + "/" + escaped};
}

JsonPath JsonPath::index(std::size_t i) const {
  return {display + "[" + std::to_string(i) + "]", pointer + "/" + std::to_string(i)};
}

std::string where(const JsonPath& object) { return object.is_root() ? "at the top level" : "in " + object.display; }

bool is_json_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::size_t line_at(std::string_view text, std::size_t index) {
  index = std::min(index, text.size());
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(index), '\n'));
}

LineTable::LineTable(std::string_view text, const std::string& source) : text_(text), source_(source) {
  at_ = text_.size() - without_utf8_bom(text_).size();
  value(JsonPath{}, 0);
}

std::size_t LineTable::lookup(const std::unordered_map<std::string, std::size_t>& lines, const JsonPath& p) {
  const auto it = lines.find(p.pointer);
  return it == lines.end() ? 0 : it->second;
}

void LineTable::advance() {
  if (more() && text_[at_] == '\n') ++line_;
  ++at_;
}

void LineTable::skip_space() {
  while (more() && is_json_space(text_[at_])) advance();
}

// A string token (at its opening quote), decoded only when it has escapes.
std::string LineTable::string_token() {
  const std::size_t start = at_;
  advance();
  bool escaped = false;
  while (more() && text_[at_] != '"') {
    if (text_[at_] == '\\') {
      escaped = true;
      advance();
    }
    advance();
  }
  advance();
  const std::string_view token = text_.substr(start, at_ - start);
  if (!escaped) return std::string(token.substr(1, token.size() - 2));
  return nlohmann::json::parse(token).get<std::string>();
}

void LineTable::value(const JsonPath& path, int depth) {
  skip_space();
  values_[path.pointer] = line_;
  const char c = peek();
  if (c == '{' || c == '[') {
    if (depth >= kMaxDepth)
      throw ParseError(source_, line_, "malformed scene: nested deeper than " + std::to_string(kMaxDepth) + " levels");
    advance();
    skip_space();
    const char close = c == '{' ? '}' : ']';
    for (std::size_t i = 0; more() && peek() != close; ++i) {
      JsonPath child;
      if (c == '{') {
        const std::size_t key_line = line_;
        const std::string key = string_token();
        child = path.key(key);
        if (!keys_.emplace(child.pointer, key_line).second)
          throw ParseError(source_, key_line, "duplicate key \"" + key + "\" " + where(path));
        skip_space();
        advance();  // ':'
      } else {
        child = path.index(i);
      }
      value(child, depth + 1);
      skip_space();
      if (peek() == ',') advance();
      skip_space();
    }
    advance();  // the closing bracket
  } else if (c == '"') {
    string_token();
  } else {
    while (more() && !is_json_space(peek()) && peek() != ',' && peek() != ']' && peek() != '}') advance();
  }
}

std::string json_error_detail(const std::string& what) {
  std::string detail = what;
  if (const auto bracket = detail.find("] "); detail.starts_with("[json.exception.") && bracket != std::string::npos)
    detail.erase(0, bracket + 2);
  if (detail.starts_with("parse error"))
    if (const auto colon = detail.find(": "); colon != std::string::npos) detail.erase(0, colon + 2);
  return detail;
}

ParseError malformed_json(std::string_view text, const std::string& source, std::size_t byte, const std::string& what) {
  const std::string detail = json_error_detail(what);
  std::size_t index = byte == 0 ? 0 : byte - 1;
  if (index >= text.size()) {
    // End of input: report the last line with content.
    std::size_t last = text.size();
    while (last > 0 && is_json_space(text[last - 1])) --last;
    return ParseError(source, line_at(text, last == 0 ? 0 : last - 1), "malformed JSON: " + detail);
  }
  const std::size_t line_start = text.rfind('\n', index == 0 ? 0 : index - 1);
  const std::size_t column = line_start == std::string_view::npos || index == 0 ? index + 1 : index - line_start;
  return ParseError(source, line_at(text, index), "malformed JSON at column " + std::to_string(column) + ": " + detail);
}

ParseError unlocated_json_error(std::string_view text, const std::string& source, const std::string& what) {
  std::size_t line = 0;
  const auto open = what.find('\''), close = what.rfind('\'');
  if (open != std::string::npos && close > open)
    if (const auto at = text.find(std::string_view(what).substr(open + 1, close - open - 1)); at != std::string_view::npos)
      line = line_at(text, at);
  return ParseError(source, line, "malformed JSON: " + json_error_detail(what));
}

}  // namespace specshade::json_locations
