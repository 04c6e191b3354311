#include "image/exr_header_check.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "spectral/errors.hpp"

namespace specshade {

namespace {

constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) { return a > kSaturated - b ? kSaturated : a + b; }
std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b) {
  return a != 0 && b > kSaturated / a ? kSaturated : a * b;
}

std::string text(std::uint64_t v) { return std::to_string(v); }

// The version field (OpenEXR File Layout, "Version Field"): format version 2 in the low byte,
// then flags.
constexpr std::uint32_t kTiledFlag = 0x200;
constexpr std::uint32_t kNonImageFlag = 0x800;  // deep data
constexpr std::uint32_t kMultiPartFlag = 0x1000;

// Sequential little-endian reads; `what` names the thing being read for the message when the
// file ends first.
class FileReader {
 public:
  explicit FileReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    std::error_code ec;
    size_ = std::filesystem::file_size(path, ec);
    if (!in_ || ec) throw ParseError(path, 0, "cannot open file for reading");
  }

  std::uint64_t size() const { return size_; }
  std::uint64_t position() const { return at_; }
  std::uint64_t remaining() const { return size_ - at_; }

  [[noreturn]] void fail(const std::string& message) const { throw ParseError(path_, 0, message); }

  void read(void* out, std::uint64_t n, std::string_view what) {
    if (n > remaining()) fail_truncated(what);
    in_.read(static_cast<char*>(out), static_cast<std::streamsize>(n));
    if (static_cast<std::uint64_t>(in_.gcount()) != n) fail_truncated(what);  // shorter than its size said
    at_ += n;
  }
  void skip(std::uint64_t n, std::string_view what) {
    if (n > remaining()) fail_truncated(what);
    seek(at_ + n);
  }
  void seek(std::uint64_t at) {
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
    at_ = at;
  }
  std::uint8_t byte(std::string_view what) {
    std::uint8_t b = 0;
    read(&b, 1, what);
    return b;
  }
  std::uint8_t peek(std::string_view what) {
    const std::uint8_t b = byte(what);
    seek(at_ - 1);
    return b;
  }
  std::uint32_t uint32(std::string_view what) {
    std::array<std::uint8_t, 4> b{};
    read(b.data(), b.size(), what);
    return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
  }
  std::int32_t int32(std::string_view what) { return static_cast<std::int32_t>(uint32(what)); }
  // A null-terminated name of at most 255 bytes (OpenEXR's Name::MAX_LENGTH).
  std::string name(std::string_view what) {
    std::string s;
    for (;;) {
      const std::uint8_t c = byte(what);
      if (c == 0) return s;
      if (s.size() == 255) fail(std::string("malformed OpenEXR header: ").append(what).append(" is longer than 255 bytes"));
      s.push_back(static_cast<char>(c));
    }
  }

 private:
  [[noreturn]] void fail_truncated(std::string_view what) const {
    fail("malformed OpenEXR file: it ends (at " + text(size_) + " bytes) inside " + std::string(what));
  }

  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::uint64_t at_ = 0;
};

// What the walk keeps of one part's header. The defaults are those of Imf::Header(), which a
// file may leave in place.
struct PartHeader {
  std::int64_t x_min = 0, y_min = 0, x_max = 63, y_max = 63;  // dataWindow
  int compression = 3;                                         // ZIP_COMPRESSION
  std::uint64_t channel_count = 0;
  bool has_tiles = false;
  std::uint64_t tile_x = 0, tile_y = 0;
  int level_mode = 0, rounding_mode = 0;  // ONE_LEVEL, ROUND_DOWN
  std::optional<std::int64_t> chunk_count;
  std::string type;  // "scanlineimage", "tiledimage", "deepscanline", "deeptile", or empty

  std::uint64_t width() const { return static_cast<std::uint64_t>(x_max - x_min + 1); }
  std::uint64_t height() const { return static_cast<std::uint64_t>(y_max - y_min + 1); }
};

