#include "image/png_io.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "image/atomic_write.hpp"
#include "spectral/colour/colour_space.hpp"
#include "spectral/errors.hpp"

namespace specshade {

// libpng reports errors by longjmp to the setjmp in the function that created the png
// struct (its C error model; throwing C++ exceptions through libpng's C frames is not safe).
// A longjmp must not skip a C++ object with a non-trivial destructor ([csetjmp.syn]), so:
// - encode_png / decode_png hold only plain locals, and allocate inside libpng with
//   png_malloc (freed on both paths);
// - the callbacks below hold no such objects either, and put messages into a fixed buffer;
// - everything owning (strings, vectors, the output file) lives in the calling C++ frame.

namespace {

struct PngContext {
  char message[256] = {};
};

void set_message(PngContext* ctx, const char* text) {
  if (ctx->message[0] == '\0' && text != ctx->message) std::snprintf(ctx->message, sizeof ctx->message, "%s", text);
}

void on_error(png_structp png, png_const_charp message) {
  set_message(static_cast<PngContext*>(png_get_error_ptr(png)), message != nullptr ? message : "libpng error");
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // warnings (e.g. a bad optional chunk) are not fatal

// ---- writing ----

struct PngWriteContext : PngContext {
  std::ostream* out = nullptr;
};

void write_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* ctx = static_cast<PngWriteContext*>(png_get_io_ptr(png));
  errno = 0;
  ctx->out->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
  if (!*ctx->out) {
    std::snprintf(ctx->message, sizeof ctx->message, "write failed: %s",
                  errno != 0 ? std::strerror(errno) : "I/O error");
    png_error(png, ctx->message);
  }
}

void flush_bytes(png_structp png) {
  auto* ctx = static_cast<PngWriteContext*>(png_get_io_ptr(png));
  ctx->out->flush();
}

// Encodes the rows; false (with ctx->message) on failure. Plain locals only (see above).
bool encode_png(PngWriteContext* ctx, png_uint_32 width, png_uint_32 height, png_bytepp rows, png_textp text,
                int text_count, bool srgb) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, static_cast<PngContext*>(ctx), on_error, on_warning);
  if (png == nullptr) {
    set_message(ctx, "cannot create the libpng write structure");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    set_message(ctx, "cannot create the libpng info structure");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, ctx, write_bytes, flush_bytes);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (text_count > 0) png_set_text(png, info, text, text_count);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

void check_keyword(const std::string& path, const std::string& key) {
  const auto bad = [&](const std::string& why) {
    throw InvalidArgument(path + ": PNG text keyword '" + key + "' " + why);
  };
  if (key.empty() || key.size() > 79) bad("must have 1 to 79 characters");
  for (char c : key)
    if (c < 32 || c > 126) bad("must be printable ASCII");
  if (key.front() == ' ' || key.back() == ' ') bad("must not begin or end with a space");
  if (key.find("  ") != std::string::npos) bad("must not contain consecutive spaces");
}

// ---- reading ----

struct PngReadContext : PngContext {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t offset = 0;
  // Results, allocated with png_malloc inside decode_png; the caller copies and frees them.
  png_structp png = nullptr;
  png_infop info = nullptr;
  png_bytep pixels = nullptr;
  png_bytepp rows = nullptr;
  png_uint_32 width = 0;
  png_uint_32 height = 0;
};

void read_bytes(png_structp png, png_bytep out, png_size_t length) {
  auto* ctx = static_cast<PngReadContext*>(png_get_io_ptr(png));
  if (length > ctx->size - ctx->offset) png_error(png, "the file is truncated");
  std::memcpy(out, ctx->data + ctx->offset, length);
  ctx->offset += length;
}

void free_decoded(PngReadContext* ctx) {
  if (ctx->png != nullptr) {
    png_free(ctx->png, ctx->rows);
    png_free(ctx->png, ctx->pixels);
    png_destroy_read_struct(&ctx->png, &ctx->info, nullptr);
  }
  ctx->rows = nullptr;
  ctx->pixels = nullptr;
  ctx->png = nullptr;
  ctx->info = nullptr;
}

// Decodes into ctx->pixels as 8-bit RGB; false (with ctx->message, everything freed) on
// failure. On success ctx->png/info stay alive for the text chunks; free_decoded releases
// them. Plain locals only (see above): state that changes after setjmp lives in *ctx.
bool decode_png(PngReadContext* ctx) {
  ctx->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, static_cast<PngContext*>(ctx), on_error, on_warning);
  if (ctx->png == nullptr) {
    set_message(ctx, "cannot create the libpng read structure");
    return false;
  }
  ctx->info = png_create_info_struct(ctx->png);
  if (ctx->info == nullptr) {
    png_destroy_read_struct(&ctx->png, nullptr, nullptr);
    ctx->png = nullptr;
    set_message(ctx, "cannot create the libpng info structure");
    return false;
  }
  if (setjmp(png_jmpbuf(ctx->png))) {
    free_decoded(ctx);
    return false;
  }
  png_set_read_fn(ctx->png, ctx, read_bytes);
  png_set_user_limits(ctx->png, static_cast<png_uint_32>(kMaxImageSide), static_cast<png_uint_32>(kMaxImageSide));
  png_read_info(ctx->png, ctx->info);
  ctx->width = png_get_image_width(ctx->png, ctx->info);
  ctx->height = png_get_image_height(ctx->png, ctx->info);
  const int colour_type = png_get_color_type(ctx->png, ctx->info);
  const int bit_depth = png_get_bit_depth(ctx->png, ctx->info);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(ctx->png);
  if (colour_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(ctx->png);
  if (bit_depth == 16) png_set_scale_16(ctx->png);
  if ((colour_type & PNG_COLOR_MASK_ALPHA) != 0) png_set_strip_alpha(ctx->png);
  if (colour_type == PNG_COLOR_TYPE_GRAY || colour_type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(ctx->png);
  png_set_interlace_handling(ctx->png);
  png_read_update_info(ctx->png, ctx->info);
  const png_size_t row_bytes = png_get_rowbytes(ctx->png, ctx->info);
  if (row_bytes != 3 * static_cast<png_size_t>(ctx->width)) png_error(ctx->png, "unexpected row layout after conversion");
  ctx->pixels = static_cast<png_bytep>(png_malloc(ctx->png, row_bytes * ctx->height));
  ctx->rows = static_cast<png_bytepp>(png_malloc(ctx->png, sizeof(png_bytep) * ctx->height));
  for (png_uint_32 y = 0; y < ctx->height; ++y) ctx->rows[y] = ctx->pixels + y * row_bytes;
  png_read_image(ctx->png, ctx->rows);
  png_read_end(ctx->png, ctx->info);
  return true;
}

}  // namespace

namespace {

// The libpng structures for writing rgb, validated; `what` (the path, or "PNG" in memory)
// prefixes the messages. Pointers into `rgb` and `options`, which must outlive it.
struct PreparedPng {
  std::vector<png_text> text;
  std::vector<png_bytep> rows;
};

PreparedPng prepare_png(const std::string& what, int width, int height, const std::vector<std::uint8_t>& rgb,
                        const PngWriteOptions& options) {
  try {
    validate_image_size(width, height, "PNG");
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(what + ": " + e.what());
  }
  const std::size_t expected = 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (rgb.size() != expected)
    throw InvalidArgument(what + ": " + std::to_string(rgb.size()) + " bytes of RGB for a " + std::to_string(width) +
                          " x " + std::to_string(height) + " image, which needs " + std::to_string(expected));
  PreparedPng prepared;
  prepared.text.resize(options.text.size());
  for (std::size_t i = 0; i < options.text.size(); ++i) {
    const auto& [key, value] = options.text[i];
    check_keyword(what, key);
    if (value.find('\0') != std::string::npos)
      throw InvalidArgument(what + ": PNG text '" + key + "' contains a NUL byte");
    const bool ascii = std::all_of(value.begin(), value.end(), [](char c) { return (c & 0x80) == 0; });
    png_text& text = prepared.text[i];
    text.compression = ascii ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
    text.key = const_cast<char*>(key.c_str());
    text.text = const_cast<char*>(value.c_str());
    text.text_length = ascii ? value.size() : 0;
    text.itxt_length = ascii ? 0 : value.size();
    text.lang = nullptr;
    text.lang_key = nullptr;
  }
  prepared.rows.resize(static_cast<std::size_t>(height));
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
  for (std::size_t y = 0; y < prepared.rows.size(); ++y)
    prepared.rows[y] = const_cast<png_bytep>(rgb.data() + y * row_bytes);
  return prepared;
}

void encode_prepared(const std::string& what, int width, int height, PreparedPng& prepared, bool srgb,
                     std::ostream& out) {
  PngWriteContext ctx;
  ctx.out = &out;
  if (!encode_png(&ctx, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), prepared.rows.data(),
                  prepared.text.empty() ? nullptr : prepared.text.data(), static_cast<int>(prepared.text.size()),
                  srgb))
    throw Error(what + ": cannot write PNG: " + ctx.message);
}

}  // namespace

