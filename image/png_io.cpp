#include "image/png_io.hpp"

#include <spng.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "image/atomic_write.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

// libspng reports errors as return codes (no setjmp/longjmp), so the C++ here owns
// everything with ordinary objects; the context is freed by its unique_ptr.
struct ContextDeleter {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using Context = std::unique_ptr<spng_ctx, ContextDeleter>;

Context new_context(int flags, const std::string& what) {
  Context ctx(spng_ctx_new(flags));
  if (!ctx) throw Error(what + ": cannot create the libspng context");
  return ctx;
}

// ---- writing ----

// The sRGB chunk's recommended companions (PNG sec. 11.3.3.5): gAMA 1/2.2 and the cHRM of
// the Rec. 709 primaries and D65, in units of 1e-5.
constexpr std::uint32_t kSrgbGamma = 45455;
constexpr spng_chrm_int kSrgbChromaticities{31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000};

void check_keyword(const std::string& what, const std::string& key) {
  const auto bad = [&](const std::string& why) {
    throw InvalidArgument(what + ": PNG text keyword '" + key + "' " + why);
  };
  if (key.empty() || key.size() > 79) bad("must have 1 to 79 characters");
  for (char c : key)
    if (c < 32 || c > 126) bad("must be printable ASCII");
  if (key.front() == ' ' || key.back() == ' ') bad("must not begin or end with a space");
  if (key.find("  ") != std::string::npos) bad("must not contain consecutive spaces");
}

// The PNG file of `image`, in memory; `what` (the path, or "PNG") prefixes the messages.
std::vector<std::uint8_t> encode(const std::string& what, const Image8& image, const PngWriteOptions& options) {
  std::vector<spng_text> text(options.text.size());
  for (std::size_t i = 0; i < options.text.size(); ++i) {
    const auto& [key, value] = options.text[i];
    check_keyword(what, key);
    if (value.find('\0') != std::string::npos)
      throw InvalidArgument(what + ": PNG text '" + key + "' contains a NUL byte");
    const bool ascii = std::all_of(value.begin(), value.end(), [](char c) { return (c & 0x80) == 0; });
    spng_text& chunk = text[i];
    std::memcpy(chunk.keyword, key.c_str(), key.size() + 1);
    chunk.type = ascii ? SPNG_TEXT : SPNG_ITXT;  // iTXt uncompressed, no language tag
    chunk.length = value.size();
    chunk.text = const_cast<char*>(value.c_str());
    chunk.language_tag = const_cast<char*>("");
    chunk.translated_keyword = const_cast<char*>("");
  }

  const Context ctx = new_context(SPNG_CTX_ENCODER, what);
  const auto check = [&](int status, const char* step) {
    if (status != 0) throw Error(what + ": cannot write PNG (" + step + "): " + spng_strerror(status));
  };
  check(spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1), "buffer");
  spng_ihdr ihdr{};
  ihdr.width = static_cast<std::uint32_t>(image.width());
  ihdr.height = static_cast<std::uint32_t>(image.height());
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR;
  check(spng_set_ihdr(ctx.get(), &ihdr), "IHDR");
  if (options.srgb_chunk) {
    check(spng_set_srgb(ctx.get(), 0), "sRGB");  // rendering intent 0: perceptual
    check(spng_set_gama_int(ctx.get(), kSrgbGamma), "gAMA");
    spng_chrm_int chromaticities = kSrgbChromaticities;
    check(spng_set_chrm_int(ctx.get(), &chromaticities), "cHRM");
  }
  if (!text.empty()) check(spng_set_text(ctx.get(), text.data(), static_cast<std::uint32_t>(text.size())), "text");
  check(spng_encode_image(ctx.get(), image.data(), image.bytes().size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE),
        "image");
  std::size_t length = 0;
  int status = 0;
  void* buffer = spng_get_png_buffer(ctx.get(), &length, &status);
  check(status, "buffer");
  const std::unique_ptr<void, decltype(&std::free)> owned(buffer, &std::free);
  const auto* bytes = static_cast<const std::uint8_t*>(buffer);
  return std::vector<std::uint8_t>(bytes, bytes + length);
}

}  // namespace

void write_png_rgb8(const std::string& path, const Image8& image, const PngWriteOptions& options) {
  const std::vector<std::uint8_t> png = encode(path, image, options);
  AtomicFileWriter writer(path);
  errno = 0;
  writer.stream().write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  writer.stream().flush();
  if (!writer.stream())
    throw Error(path + ": cannot write PNG: write failed: " + (errno != 0 ? std::strerror(errno) : "I/O error"));
  writer.commit();
}

std::vector<std::uint8_t> encode_png_rgb8(const Image8& image, const PngWriteOptions& options) {
  return encode("PNG", image, options);
}

PngImage read_png_rgb8(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": cannot read: no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read: " + std::strerror(errno));
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(path + ": read failed");
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin()))
    throw Error(path + ": not a PNG file (bad signature)");

  const Context ctx = new_context(0, path);
  const auto check = [&](int status) {
    if (status != 0) throw Error(path + ": malformed PNG: " + spng_strerror(status));
  };
  check(spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size()));
  check(spng_set_image_limits(ctx.get(), static_cast<std::uint32_t>(kMaxImageSide),
                              static_cast<std::uint32_t>(kMaxImageSide)));
  spng_ihdr ihdr{};
  check(spng_get_ihdr(ctx.get(), &ihdr));
  std::size_t size = 0;
  check(spng_decoded_image_size(ctx.get(), SPNG_FMT_RGB8, &size));
  const int width = static_cast<int>(ihdr.width), height = static_cast<int>(ihdr.height);
  if (size != 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw Error(path + ": malformed PNG: unexpected decoded size");
  std::vector<std::uint8_t> rgb(size);
  check(spng_decode_image(ctx.get(), rgb.data(), rgb.size(), SPNG_FMT_RGB8, 0));

  PngImage result{Image8(width, height, std::move(rgb)), {}, false};
  std::uint8_t intent = 0;
  result.has_srgb_chunk = spng_get_srgb(ctx.get(), &intent) == 0;
  std::uint32_t text_count = 0;
  if (spng_get_text(ctx.get(), nullptr, &text_count) == 0 && text_count > 0) {
    std::vector<spng_text> text(text_count);
    check(spng_get_text(ctx.get(), text.data(), &text_count));
    for (const spng_text& chunk : text) result.text.emplace_back(chunk.keyword, std::string(chunk.text, chunk.length));
  }
  return result;
}

}  // namespace specshade