// The value sizes of OpenEXR 3.1's fixed-size attribute types: it reads these many bytes
// whatever the declared size says.
std::optional<std::uint64_t> fixed_value_size(std::string_view type) {
  static constexpr std::pair<std::string_view, std::uint64_t> sizes[] = {
      {"box2i", 16}, {"box2f", 16}, {"chromaticities", 32}, {"compression", 1}, {"double", 8},
      {"envmap", 1}, {"float", 4},  {"int", 4},             {"keycode", 28},    {"lineOrder", 1},
      {"m33f", 36},  {"m33d", 72},  {"m44f", 64},           {"m44d", 128},      {"rational", 8},
      {"tiledesc", 9}, {"timecode", 8}, {"v2i", 8}, {"v2f", 8}, {"v2d", 16}, {"v3i", 12},
      {"v3f", 12},   {"v3d", 24},   {"deepImageState", 1}};
  for (const auto& [name, bytes] : sizes)
    if (name == type) return bytes;
  return std::nullopt;
}

// Reads one attribute value (after its name, type and declared size), keeping what
// PartHeader needs, as Header::readFrom of OpenEXR 3.1 would consume it.
void read_attribute_value(FileReader& file, PartHeader& part, const std::string& name, const std::string& type,
                          std::uint64_t declared) {
  const std::string what = "the value of attribute '" + name + "' (" + type + ")";
  if (const auto fixed = fixed_value_size(type)) {
    if (name == "dataWindow" && type == "box2i") {
      part.x_min = file.int32(what);
      part.y_min = file.int32(what);
      part.x_max = file.int32(what);
      part.y_max = file.int32(what);
    } else if (name == "compression" && type == "compression") {
      part.compression = file.byte(what);
    } else if (name == "tiles" && type == "tiledesc") {
      part.has_tiles = true;
      part.tile_x = file.uint32(what);
      part.tile_y = file.uint32(what);
      const std::uint8_t mode = file.byte(what);
      part.level_mode = mode & 0x0f;
      part.rounding_mode = mode >> 4;
    } else if (name == "chunkCount" && type == "int") {
      part.chunk_count = file.int32(what);
    } else {
      file.skip(*fixed, what);
    }
  } else if (type == "chlist") {  // entries up to an empty name, whatever the declared size
    for (;;) {
      if (file.name("a channel name in attribute '" + name + "'").empty()) break;
      file.skip(16, what);  // pixel type, pLinear, 3 reserved bytes, x and y sampling
      if (name == "channels") ++part.channel_count;  // a second list adds to the first, as in OpenEXR
    }
  } else if (type == "preview") {  // allocated at 4 * width * height
    const std::uint64_t w = file.uint32(what), h = file.uint32(what);
    const std::uint64_t bytes = saturating_mul(4, saturating_mul(w, h));
    if (bytes > file.remaining())
      file.fail("malformed OpenEXR header: attribute '" + name + "' declares a " + text(w) + " x " + text(h) +
                " preview image of " + text(bytes) + " bytes, but only " + text(file.remaining()) +
                " bytes remain in the file");
    file.skip(bytes, what);
  } else if (type == "stringvector") {  // each string allocated at its own size
    const std::uint64_t end = file.position() + declared;
    while (file.position() < end) {
      if (end - file.position() < 4)
        file.fail("malformed OpenEXR header: attribute '" + name + "' (stringvector) ends inside a string length");
      const std::int32_t n = file.int32(what);
      if (n < 0 || static_cast<std::uint64_t>(n) > end - file.position())
        file.fail("malformed OpenEXR header: a string of attribute '" + name + "' (stringvector) declares " +
                  std::to_string(n) + " bytes, but only " + text(end - file.position()) +
                  " bytes remain in the attribute's declared " + text(declared));
      file.skip(static_cast<std::uint64_t>(n), what);
    }
  } else if (name == "type" && type == "string" && declared <= 64) {
    std::string value(declared, '\0');
    file.read(value.data(), declared, what);
    part.type = value;
  } else {  // string, floatvector, idmanifest, opaque (unknown) types: allocated at the declared size
    file.skip(declared, what);
  }
}

