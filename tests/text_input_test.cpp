// Text input shared by the readers (spectral/io/text_input.hpp): whole files, the UTF-8 byte
// order mark, and numbers — their grammar, the spellings of NaN and infinity, the range of
// double, and values bit-identical to std::from_chars.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "spectral/errors.hpp"
#include "spectral/io/text_input.hpp"
#include "temporary_directory.hpp"

namespace specshade {
namespace {

// std::from_chars over the whole token (with the one leading '+' the readers take), or
// nullopt; the reference the fast_float parse must equal bit for bit.
std::optional<double> from_chars_reference(std::string_view token, std::errc* error_out = nullptr) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error_out) *error_out = error;
  if (error != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

void expect_problem(std::string_view token, NumberProblem expected) {
  const ParsedNumber parsed = parse_finite_number(token);
  EXPECT_EQ(parsed.problem, expected) << "'" << token << "'";
  EXPECT_FALSE(parsed.ok()) << "'" << token << "'";
}

TEST(TextInput, NumbersOfTheGrammar) {
  const std::vector<std::pair<std::string, double>> numbers{
      {"0", 0.0},       {"380", 380.0},   {"-0.5", -0.5},     {"+0.25", 0.25},  {".5", 0.5},
      {"5.", 5.0},      {"3.80e+02", 380}, {"4.8000E-02", 0.048}, {"103.000e-3", 0.103}, {"1e5", 1e5},
      {"-1E-5", -1e-5}, {"007", 7.0},     {"1.7976931348623157e308", 1.7976931348623157e308}};
  for (const auto& [token, value] : numbers) {
    const ParsedNumber parsed = parse_finite_number(token);
    ASSERT_TRUE(parsed.ok()) << token;
    EXPECT_EQ(parsed.value, value) << token;
  }
  EXPECT_TRUE(std::signbit(parse_finite_number("-0").value));
}

TEST(TextInput, NotNumbers) {
  for (std::string_view token : {"", "+", "-", ".", "e5", "1e", "1e+", "+-1", "-+1", "++1", "--1", " 1", "1 ", "\v1",
                                 "0x10", "1_000", "1,5", "n/a", "0.2x", "20.1.2", "infinit", "infx", "nan(", "nan(a-b)",
                                 "1.#inf0", "+ 1"})
    expect_problem(token, NumberProblem::NotANumber);
}

// One rule for every reader: the spellings of kNonFiniteSpellings in any case with one sign,
// and nan(chars).
TEST(TextInput, SpellingsOfNanAndInfinityAreNotFinite) {
  for (std::string_view token : {"nan", "NaN", "-nan", "+NAN", "inf", "-inf", "+Inf", "infinity", "-Infinity",
                                 "INFINITY", "1.#INF", "-1.#INF", "1.#inf", "1.#IND", "-1.#IND", "1.#QNAN", "1.#qnan",
                                 "1.#SNAN", "nan()", "nan(ind)", "-nan(0x7ff8)", "NaN(snan_1)"}) {
    expect_problem(token, NumberProblem::NonFiniteSpelling);
    EXPECT_TRUE(is_non_finite_spelling(token)) << token;
  }
  for (std::string_view token : {"+-inf", "--nan", "nan)", "1.#", "infinite", "0", "1.5"})
    EXPECT_FALSE(is_non_finite_spelling(token)) << token;
  expect_problem("+-inf", NumberProblem::NotANumber);
}

TEST(TextInput, BeyondTheRangeOfDouble) {
  for (std::string_view token : {"1e999", "-1e999", "1.8e308", "1e-400", "-1e-400", "2e-324", "0.0001e-320"})
    expect_problem(token, NumberProblem::OutOfRange);
  // Zero written with any exponent is zero; the smallest subnormal is a number.
  for (std::string_view token : {"0e999", "0.000e-999", "-0e-400"}) {
    EXPECT_TRUE(parse_finite_number(token).ok()) << token;
    EXPECT_EQ(parse_finite_number(token).value, 0.0) << token;
  }
  EXPECT_EQ(parse_finite_number("4.9406564584124654e-324").value, std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(parse_finite_number("3e-324").value, std::numeric_limits<double>::denorm_min());  // rounds up
  EXPECT_EQ(parse_finite_number("2.2250738585072014e-308").value, std::numeric_limits<double>::min());
}

// A random decimal string: a sign, 1 to 25 significand digits with the point anywhere (or
// none), and an exponent across the whole range of double, subnormals included.
std::string random_decimal(std::mt19937_64& random) {
  std::uniform_int_distribution<int> digit(0, 9), digit_count(1, 25), exponent(-345, 330), coin(0, 3);
  std::string s;
  if (coin(random) == 0) s += '-';
  else if (coin(random) == 0) s += '+';
  const int digits = digit_count(random);
  const int point = std::uniform_int_distribution<int>(-1, digits)(random);  // -1: no point
  for (int i = 0; i < digits; ++i) {
    if (i == point) s += '.';
    s += static_cast<char>('0' + digit(random));
  }
  if (point == digits) s += '.';
  if (coin(random) != 0) {
    s += coin(random) < 2 ? 'e' : 'E';
    const int e = exponent(random);
    if (e >= 0 && coin(random) == 0) s += '+';
    s += std::to_string(e);
  }
  return s;
}

// fast_float is correctly rounded, as libstdc++'s std::from_chars is: the same bits for every
// decimal string, and out of range exactly where std::from_chars says result_out_of_range.
TEST(TextInput, BitIdenticalToFromChars) {
  std::mt19937_64 random(20240611);
  std::size_t compared = 0, out_of_range = 0, subnormal = 0;
  for (int i = 0; i < 400000; ++i) {
    const std::string token = random_decimal(random);
    std::errc error{};
    const std::optional<double> expected = from_chars_reference(token, &error);
    const ParsedNumber parsed = parse_finite_number(token);
    if (error == std::errc::result_out_of_range) {
      EXPECT_EQ(parsed.problem, NumberProblem::OutOfRange) << token;
      ++out_of_range;
      continue;
    }
    ASSERT_TRUE(expected.has_value()) << token;
    ASSERT_TRUE(parsed.ok()) << token;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(parsed.value), std::bit_cast<std::uint64_t>(*expected)) << token;
    if (*expected != 0 && std::abs(*expected) < std::numeric_limits<double>::min()) ++subnormal;
    ++compared;
  }
  EXPECT_GT(compared, 300000u);
  EXPECT_GT(out_of_range, 1000u);
  EXPECT_GT(subnormal, 1000u);

  // Every double written shortest (std::to_chars) and with 17 digits reads back as itself.
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 100000; ++i) {
    const double value = std::bit_cast<double>(bits(random));
    if (!std::isfinite(value)) continue;
    for (const std::chars_format format : {std::chars_format::general, std::chars_format::scientific}) {
      char buffer[64];
      const auto end = format == std::chars_format::general ? std::to_chars(buffer, buffer + 64, value).ptr
                                                             : std::to_chars(buffer, buffer + 64, value, format, 16).ptr;
      const std::string_view token(buffer, static_cast<std::size_t>(end - buffer));
      const ParsedNumber parsed = parse_finite_number(token);
      ASSERT_TRUE(parsed.ok()) << token;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(parsed.value), std::bit_cast<std::uint64_t>(value)) << token;
    }
  }
}

