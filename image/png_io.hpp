#pragma once
// PNG input and output, 8-bit RGB (libspng behind this header; callers see the standard
// library only). PNG is ISO/IEC 15948:2003 (W3C PNG, 2nd edition).
//
// Writing goes through a temporary file beside the target, renamed over it when complete
// (image/atomic_write.hpp): an exception leaves an earlier file intact and no temporary
// behind. Errors throw specshade::Error (InvalidArgument for bad arguments) naming the path.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "image/image.hpp"

namespace specshade {

struct PngWriteOptions {
  // Text chunks, e.g. {"Software", "specshade"}: tEXt (PNG sec. 11.3.4.3) for ASCII text,
  // iTXt (sec. 11.3.4.5, UTF-8, uncompressed) otherwise. Keywords: 1-79 printable ASCII
  // characters, no leading, trailing or consecutive spaces; text without NUL bytes.
  std::vector<std::pair<std::string, std::string>> text;
  // Write the sRGB chunk (sec. 11.3.3.5, rendering intent "perceptual") saying the values are
  // sRGB-encoded (IEC 61966-2-1); its recommended gAMA and cHRM companions come with it.
  bool srgb_chunk = false;
};

// Writes the 8-bit RGB image.
// Throws InvalidArgument for a bad text keyword, Error naming the path when the file cannot
// be written (with the PNG library's message if it fails).
void write_png_rgb8(const std::string& path, const Image8& image, const PngWriteOptions& options = {});

// The same PNG as write_png_rgb8 would write, in memory (e.g. for a data: URL in an HTML
// report). Throws InvalidArgument as write_png_rgb8 does, with "PNG" in place of the path.
std::vector<std::uint8_t> encode_png_rgb8(const Image8& image, const PngWriteOptions& options = {});

struct PngImage {
  Image8 image;
  std::vector<std::pair<std::string, std::string>> text;  // tEXt/zTXt/iTXt chunks, in file order
  bool has_srgb_chunk = false;
};

// Reads a PNG as 8-bit RGB: palette and grey are expanded, 16-bit is reduced to 8 bits
// (libspng keeps the high byte), alpha is dropped (not composited). Throws Error naming the path for a missing or
// malformed file.
PngImage read_png_rgb8(const std::string& path);

}  // namespace specshade