// One header: attributes up to an empty name.
PartHeader read_header(FileReader& file, std::size_t part_index) {
  PartHeader part;
  const std::string in_part = part_index == 0 ? std::string() : " of part " + std::to_string(part_index);
  for (;;) {
    const std::uint64_t start = file.position();
    const std::string name = file.name("an attribute name" + in_part + " at byte " + text(start));
    if (name.empty()) return part;
    const std::string type = file.name("the type of attribute '" + name + "'" + in_part);
    const std::int32_t declared = file.int32("the size of attribute '" + name + "'" + in_part);
    if (declared < 0)
      file.fail("malformed OpenEXR header: attribute '" + name + "' (" + type + ")" + in_part +
                " declares a negative size, " + std::to_string(declared) + " bytes");
    if (static_cast<std::uint64_t>(declared) > file.remaining())
      file.fail("malformed OpenEXR header: attribute '" + name + "' (" + type + ")" + in_part + " declares " +
                std::to_string(declared) + " bytes, but only " + text(file.remaining()) + " bytes remain in the file (" +
                text(file.size()) + " bytes)");
    read_attribute_value(file, part, name, type, static_cast<std::uint64_t>(declared));
  }
}

// Lines per chunk of a scan-line part (OpenEXR File Layout, "Scan Line Blocks").
std::uint64_t lines_per_chunk(int compression, FileReader& file) {
  static constexpr std::array<std::uint64_t, 10> lines = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
  if (compression < 0 || compression >= static_cast<int>(lines.size()))
    file.fail("malformed OpenEXR header: unknown compression method " + std::to_string(compression) +
              " (OpenEXR 3.1 knows 0 to 9)");
  return lines[static_cast<std::size_t>(compression)];
}

bool is_tiled(const PartHeader& part, std::uint32_t version) {
  if (part.type.empty()) return (version & kTiledFlag) != 0;
  return part.type == "tiledimage" || part.type == "deeptile";
}

bool is_deep(const PartHeader& part, std::uint32_t version) {
  if (part.type.empty()) return (version & kNonImageFlag) != 0;
  return part.type == "deepscanline" || part.type == "deeptile";
}

// Levels of a mip- or rip-map along a side of `size` pixels, and a level's size
// (OpenEXR File Layout, "Tiles"; Imf::TiledInputFile).
std::uint64_t level_count(std::uint64_t size, int rounding_mode) {
  std::uint64_t floor_log2 = 0;
  while ((size >> (floor_log2 + 1)) != 0) ++floor_log2;
  const bool exact = size == (std::uint64_t{1} << floor_log2);
  return (rounding_mode == 1 && !exact ? floor_log2 + 1 : floor_log2) + 1;
}
std::uint64_t level_size(std::uint64_t size, std::uint64_t level, int rounding_mode) {
  const std::uint64_t divided = size >> level;
  const bool round_up = rounding_mode == 1 && (divided << level) < size;
  return std::max<std::uint64_t>(divided + (round_up ? 1 : 0), 1);
}

