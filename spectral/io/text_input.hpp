#pragma once
// Text input shared by every reader of text files (spectral CSV, CGATS, scene JSON): reading a
// whole file, the UTF-8 byte order mark, and numbers.
//
// Numbers. A token is a number when all of it is
//     [+ or -] digits [. digits] [(e or E) [+ or -] digits]      (. is the decimal mark)
// with digits before or after the point (".5" and "5." are numbers, "." is not), as
// std::from_chars reads it in chars_format::general, plus one optional leading '+'. Nothing
// else: no whitespace, no second sign ("+-1"), no hexadecimal, no digit separators. The value
// is the correctly rounded double (fast_float: bit-identical to std::from_chars).
//
// Not finite: the spellings of kNonFiniteSpellings, in any case, with one optional sign, and
// nan(chars) with letters, digits or '_' between the parentheses — what C, C++ and MSVC
// print for NaN and infinity — are never numbers, and are reported as such (a file holding
// "nan" is a file with a hole, not one with a typo). A value beyond the range of double
// (1e999 overflows to infinity, 1e-400 underflows to zero) is reported as out of range;
// subnormal values (down to 4.9e-324) are numbers.

#include <array>
#include <string>
#include <string_view>

namespace specshade {

// The whole file at path, bytes as they are. Throws ParseError(path, 0, "cannot open file for
// reading") when the file does not exist, is a directory, or cannot be read to its end.
std::string read_text_file(const std::string& path);

// text without a UTF-8 byte order mark (EF BB BF) at its start.
std::string_view without_utf8_bom(std::string_view text);

// The spellings, lower case and unsigned, of NaN and infinity that are not numbers: C and
// C++ (nan, inf, infinity) and the MSVC runtime (1.#inf, 1.#ind, 1.#qnan, 1.#snan).
inline constexpr std::array<std::string_view, 7> kNonFiniteSpellings{"nan",    "inf",    "infinity", "1.#inf",
                                                                     "1.#ind", "1.#qnan", "1.#snan"};

// Whether token spells NaN or infinity (by the rule above).
bool is_non_finite_spelling(std::string_view token);

enum class NumberProblem {
  None,               // a finite number
  NotANumber,         // not a number by the grammar above
  NonFiniteSpelling,  // a spelling of NaN or infinity
  OutOfRange,         // a number beyond the range of double
};

struct ParsedNumber {
  double value = 0;  // when problem is None
  NumberProblem problem = NumberProblem::None;

  bool ok() const { return problem == NumberProblem::None; }
};

// token read as a finite number, or why it is not one. decimal_mark is '.' or, for the files
// of locales that write 0,5 (read where the separator is not ','), ','.
ParsedNumber parse_finite_number(std::string_view token, char decimal_mark = '.');

// The finite number at the start of [first, last), by the grammar above, for readers that
// parse in place: a pointer past it, with its value in value; nullptr when there is none or
// it is not finite (parse the token with parse_finite_number to say why). What follows the
// number is the caller's to check.
const char* parse_finite_number_prefix(const char* first, const char* last, char decimal_mark, double& value);

// What the readers say of a token that is not a finite number, after their "where: ":
//   NotANumber         expected a number, found 'n/a'
//   NonFiniteSpelling  'NaN' is not a finite number
//   OutOfRange         expected a number, found '1e999', beyond the range of double
std::string number_problem_message(std::string_view token, NumberProblem problem);

}  // namespace specshade
