#include "spectral/io/text_input.hpp"

#include <fast_float/fast_float.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "spectral/ascii_case.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

// nan(n-char-sequence) of C and C++ (strtod, std::from_chars): letters, digits and '_'.
bool is_nan_with_payload(std::string_view unsigned_token) {
  if (unsigned_token.size() < 5 || !equals_ignoring_case(unsigned_token.substr(0, 4), "nan(") ||
      unsigned_token.back() != ')')
    return false;
  const std::string_view payload = unsigned_token.substr(4, unsigned_token.size() - 5);
  return std::all_of(payload.begin(), payload.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// Whether the significand of a number (the part before its exponent) has a non-zero digit:
// a number that does and reads as zero has underflowed.
bool has_nonzero_significand(const char* first, const char* last) {
  for (; first != last; ++first) {
    if (*first == 'e' || *first == 'E') return false;
    if (*first >= '1' && *first <= '9') return true;
  }
  return false;
}

// The number at the start of [first, last) by the grammar of text_input.hpp, finite or not:
// a pointer past it (nullptr when there is none), its value in value, and in in_range
// whether it is a finite double. Not in range: what fast_float reads as NaN or infinity (its
// spellings, and an overflow) and an underflow to zero.
inline const char* scan_number(const char* first, const char* last, char decimal_mark, double& value, bool& in_range) {
  // std::from_chars and fast_float take '-' only; one '+' is taken here.
  if (first < last && *first == '+') {
    ++first;
    if (first < last && (*first == '+' || *first == '-')) return nullptr;
  }
  if (first == last) return nullptr;
  const auto [stop, error] = fast_float::from_chars_advanced(
      first, last, value, fast_float::parse_options(fast_float::chars_format::general, decimal_mark));
  if (error != std::errc()) return nullptr;
  in_range = std::isfinite(value) && !(value == 0.0 && has_nonzero_significand(first, stop));
  return stop;
}

}  // namespace

std::string read_text_file(const std::string& path) {
  const auto cannot_open = [&path] { return ParseError(path, 0, "cannot open file for reading"); };
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw cannot_open();
  std::ifstream input(path, std::ios::binary);
  if (!input) throw cannot_open();
  std::string text;
  if (const auto size = std::filesystem::file_size(path, error); !error) text.reserve(size);
  std::array<char, 1 << 16> chunk;
  while (input) {
    input.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(input.gcount()));
  }
  if (input.bad() || !input.eof()) throw cannot_open();
  return text;
}

std::string_view without_utf8_bom(std::string_view text) {
  return text.starts_with("\xEF\xBB\xBF") ? text.substr(3) : text;
}

bool is_non_finite_spelling(std::string_view token) {
  if (!token.empty() && (token.front() == '+' || token.front() == '-')) token.remove_prefix(1);
  return std::any_of(kNonFiniteSpellings.begin(), kNonFiniteSpellings.end(),
                     [token](std::string_view spelling) { return equals_ignoring_case(token, spelling); }) ||
         is_nan_with_payload(token);
}

ParsedNumber parse_finite_number(std::string_view token, char decimal_mark) {
  const char* const end = token.data() + token.size();
  double value = 0;
  bool in_range = false;
  const char* const stop = scan_number(token.data(), end, decimal_mark, value, in_range);
  const bool whole = stop != nullptr && stop == end;
  if (whole && in_range) return ParsedNumber{value, NumberProblem::None};
  // Not a finite number: a spelling of NaN or infinity ("1.#inf" stops after "1."), a whole
  // number beyond the range of double, or something else.
  if (is_non_finite_spelling(token)) return ParsedNumber{0.0, NumberProblem::NonFiniteSpelling};
  return ParsedNumber{0.0, whole ? NumberProblem::OutOfRange : NumberProblem::NotANumber};
}

const char* parse_finite_number_prefix(const char* first, const char* last, char decimal_mark, double& value) {
  bool in_range = false;
  const char* const stop = scan_number(first, last, decimal_mark, value, in_range);
  return in_range ? stop : nullptr;
}

std::string number_problem_message(std::string_view token, NumberProblem problem) {
  std::string message;
  if (problem == NumberProblem::NonFiniteSpelling) return message.append("'").append(token).append("' is not a finite number");
  message.append("expected a number, found '").append(token).append("'");
  if (problem == NumberProblem::OutOfRange) message.append(", beyond the range of double");
  return message;
}

}  // namespace specshade