void write_png_rgb8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb,
                    const PngWriteOptions& options) {
  PreparedPng prepared = prepare_png(path, width, height, rgb, options);
  AtomicFileWriter writer(path);
  encode_prepared(path, width, height, prepared, options.srgb_chunk, writer.stream());
  writer.commit();
}

std::vector<std::uint8_t> encode_png_rgb8(int width, int height, const std::vector<std::uint8_t>& rgb,
                                          const PngWriteOptions& options) {
  const std::string what = "PNG";
  PreparedPng prepared = prepare_png(what, width, height, rgb, options);
  std::ostringstream out(std::ios::binary);
  encode_prepared(what, width, height, prepared, options.srgb_chunk, out);
  const std::string bytes = std::move(out).str();
  return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

PngImageRGB8 read_png_rgb8(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": cannot read: no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read: " + std::strerror(errno));
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(path + ": read failed");
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) throw Error(path + ": not a PNG file (bad signature)");

  PngReadContext ctx;
  ctx.data = bytes.data();
  ctx.size = bytes.size();
  if (!decode_png(&ctx)) throw Error(path + ": malformed PNG: " + ctx.message);
  // From here on only non-failing libpng calls; the guard frees on every path.
  struct Release {
    PngReadContext* ctx;
    ~Release() { free_decoded(ctx); }
  } release{&ctx};

  PngImageRGB8 result;
  result.width = static_cast<int>(ctx.width);
  result.height = static_cast<int>(ctx.height);
  result.rgb.assign(ctx.pixels, ctx.pixels + 3 * static_cast<std::size_t>(ctx.width) * ctx.height);
  result.has_srgb_chunk = png_get_valid(ctx.png, ctx.info, PNG_INFO_sRGB) != 0;
  png_textp text = nullptr;
  int text_count = 0;
  png_get_text(ctx.png, ctx.info, &text, &text_count);
  for (int i = 0; i < text_count; ++i) {
    const std::size_t length = text[i].compression > 0 ? text[i].itxt_length : text[i].text_length;
    result.text.emplace_back(text[i].key, std::string(text[i].text, length));
  }
  return result;
}

std::vector<std::uint8_t> encode_srgb8(const ImageRGB& linear) {
  std::vector<std::uint8_t> bytes(3 * linear.pixel_count());
  const float* values = linear.data();
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const float v = values[i];
    const double clamped = std::isnan(v) ? 0.0 : std::clamp(static_cast<double>(v), 0.0, 1.0);
    bytes[i] = static_cast<std::uint8_t>(std::lround(255.0 * srgb_encode(clamped)));
  }
  return bytes;
}

}  // namespace specshade