// Entries in a part's chunk offset table: one per scan-line block or per tile.
std::uint64_t chunk_count(const PartHeader& part, std::uint32_t version, FileReader& file) {
  const bool image = part.type.empty() || part.type == "scanlineimage" || part.type == "tiledimage" ||
                     part.type == "deepscanline" || part.type == "deeptile";
  if (!image) {  // a part type OpenEXR 3.1 does not know: its table has chunkCount entries
    if (!part.chunk_count || *part.chunk_count < 0)
      file.fail("malformed OpenEXR header: a part of type '" + part.type + "' without a valid chunkCount");
    return static_cast<std::uint64_t>(*part.chunk_count);
  }
  const std::uint64_t w = part.width(), h = part.height();
  if (!is_tiled(part, version)) {
    const std::uint64_t lines = lines_per_chunk(part.compression, file);
    return (h + lines - 1) / lines;
  }
  if (!part.has_tiles) file.fail("malformed OpenEXR header: a tiled part without a 'tiles' attribute");
  if (part.tile_x == 0 || part.tile_y == 0)
    file.fail("malformed OpenEXR header: tile size " + text(part.tile_x) + " x " + text(part.tile_y) +
              " (each side must be at least 1)");
  if (part.level_mode > 2 || part.rounding_mode > 1)
    file.fail("malformed OpenEXR header: unknown tile level mode " + std::to_string(part.level_mode) +
              " or rounding mode " + std::to_string(part.rounding_mode));
  auto tiles = [&](std::uint64_t lw, std::uint64_t lh) {
    return saturating_mul((lw + part.tile_x - 1) / part.tile_x, (lh + part.tile_y - 1) / part.tile_y);
  };
  if (part.level_mode == 0) return tiles(w, h);
  std::uint64_t total = 0;
  if (part.level_mode == 1) {  // MIPMAP_LEVELS
    const std::uint64_t levels = level_count(std::max(w, h), part.rounding_mode);
    for (std::uint64_t l = 0; l < levels; ++l)
      total = saturating_add(total, tiles(level_size(w, l, part.rounding_mode), level_size(h, l, part.rounding_mode)));
  } else {  // RIPMAP_LEVELS
    const std::uint64_t x_levels = level_count(w, part.rounding_mode), y_levels = level_count(h, part.rounding_mode);
    for (std::uint64_t ly = 0; ly < y_levels; ++ly)
      for (std::uint64_t lx = 0; lx < x_levels; ++lx)
        total = saturating_add(total,
                               tiles(level_size(w, lx, part.rounding_mode), level_size(h, ly, part.rounding_mode)));
  }
  return total;
}

// The read budget on the part OpenEXR reads (part 0).
void check_read_budget(const PartHeader& part, std::uint32_t version, FileReader& file) {
  const std::uint64_t w = part.width(), h = part.height();
  const std::uint64_t c = part.channel_count;
  const std::string budget = "the read budget of 2^28 = " + text(kMaxExrReadValues) + " values (1 GiB as float)";
  const std::uint64_t image_values = saturating_mul(saturating_mul(w, h), c);
  if (image_values > kMaxExrReadValues)
    file.fail("data window " + text(w) + " x " + text(h) + " with " + text(c) + " channels is " + text(image_values) +
              " values, more than " + budget);
  // OpenEXR's buffers hold a chunk at a time: a block of lines, or a tile, which may be larger
  // than the image.
  std::uint64_t chunk_values = 0;
  std::string chunk;
  if (!is_tiled(part, version)) {
    const std::uint64_t lines = lines_per_chunk(part.compression, file);
    chunk_values = saturating_mul(saturating_mul(w, lines), c);
    chunk = "a block of " + text(lines) + " lines " + text(w) + " wide";
  } else if (part.has_tiles) {
    chunk_values = saturating_mul(saturating_mul(part.tile_x, part.tile_y), c);
    chunk = "a tile of " + text(part.tile_x) + " x " + text(part.tile_y);
  }
  if (chunk_values > kMaxExrReadValues)
    file.fail(chunk + " with " + text(c) + " channels is " + text(chunk_values) + " values, more than " + budget);
}

// Bytes before a chunk's data-size field: [part number] then y, or tile x, y, level x, y.
std::uint64_t chunk_header_bytes(bool multi_part, bool tiled) { return (multi_part ? 4 : 0) + (tiled ? 16 : 4); }

}  // namespace

