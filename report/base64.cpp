#include "report/base64.hpp"

#include <array>

#include "spectral/errors.hpp"

namespace specshade {

namespace {

constexpr std::string_view kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

template <typename Byte>
std::string encode(const Byte* data, std::size_t size) {
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    const std::uint32_t group = (std::uint32_t{static_cast<std::uint8_t>(data[i])} << 16) |
                                (std::uint32_t{static_cast<std::uint8_t>(data[i + 1])} << 8) |
                                std::uint32_t{static_cast<std::uint8_t>(data[i + 2])};
    out += kAlphabet[(group >> 18) & 63];
    out += kAlphabet[(group >> 12) & 63];
    out += kAlphabet[(group >> 6) & 63];
    out += kAlphabet[group & 63];
  }
  const std::size_t rest = size - i;
  if (rest > 0) {
    std::uint32_t group = std::uint32_t{static_cast<std::uint8_t>(data[i])} << 16;
    if (rest == 2) group |= std::uint32_t{static_cast<std::uint8_t>(data[i + 1])} << 8;
    out += kAlphabet[(group >> 18) & 63];
    out += kAlphabet[(group >> 12) & 63];
    out += rest == 2 ? kAlphabet[(group >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// Value of a base64 character, or -1.
int decode_char(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

}  // namespace

std::string base64_encode(std::span<const std::uint8_t> bytes) { return encode(bytes.data(), bytes.size()); }

std::string base64_encode(std::string_view bytes) { return encode(bytes.data(), bytes.size()); }

std::vector<std::uint8_t> base64_decode(std::string_view text) {
  if (text.size() % 4 != 0)
    throw InvalidArgument("base64: length " + std::to_string(text.size()) + " is not a multiple of 4");
  std::vector<std::uint8_t> out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const std::size_t pad = last ? (text[i + 3] == '=' ? (text[i + 2] == '=' ? 2u : 1u) : 0u) : 0u;
    std::uint32_t group = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const char c = text[i + k];
      int value = 0;
      if (k >= 4 - pad) {
        value = 0;  // '=' checked above
      } else {
        value = decode_char(c);
        if (value < 0)
          throw InvalidArgument("base64: invalid character at offset " + std::to_string(i + k));
      }
      group = (group << 6) | static_cast<std::uint32_t>(value);
    }
    const std::array<std::uint8_t, 3> bytes = {static_cast<std::uint8_t>(group >> 16),
                                               static_cast<std::uint8_t>((group >> 8) & 0xFF),
                                               static_cast<std::uint8_t>(group & 0xFF)};
    if ((pad == 1 && bytes[2] != 0) || (pad == 2 && (bytes[1] != 0 || bytes[2] != 0)))
      throw InvalidArgument("base64: non-zero pad bits in the last group");
    out.insert(out.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(3 - pad));
  }
  return out;
}

}  // namespace specshade
