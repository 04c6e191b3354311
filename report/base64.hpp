#pragma once
// Base64 (RFC 4648 sec. 4: the standard alphabet A-Z a-z 0-9 + /, "=" padding, no line
// breaks), for embedding PNG images in HTML as data: URLs (RFC 2397).
// Written here because it is twenty lines and Debian 12 packages no maintained C++ base64
// library (libb64 is unmaintained); OpenSSL's EVP_EncodeBlock would add a dependency the
// engine has no other use for.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace specshade {

// The base64 encoding of bytes: 4 characters for every 3 bytes, the last group padded.
std::string base64_encode(std::span<const std::uint8_t> bytes);
std::string base64_encode(std::string_view bytes);

// The bytes of a padded base64 string (length a multiple of 4, "=" only at the end, no
// whitespace). Throws InvalidArgument for anything else, including non-zero pad bits
// (RFC 4648 sec. 3.5: such data is rejected, so each byte string has one encoding).
std::vector<std::uint8_t> base64_decode(std::string_view text);

}  // namespace specshade