void check_exr_file(const std::string& path) {
  FileReader file(path);
  std::array<std::uint8_t, 4> magic{};
  if (file.size() < 8) file.fail("not an OpenEXR file: " + text(file.size()) + " bytes, shorter than the 8-byte start");
  file.read(magic.data(), magic.size(), "the magic number");
  if (magic != std::array<std::uint8_t, 4>{0x76, 0x2f, 0x31, 0x01})
    file.fail("not an OpenEXR file: it does not start with the magic number 76 2f 31 01");
  const std::uint32_t version = file.uint32("the version field");
  if ((version & 0xff) != 2)
    file.fail("OpenEXR file format version " + std::to_string(version & 0xff) + "; only version 2 is read");
  const bool multi_part = (version & kMultiPartFlag) != 0;

  std::vector<PartHeader> parts;
  if (!multi_part) {
    parts.push_back(read_header(file, 0));
  } else {  // headers up to an empty one
    while (file.peek("the list of part headers") != 0) parts.push_back(read_header(file, parts.size()));
    file.skip(1, "the end of the header list");
    if (parts.empty()) file.fail("malformed OpenEXR header: a multi-part file without parts");
  }
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const PartHeader& part = parts[p];
    if (part.x_max < part.x_min || part.y_max < part.y_min)
      file.fail("malformed OpenEXR header: data window (" + std::to_string(part.x_min) + ", " +
                std::to_string(part.y_min) + ") - (" + std::to_string(part.x_max) + ", " + std::to_string(part.y_max) +
                ")" + (p == 0 ? std::string() : " of part " + std::to_string(p)) + " is empty");
  }
  check_read_budget(parts.front(), version, file);

  // The offset tables, one per part, follow the headers; every entry must point at a chunk
  // that lies inside the file, after the tables.
  std::vector<std::uint64_t> counts;
  std::uint64_t entries = 0;
  for (const PartHeader& part : parts) {
    counts.push_back(chunk_count(part, version, file));
    entries = saturating_add(entries, counts.back());
  }
  const std::uint64_t table_start = file.position();
  const std::uint64_t table_bytes = saturating_mul(entries, 8);
  if (table_bytes > file.remaining())
    file.fail("the chunk offset table of " + text(entries) + " entries (" + text(table_bytes) + " bytes from byte " +
              text(table_start) + ", for the data window and compression in the header) does not fit in the file's " +
              text(file.size()) + " bytes: the file is truncated or its header is wrong");
  const std::uint64_t data_start = table_start + table_bytes;
  std::uint64_t table_at = table_start;
  std::vector<std::uint64_t> block;  // the table is read in blocks of entries
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const bool tiled = is_tiled(parts[p], version), deep = is_deep(parts[p], version);
    // Deep chunks carry three 64-bit sizes after the coordinates; image chunks one 32-bit size.
    const std::uint64_t header = chunk_header_bytes(multi_part, tiled) + (deep ? 24 : 4);
    const std::string of_part = p == 0 ? std::string() : " of part " + std::to_string(p);
    for (std::uint64_t i = 0; i < counts[p]; ++i) {
      const std::uint64_t in_block = i % 4096;
      if (in_block == 0) {
        block.assign(static_cast<std::size_t>(std::min<std::uint64_t>(counts[p] - i, 4096)), 0);
        file.seek(table_at);
        for (std::uint64_t& entry : block) {
          std::array<std::uint8_t, 8> b{};
          file.read(b.data(), b.size(), "the chunk offset table");
          for (std::size_t k = 0; k < b.size(); ++k) entry |= std::uint64_t{b[k]} << (8 * k);
        }
        table_at = file.position();
      }
      const std::uint64_t offset = block[static_cast<std::size_t>(in_block)];
      if (offset < data_start || offset >= file.size() || header > file.size() - offset)
        file.fail("chunk offset table entry " + text(i) + of_part + " is " + text(offset) +
                  ", outside the pixel data (bytes " + text(data_start) + " to " + text(file.size()) +
                  "): the file is truncated or incomplete");
      if (deep) continue;
      file.seek(offset + header - 4);
      const std::int32_t packed = file.int32("a chunk's data size");
      if (packed < 0 || static_cast<std::uint64_t>(packed) > file.remaining())
        file.fail("chunk " + text(i) + of_part + " at byte " + text(offset) + " declares " + std::to_string(packed) +
                  " bytes of pixel data, but only " + text(file.remaining()) + " bytes follow in the file");
    }
  }
}

}  // namespace specshade
