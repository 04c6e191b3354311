#include "spectral/io/envi_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <limits>
#include <type_traits>

#include "spectral/ascii_case.hpp"
#include "spectral/errors.hpp"
#include "spectral/io/text_input.hpp"

namespace specshade {

namespace {

// Trims what std::isspace calls space in the C locale.
std::string_view trim_whitespace(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

// Collapses runs of whitespace inside a key to one space ("header  offset" = "header offset").
std::string normalised_key(std::string_view key) {
  std::string out;
  bool space = false;
  for (char c : trim_whitespace(key)) {
    if (c == ' ' || c == '\t') {
      space = true;
      continue;
    }
    if (space && !out.empty()) out += ' ';
    space = false;
    out += ascii_lower(c);
  }
  return out;
}

struct Item {
  std::string text;
  std::size_t line;
};

// One `key = value` of the header; a braced value is also split at commas into items.
struct Entry {
  std::string value;  // without the braces for a braced value
  bool braced = false;
  std::vector<Item> items;
  std::size_t line = 0;  // of the key
};

struct RawHeader {
  std::map<std::string, Entry> entries;
};

RawHeader split_header(std::string_view text, const std::string& source) {
  text = without_utf8_bom(text);
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  if (lines.empty() || trim_whitespace(lines[0]).substr(0, 4) != "ENVI")
    throw ParseError(source, 1,
                     fmt::format("expected 'ENVI' at the start of the first line of an ENVI header, found '{}'",
                                 lines.empty() ? std::string() : std::string(trim_whitespace(lines[0]).substr(0, 40))));
  RawHeader header;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string_view line = trim_whitespace(lines[i]);
    if (line.empty() || line.front() == ';') continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) continue;
    const std::string key = normalised_key(line.substr(0, eq));
    if (key.empty()) throw ParseError(source, i + 1, "expected a key before '='");
    Entry entry;
    entry.line = i + 1;
    const std::string_view value = trim_whitespace(line.substr(eq + 1));
    if (!value.empty() && value.front() == '{') {
      entry.braced = true;
      // The content after '{', line by line, to the line ending in '}'.
      std::string content;
      std::vector<std::pair<std::size_t, std::size_t>> line_starts;  // (offset in content, line)
      std::string_view piece = value.substr(1);
      std::size_t j = i;
      for (;;) {
        const bool closed = !piece.empty() && piece.back() == '}';
        if (closed) piece.remove_suffix(1);
        if (!content.empty()) content += '\n';
        line_starts.emplace_back(content.size(), j + 1);
        content += piece;
        if (closed) break;
        for (++j; j < lines.size() && !trim_whitespace(lines[j]).empty() && trim_whitespace(lines[j]).front() == ';';) ++j;
        if (j >= lines.size())
          throw ParseError(source, entry.line, fmt::format("'{} = {{' is not closed: expected '}}' at the end of a line", key));
        piece = trim_whitespace(lines[j]);
      }
      i = j;
      entry.value = std::string(trim_whitespace(content));
      const auto line_of = [&](std::size_t offset) {
        std::size_t l = line_starts.front().second;
        for (const auto& [start, n] : line_starts)
          if (start <= offset) l = n;
        return l;
      };
      std::size_t start = 0;
      for (;;) {
        const std::size_t comma = content.find(',', start);
        const std::string_view field =
            std::string_view(content).substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        std::size_t first = start;
        while (first < content.size() && first < start + field.size() && std::isspace(static_cast<unsigned char>(content[first])))
          ++first;
        entry.items.push_back({std::string(trim_whitespace(field)), line_of(first)});
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      // "{}" and "{ }" hold no items.
      if (entry.items.size() == 1 && entry.items.front().text.empty()) entry.items.clear();
    } else {
      entry.value = std::string(value);
      entry.items.push_back({entry.value, entry.line});
    }
    header.entries[key] = std::move(entry);
  }
  return header;
}

const char* const kRequired = "an ENVI header needs samples, lines, bands, data type, interleave and byte order";

const Entry& required(const RawHeader& h, const std::string& key, const std::string& source, const char* what) {
  const auto it = h.entries.find(key);
  if (it == h.entries.end()) throw ParseError(source, 0, fmt::format("missing '{}' ({}); {}", key, what, kRequired));
  return it->second;
}

double number(const Item& item, const std::string& key, const std::string& source) {
  const ParsedNumber n = parse_finite_number(item.text);
  if (!n.ok()) throw ParseError(source, item.line, key + ": " + number_problem_message(item.text, n.problem));
  return n.value;
}

std::uint64_t integer(const Entry& e, const std::string& key, const std::string& source, std::uint64_t min,
                      std::uint64_t max, const char* expected) {
  if (e.braced || e.items.size() != 1)
    throw ParseError(source, e.line, fmt::format("{}: expected {}, found a list '{{{}}}'", key, expected, e.value));
  const ParsedNumber n = parse_finite_number(e.value);
  if (!n.ok() || n.value != std::floor(n.value) || n.value < static_cast<double>(min) || n.value > static_cast<double>(max))
    throw ParseError(source, e.line, fmt::format("{}: expected {}, found '{}'", key, expected, e.value));
  return static_cast<std::uint64_t>(n.value);
}

bool known_data_type(std::uint64_t t) { return (t >= 1 && t <= 5) || (t >= 12 && t <= 15); }

}  // namespace

std::size_t envi_value_size(EnviDataType type) {
  switch (type) {
    case EnviDataType::UInt8: return 1;
    case EnviDataType::Int16:
    case EnviDataType::UInt16: return 2;
    case EnviDataType::Int32:
    case EnviDataType::UInt32:
    case EnviDataType::Float32: return 4;
    case EnviDataType::Float64:
    case EnviDataType::Int64:
    case EnviDataType::UInt64: return 8;
  }
  throw InvalidArgument("envi_value_size: unknown data type " + std::to_string(static_cast<int>(type)));
}

std::string to_string(EnviDataType type) {
  switch (type) {
    case EnviDataType::UInt8: return "uint8";
    case EnviDataType::Int16: return "int16";
    case EnviDataType::Int32: return "int32";
    case EnviDataType::Float32: return "float32";
    case EnviDataType::Float64: return "float64";
    case EnviDataType::UInt16: return "uint16";
    case EnviDataType::UInt32: return "uint32";
    case EnviDataType::Int64: return "int64";
    case EnviDataType::UInt64: return "uint64";
  }
  return "?";
}

std::string to_string(EnviInterleave interleave) {
  switch (interleave) {
    case EnviInterleave::BSQ: return "bsq";
    case EnviInterleave::BIL: return "bil";
    case EnviInterleave::BIP: return "bip";
  }
  return "?";
}

EnviHeader parse_envi_header(std::string_view text, const std::string& source) {
  const RawHeader raw = split_header(text, source);
  EnviHeader h;
  h.path = source;
  for (const auto& [key, entry] : raw.entries) {
    h.keys[key] = entry.braced ? "{" + entry.value + "}" : entry.value;
    h.key_lines[key] = entry.line;
  }
  // At most 2^31 - 1 per side, and samples × lines × bands × 8 bytes within 2^62.
  constexpr std::uint64_t kMaxSide = std::numeric_limits<std::int32_t>::max();
  h.samples = integer(required(raw, "samples", source, "the image width"), "samples", source, 1, kMaxSide,
                      "a positive integer (the image width)");
  h.lines = integer(required(raw, "lines", source, "the image height"), "lines", source, 1, kMaxSide,
                    "a positive integer (the image height)");
  h.bands = integer(required(raw, "bands", source, "the number of bands"), "bands", source, 1, kMaxSide,
                    "a positive integer (the number of bands)");
  const Entry& type = required(raw, "data type", source, "the type of the values");
  const std::uint64_t t = integer(type, "data type", source, 0, 1000, "1, 2, 3, 4, 5, 12, 13, 14 or 15");
  if (!known_data_type(t))
    throw ParseError(source, type.line,
                     fmt::format("data type: expected 1, 2, 3, 4, 5, 12, 13, 14 or 15, found '{}'{}", type.value,
                                 t == 6 || t == 9 ? " (complex values are not spectra)" : ""));
  h.data_type = static_cast<EnviDataType>(t);
  {
    std::uint64_t values = 0, bytes = 0;
    if (__builtin_mul_overflow(static_cast<std::uint64_t>(h.samples), static_cast<std::uint64_t>(h.lines), &values) ||
        __builtin_mul_overflow(values, static_cast<std::uint64_t>(h.bands), &values) ||
        __builtin_mul_overflow(values, static_cast<std::uint64_t>(envi_value_size(h.data_type)), &bytes) ||
        bytes > (std::uint64_t{1} << 62))
      throw ParseError(source, 0,
                       fmt::format("samples {} × lines {} × bands {} is beyond any data file", h.samples, h.lines, h.bands));
  }
  const Entry& interleave = required(raw, "interleave", source, "bsq, bil or bip");
  const std::string il = ascii_lower(interleave.value);
  if (il == "bsq") h.interleave = EnviInterleave::BSQ;
  else if (il == "bil") h.interleave = EnviInterleave::BIL;
  else if (il == "bip") h.interleave = EnviInterleave::BIP;
  else throw ParseError(source, interleave.line, fmt::format("interleave: expected bsq, bil or bip, found '{}'", interleave.value));
  h.big_endian = integer(required(raw, "byte order", source, "0 little-endian, 1 big-endian"), "byte order", source, 0, 1,
                         "0 (little-endian) or 1 (big-endian)") == 1;
  if (const auto it = raw.entries.find("header offset"); it != raw.entries.end())
    h.header_offset = integer(it->second, "header offset", source, 0, std::uint64_t{1} << 53, "a byte count >= 0");
  if (const auto it = raw.entries.find("file type"); it != raw.entries.end()) {
    h.file_type = it->second.value;
    if (ascii_lower(h.file_type) != "envi standard")
      throw ParseError(source, it->second.line,
                       fmt::format("file type: expected 'ENVI Standard' (an image cube), found '{}'", h.file_type));
  }
  for (const char* key : {"major frame offsets", "minor frame offsets"})
    if (const auto it = raw.entries.find(key); it != raw.entries.end())
      for (const Item& item : it->second.items)
        if (number(item, key, source) != 0)
          throw ParseError(source, item.line, fmt::format("{}: frame offsets are not supported; expected 0, found '{}'", key, item.text));

  if (const auto it = raw.entries.find("wavelength"); it != raw.entries.end()) {
    const Entry& e = it->second;
    if (e.items.size() != h.bands)
      throw ParseError(source, e.line,
                       fmt::format("wavelength: {} values for {} bands; expected one per band", e.items.size(), h.bands));
    for (const Item& item : e.items) h.wavelength_nm.push_back(number(item, "wavelength", source));
    std::size_t units_line = e.line;
    if (const auto u = raw.entries.find("wavelength units"); u != raw.entries.end()) {
      h.wavelength_units = u->second.value;
      units_line = u->second.line;
    }
    const std::string units = ascii_lower(h.wavelength_units);
    bool micrometres = false;
    if (units == "nanometers" || units == "nanometer" || units == "nanometres" || units == "nm") micrometres = false;
    else if (units == "micrometers" || units == "micrometer" || units == "micrometres" || units == "microns" ||
             units == "micron" || units == "um" || units == "\xC2\xB5m" || units == "\xCE\xBCm")
      micrometres = true;
    else if (units.empty() || units == "unknown")
      micrometres = std::all_of(h.wavelength_nm.begin(), h.wavelength_nm.end(), [](double w) { return w < 100.0; });
    else
      throw ParseError(source, units_line,
                       fmt::format("wavelength units: expected Nanometers or Micrometers, found '{}'", h.wavelength_units));
    h.wavelengths_were_micrometres = micrometres;
    for (std::size_t b = 0; b < h.bands; ++b) {
      if (micrometres) h.wavelength_nm[b] *= 1000.0;
      if (!(h.wavelength_nm[b] > 0))
        throw ParseError(source, e.items[b].line,
                         fmt::format("wavelength: expected a positive wavelength, found '{}'", e.items[b].text));
    }
  }
  if (const auto it = raw.entries.find("reflectance scale factor"); it != raw.entries.end()) {
    if (it->second.items.size() != 1)
      throw ParseError(source, it->second.line, "reflectance scale factor: expected one number");
    const double f = number(it->second.items.front(), "reflectance scale factor", source);
    if (!(f > 0))
      throw ParseError(source, it->second.line,
                       fmt::format("reflectance scale factor: expected a number > 0 (values are divided by it), found '{}'",
                                   it->second.value));
    h.reflectance_scale_factor = f;
  }
  if (const auto it = raw.entries.find("band names"); it != raw.entries.end()) {
    if (it->second.items.size() != h.bands)
      throw ParseError(source, it->second.line,
                       fmt::format("band names: {} names for {} bands; expected one per band", it->second.items.size(), h.bands));
    for (const Item& item : it->second.items) h.band_names.push_back(item.text);
  }
  if (const auto it = raw.entries.find("description"); it != raw.entries.end()) h.description = it->second.value;
  return h;
}

EnviHeader read_envi_header(const std::string& path) { return parse_envi_header(read_text_file(path), path); }

std::string find_envi_data_file(const std::string& header_path, EnviInterleave interleave) {
  const std::filesystem::path header(header_path);
  std::string base = header_path;
  if (lower_case_extension(header_path) == ".hdr") base = (header.parent_path() / header.stem()).string();
  std::vector<std::string> extensions{"img", "dat", "sli", "hyspex", "raw", to_string(interleave)};
  std::vector<std::string> candidates;
  if (base != header_path) candidates.push_back(base);
  for (const auto& e : extensions) candidates.push_back(base + "." + e);
  for (const auto& e : extensions) {
    std::string upper = e;
    std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    candidates.push_back(base + "." + upper);
  }
  std::error_code ec;
  for (const auto& c : candidates)
    if (std::filesystem::is_regular_file(c, ec)) return c;
  std::string tried;
  for (const auto& c : candidates) tried += (tried.empty() ? "" : ", ") + std::filesystem::path(c).filename().string();
  throw ParseError(header_path, 0, "no data file found beside the header; tried " + tried);
}

EnviReader::EnviReader(const std::string& header_path, const std::string& data_path)
    : header_(read_envi_header(header_path)),
      data_path_(data_path.empty() ? find_envi_data_file(header_path, header_.interleave) : data_path) {
  fd_ = ::open(data_path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw ParseError(data_path_, 0, std::string("cannot open the data file: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw ParseError(data_path_, 0, "the data file is not a regular file");
  }
  const std::uint64_t size = envi_value_size(header_.data_type);
  const std::uint64_t needed = header_.header_offset + header_.value_count() * size;
  if (static_cast<std::uint64_t>(st.st_size) < needed) {
    ::close(fd_);
    throw ParseError(data_path_, 0,
                     fmt::format("the data file has {} bytes; expected at least {} (header offset {} + samples {} × lines {} "
                                 "× bands {} × {} bytes of data type {})",
                                 st.st_size, needed, header_.header_offset, header_.samples, header_.lines, header_.bands, size,
                                 static_cast<int>(header_.data_type)));
  }
}

EnviReader::~EnviReader() {
  if (fd_ >= 0) ::close(fd_);
}

void EnviReader::pread_exactly(std::uint64_t offset, std::size_t size, unsigned char* into) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pread(fd_, into + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw ParseError(data_path_, 0,
                       fmt::format("cannot read {} bytes at offset {}: {}", size - done, offset + done,
                                   n == 0 ? "end of file" : std::strerror(errno)));
    done += static_cast<std::size_t>(n);
  }
}

namespace {

template <class Src>
using Bits = std::conditional_t<sizeof(Src) == 1, std::uint8_t,
                                std::conditional_t<sizeof(Src) == 2, std::uint16_t,
                                                   std::conditional_t<sizeof(Src) == 4, std::uint32_t, std::uint64_t>>>;

template <class Src, bool Swap>
inline double decode(const unsigned char* p) {
  Bits<Src> bits;
  std::memcpy(&bits, p, sizeof bits);
  if constexpr (Swap && sizeof(Src) == 2) bits = __builtin_bswap16(bits);
  if constexpr (Swap && sizeof(Src) == 4) bits = __builtin_bswap32(bits);
  if constexpr (Swap && sizeof(Src) == 8) bits = __builtin_bswap64(bits);
  return static_cast<double>(std::bit_cast<Src>(bits));
}

// The strip's raw bytes → out. For each destination index d (pixel-major, bands last), the
// source is raw + source_index(d) · sizeof(Src).
struct StripLayout {
  EnviInterleave interleave;
  std::size_t rows, width, bands;
};

template <class Src, bool Swap, class T>
std::size_t decode_strip(const StripLayout& l, const unsigned char* raw, std::span<T> out, double scale) {
  // Returns the index of the first non-finite value in out, or out.size().
  const std::size_t S = sizeof(Src);
  const std::size_t pixels = l.rows * l.width, B = l.bands;
  const auto put = [&](std::size_t d, const unsigned char* p) {
    double v = decode<Src, Swap>(p);
    if (scale != 1.0) v /= scale;
    out[d] = static_cast<T>(v);
    return std::isfinite(out[d]);  // also a float64 value beyond the range of float
  };
  switch (l.interleave) {
    case EnviInterleave::BSQ:  // raw holds the strip of each band in turn; transposed in blocks of
                               // pixels whose bands stay in cache (a pass per band over the whole
                               // strip would write every bands-th value of 16 MB bands times)
      for (std::size_t p0 = 0; p0 < pixels; p0 += 1024) {
        const std::size_t p1 = std::min(pixels, p0 + 1024);
        for (std::size_t b = 0; b < B; ++b) {
          const unsigned char* band = raw + b * pixels * S;
          for (std::size_t i = p0; i < p1; ++i)
            if (!put(i * B + b, band + i * S)) return i * B + b;
        }
      }
      break;
    case EnviInterleave::BIL:
      for (std::size_t r = 0; r < l.rows; ++r)
        for (std::size_t b = 0; b < B; ++b) {
          const unsigned char* line = raw + (r * B + b) * l.width * S;
          for (std::size_t x = 0; x < l.width; ++x)
            if (!put((r * l.width + x) * B + b, line + x * S)) return (r * l.width + x) * B + b;
        }
      break;
    case EnviInterleave::BIP:
      for (std::size_t d = 0; d < pixels * B; ++d)
        if (!put(d, raw + d * S)) return d;
      break;
  }
  return out.size();
}

template <class T>
using Decoder = std::size_t (*)(const StripLayout&, const unsigned char*, std::span<T>, double);

template <class T, bool Swap>
Decoder<T> decoder_for(EnviDataType type) {
  switch (type) {
    case EnviDataType::UInt8: return &decode_strip<std::uint8_t, Swap, T>;
    case EnviDataType::Int16: return &decode_strip<std::int16_t, Swap, T>;
    case EnviDataType::Int32: return &decode_strip<std::int32_t, Swap, T>;
    case EnviDataType::Float32: return &decode_strip<float, Swap, T>;
    case EnviDataType::Float64: return &decode_strip<double, Swap, T>;
    case EnviDataType::UInt16: return &decode_strip<std::uint16_t, Swap, T>;
    case EnviDataType::UInt32: return &decode_strip<std::uint32_t, Swap, T>;
    case EnviDataType::Int64: return &decode_strip<std::int64_t, Swap, T>;
    case EnviDataType::UInt64: return &decode_strip<std::uint64_t, Swap, T>;
  }
  throw InvalidArgument("unknown ENVI data type");
}

}  // namespace

template <class T>
void EnviReader::read_rows_as(std::size_t y0, std::size_t y1, std::span<T> out) {
  const std::size_t W = width(), H = height(), B = band_count();
  if (!(y0 < y1 && y1 <= H))
    throw InvalidArgument(fmt::format("EnviReader::read_rows: rows [{}, {}) outside the cube's {} lines", y0, y1, H));
  const std::size_t rows = y1 - y0;
  if (out.size() != rows * W * B)
    throw InvalidArgument(fmt::format("EnviReader::read_rows: a buffer of {} values for {} rows × {} samples × {} bands",
                                      out.size(), rows, W, B));
  const std::size_t S = envi_value_size(header_.data_type);
  const bool swap = header_.big_endian != (std::endian::native == std::endian::big);
  const Decoder<T> decode = swap ? decoder_for<T, true>(header_.data_type) : decoder_for<T, false>(header_.data_type);
  const double scale = header_.reflectance_scale_factor.value_or(1.0);
  const StripLayout layout{header_.interleave, rows, W, B};
  const std::uint64_t base = header_.header_offset;
  const auto fail_at = [&](std::size_t d) {
    const std::size_t pixel = d / B, band = d % B;
    const std::string where =
        header_.wavelength_nm.empty() ? std::string() : fmt::format(" ({:g} nm)", header_.wavelength_nm[band]);
    throw ParseError(data_path_, 0,
                     fmt::format("pixel x = {}, y = {}, band {}{}: {} is not a finite value; a cube with NaN or infinite "
                                 "values is refused",
                                 pixel % W, y0 + pixel / W, band, where, static_cast<double>(out[d])));
  };
  if (header_.interleave == EnviInterleave::BSQ) {
    const std::size_t band_bytes = rows * W * S;
    raw_.resize(band_bytes * B);
    for (std::size_t b = 0; b < B; ++b)
      pread_exactly(base + ((static_cast<std::uint64_t>(b) * H + y0) * W) * S, band_bytes, raw_.data() + b * band_bytes);
    const std::size_t bad = decode(layout, raw_.data(), out, scale);
    if (bad != out.size()) fail_at(bad);
  } else {
    raw_.resize(rows * W * B * S);
    pread_exactly(base + static_cast<std::uint64_t>(y0) * W * B * S, raw_.size(), raw_.data());
    const std::size_t bad = decode(layout, raw_.data(), out, scale);
    if (bad != out.size()) fail_at(bad);
  }
}

void EnviReader::read_rows(std::size_t y0, std::size_t y1, std::span<float> out) { read_rows_as<float>(y0, y1, out); }
void EnviReader::read_rows(std::size_t y0, std::size_t y1, std::span<double> out) { read_rows_as<double>(y0, y1, out); }

}  // namespace specshade