TEST(TextInput, ByteOrderMark) {
  EXPECT_EQ(without_utf8_bom("\xEF\xBB\xBFwavelength_nm"), "wavelength_nm");
  EXPECT_EQ(without_utf8_bom("wavelength_nm"), "wavelength_nm");
  EXPECT_EQ(without_utf8_bom("\xEF\xBB"), "\xEF\xBB");
  EXPECT_EQ(without_utf8_bom(" \xEF\xBB\xBF"), " \xEF\xBB\xBF");  // only at the start
  EXPECT_EQ(without_utf8_bom("\xEF\xBB\xBF\xEF\xBB\xBFx"), "\xEF\xBB\xBFx");  // one mark
}

TEST(TextInput, ReadsWholeFilesAndNamesTheOnesItCannot) {
  const test_support::TemporaryDirectory dir;
  const std::string path = (dir.root() / "bytes.txt").string();
  std::string bytes = "\xEF\xBB\xBF" "a,b\r\n1,2\n";
  bytes += std::string(200000, 'x');  // more than one read chunk
  bytes += '\0';
  bytes += "end";
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(read_text_file(path), bytes);

  const std::string empty = (dir.root() / "empty.txt").string();
  std::ofstream(empty, std::ios::binary).close();
  EXPECT_EQ(read_text_file(empty), "");

  for (const std::string& unreadable : {(dir.root() / "missing.txt").string(), dir.root().string()}) {
    try {
      read_text_file(unreadable);
      ADD_FAILURE() << unreadable << ": no exception";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), unreadable);
      EXPECT_EQ(e.line(), 0u);
      EXPECT_EQ(e.message(), "cannot open file for reading");
    }
  }
}

}  // namespace
}  // namespace specshade
