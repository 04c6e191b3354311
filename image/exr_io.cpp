#include "image/exr_io.hpp"

#include <ImfChannelList.h>
#include <ImfChromaticities.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStdIO.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>
#include <half.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <exception>
#include <memory>
#include <thread>
#include <filesystem>
#include <utility>
#include <vector>

#include "image/atomic_write.hpp"
#include "image/exr_header_check.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

constexpr float kHalfMax = 65504.0f;  // largest finite binary16 value

Imf::PixelType imf_type(ExrPixelType type) { return type == ExrPixelType::Half ? Imf::HALF : Imf::FLOAT; }

// The values of one channel, held while the file is written: float as given, or converted to
// half here (clamped to ±65504 so that an over-bright pixel stays finite).
class ChannelData {
 public:
  ChannelData(ExrPixelType type, const float* source, std::size_t count, std::size_t stride) : type_(type) {
    if (type == ExrPixelType::Half) {
      halves_.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        float v = source[i * stride];
        if (std::isfinite(v)) v = std::clamp(v, -kHalfMax, kHalfMax);
        halves_[i] = Imath::half(v);
      }
    } else {
      floats_.resize(count);
      for (std::size_t i = 0; i < count; ++i) floats_[i] = source[i * stride];
    }
  }
  Imf::Slice slice(int width) const {
    const std::size_t element = type_ == ExrPixelType::Half ? sizeof(Imath::half) : sizeof(float);
    const char* base = type_ == ExrPixelType::Half ? reinterpret_cast<const char*>(halves_.data())
                                                   : reinterpret_cast<const char*>(floats_.data());
    return Imf::Slice(imf_type(type_), const_cast<char*>(base), element, element * static_cast<std::size_t>(width));
  }

 private:
  ExrPixelType type_;
  std::vector<Imath::half> halves_;
  std::vector<float> floats_;
};

void check_chromaticities(const Chromaticities& c, const std::string& path) {
  for (const Eigen::Vector2d* v : {&c.red_xy, &c.green_xy, &c.blue_xy, &c.white_xy})
    if (!v->allFinite()) throw InvalidArgument(path + ": chromaticities must be finite");
}

Imf::Chromaticities to_imf(const Chromaticities& c) {
  auto v2 = [](const Eigen::Vector2d& v) { return Imath::V2f(static_cast<float>(v.x()), static_cast<float>(v.y())); };
  return Imf::Chromaticities(v2(c.red_xy), v2(c.green_xy), v2(c.blue_xy), v2(c.white_xy));
}

Chromaticities from_imf(const Imf::Chromaticities& c) {
  auto v2 = [](const Imath::V2f& v) { return Eigen::Vector2d(v.x, v.y); };
  return Chromaticities{v2(c.red), v2(c.green), v2(c.blue), v2(c.white)};
}

// Writes header + channels to `path` through a temporary file; library exceptions become
// specshade::Error naming the path.
// OpenEXR compresses and decompresses line blocks as tasks on its global thread pool, which
// has no threads unless set (the tasks then run on the calling thread): one per core here,
// set once. ZIP compression of a 1024 x 1024 float RGB image takes ~0.4 s on one core.
int exr_threads() {
  static const int threads = [] {
    const int n = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    Imf::setGlobalThreadCount(n);
    return n;
  }();
  return threads;
}

void write_exr_atomically(const std::string& path, const Imf::Header& header, const Imf::FrameBuffer& frame_buffer,
                          int height) {
  AtomicFileWriter writer(path);
  try {
    Imf::StdOFStream stream(writer.stream(), path.c_str());  // the name OpenEXR puts in messages
    Imf::OutputFile file(stream, header, exr_threads());
    file.setFrameBuffer(frame_buffer);
    file.writePixels(height);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path + ": cannot write OpenEXR file: " + e.what());
  }
  writer.commit();  // flushes; a failure to write the line-offset table on close shows here
}

void add_rgb_channels(Imf::Header& header, Imf::FrameBuffer& frame_buffer, std::vector<ChannelData>& storage,
                      const ImageRGB& image, ExrPixelType pixel_type) {
  static constexpr std::array<const char*, 3> names = {"R", "G", "B"};
  for (std::size_t c = 0; c < 3; ++c) storage.emplace_back(pixel_type, image.data() + c, image.pixel_count(), 3);
  for (std::size_t c = 0; c < 3; ++c) {
    header.channels().insert(names[c], Imf::Channel(imf_type(pixel_type)));
    frame_buffer.insert(names[c], storage[storage.size() - 3 + c].slice(image.width()));
  }
}

// Opens an OpenEXR file for reading, with a clear message for a missing file. The header is
// checked against the file first (image/exr_header_check.hpp): OpenEXR allocates what it
// declares.
std::unique_ptr<Imf::InputFile> open_exr(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path + ": cannot read: no such file");
  check_exr_file(path);
  try {
    return std::make_unique<Imf::InputFile>(path.c_str(), exr_threads());
  } catch (const std::exception& e) {
    throw Error(path + ": not a readable OpenEXR file: " + e.what());
  }
}

// Width and height of the data window, validated.
std::pair<int, int> data_size(const Imf::Header& header, const std::string& path) {
  const Imath::Box2i& window = header.dataWindow();
  const long long width = static_cast<long long>(window.max.x) - window.min.x + 1;
  const long long height = static_cast<long long>(window.max.y) - window.min.y + 1;
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide ||
      static_cast<unsigned long long>(width * height) > kMaxImagePixels)
    throw Error(path + ": data window " + std::to_string(width) + " x " + std::to_string(height) +
                " is empty or larger than 16384 per side / 2^28 pixels");
  return {static_cast<int>(width), static_cast<int>(height)};
}

// A slice for reading into `base`, the value of the data window's first pixel (OpenEXR
// addresses slices from pixel (0, 0) of the data window's coordinate space; Slice::Make
// does the offset).
Imf::Slice read_slice(float* base, const Imath::Box2i& window, std::size_t x_stride, std::size_t y_stride) {
  return Imf::Slice::Make(Imf::FLOAT, base, window, x_stride, y_stride);
}

std::string channel_list_text(const Imf::ChannelList& channels) {
  std::string text;
  int count = 0;
  for (auto it = channels.begin(); it != channels.end(); ++it, ++count) {
    if (count == 8) {
      text.append(", ...");
      break;
    }
    if (count > 0) text.append(", ");
    text.append(it.name());
  }
  return text.empty() ? "none" : text;
}

}  // namespace

Chromaticities Chromaticities::rec709() {
  return Chromaticities{{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}, {0.3127, 0.3290}};
}

// ---- RGB ----

void write_exr_rgb(const std::string& path, const ImageRGB& image, ExrPixelType pixel_type,
                   const Chromaticities& chromaticities) {
  check_chromaticities(chromaticities, path);
  Imf::Header header(image.width(), image.height());
  header.compression() = Imf::ZIP_COMPRESSION;
  Imf::addChromaticities(header, to_imf(chromaticities));
  Imf::FrameBuffer frame_buffer;
  std::vector<ChannelData> storage;
  storage.reserve(3);
  add_rgb_channels(header, frame_buffer, storage, image, pixel_type);
  write_exr_atomically(path, header, frame_buffer, image.height());
}

struct ExrRgbStripWriter::File {
  std::string path;
  int width = 0, height = 0, written = 0;
  ExrPixelType pixel_type;
  AtomicFileWriter writer;
  Imf::StdOFStream stream;
  Imf::Header header;
  std::unique_ptr<Imf::OutputFile> exr;

  File(const std::string& p, int w, int h, ExrPixelType type)
      : path(p), width(w), height(h), pixel_type(type), writer(p), stream(writer.stream(), p.c_str()), header(w, h) {}
};

ExrRgbStripWriter::ExrRgbStripWriter(const std::string& path, int width, int height, ExrPixelType pixel_type,
                                     const Chromaticities& chromaticities, ExrCompression compression) {
  check_chromaticities(chromaticities, path);
  if (width < 1 || height < 1)
    throw InvalidArgument(path + ": an image of " + std::to_string(width) + " x " + std::to_string(height) + " pixels");
  file_ = std::make_unique<File>(path, width, height, pixel_type);
  Imf::Header& header = file_->header;
  header.compression() = compression == ExrCompression::Zip   ? Imf::ZIP_COMPRESSION
                         : compression == ExrCompression::Piz ? Imf::PIZ_COMPRESSION
                                                              : Imf::NO_COMPRESSION;
  Imf::addChromaticities(header, to_imf(chromaticities));
  for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(imf_type(pixel_type)));
  try {
    file_->exr = std::make_unique<Imf::OutputFile>(file_->stream, header, exr_threads());
  } catch (const std::exception& e) {
    throw Error(path + ": cannot write OpenEXR file: " + e.what());
  }
}

ExrRgbStripWriter::~ExrRgbStripWriter() = default;

int ExrRgbStripWriter::rows_written() const { return file_->written; }

void ExrRgbStripWriter::write_rows(std::span<const float> rgb, int rows) {
  File& f = *file_;
  if (rows < 0 || rows > f.height - f.written ||
      rgb.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(f.width) * 3)
    throw InvalidArgument(fmt::format("{}: {} rows ({} values) after {} of {} rows of {} pixels", f.path, rows, rgb.size(),
                                      f.written, f.height, f.width));
  if (rows == 0) return;
  static constexpr std::array<const char*, 3> names = {"R", "G", "B"};
  const std::size_t count = static_cast<std::size_t>(rows) * static_cast<std::size_t>(f.width);
  std::vector<ChannelData> storage;
  storage.reserve(3);
  Imf::FrameBuffer frame_buffer;
  for (std::size_t c = 0; c < 3; ++c) {
    storage.emplace_back(f.pixel_type, rgb.data() + c, count, 3);
    // The strip holds rows written .. written + rows - 1: its slice starts at that row.
    const Imf::Slice strip = storage.back().slice(f.width);
    frame_buffer.insert(names[c], Imf::Slice::Make(strip.type, strip.base, Imath::V2i(0, f.written), f.width, rows,
                                                   strip.xStride, strip.yStride));
  }
  try {
    f.exr->setFrameBuffer(frame_buffer);
    f.exr->writePixels(rows);
  } catch (const std::exception& e) {
    throw Error(f.path + ": cannot write OpenEXR file: " + e.what());
  }
  f.written += rows;
}

void ExrRgbStripWriter::commit() {
  File& f = *file_;
  if (f.written != f.height)
    throw Error(fmt::format("{}: {} of {} rows written; the file is not complete", f.path, f.written, f.height));
  try {
    f.exr.reset();  // writes the line-offset table
  } catch (const std::exception& e) {
    throw Error(f.path + ": cannot write OpenEXR file: " + e.what());
  }
  f.writer.commit();
}

void write_exr_scalar(const std::string& path, std::span<const float> values, int width, int height,
                      const std::string& quantity) {
  if (width < 1 || height < 1 ||
      values.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw InvalidArgument(path + ": " + std::to_string(values.size()) + " values for a " + std::to_string(width) + " x " +
                          std::to_string(height) + " image");
  Imf::Header header(width, height);
  header.compression() = Imf::ZIP_COMPRESSION;
  header.insert("quantity", Imf::StringAttribute(quantity));
  header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
  Imf::FrameBuffer frame_buffer;
  // OpenEXR's Slice takes a non-const base pointer; writing only reads through it.
  char* base = reinterpret_cast<char*>(const_cast<float*>(values.data()));
  frame_buffer.insert("Y", Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<std::size_t>(width)));
  write_exr_atomically(path, header, frame_buffer, height);
}

ExrRgbImage read_exr_rgb(const std::string& path) {
  const std::unique_ptr<Imf::InputFile> file = open_exr(path);
  const Imf::Header& header = file->header();
  for (const char* name : {"R", "G", "B"})
    if (header.channels().findChannel(name) == nullptr)
      throw Error(path + ": not an RGB OpenEXR file: no channel '" + name +
                  "' (channels: " + channel_list_text(header.channels()) + ")");
  const auto [width, height] = data_size(header, path);
  ExrRgbImage result{ImageRGB(width, height), Chromaticities::rec709(), false};
  if (Imf::hasChromaticities(header)) {
    result.chromaticities = from_imf(Imf::chromaticities(header));
    result.has_chromaticities = true;
  }
  const Imath::Box2i& window = header.dataWindow();
  const std::size_t x_stride = 3 * sizeof(float);
  const std::size_t y_stride = x_stride * static_cast<std::size_t>(width);
  Imf::FrameBuffer frame_buffer;
  frame_buffer.insert("R", read_slice(result.image.data() + 0, window, x_stride, y_stride));
  frame_buffer.insert("G", read_slice(result.image.data() + 1, window, x_stride, y_stride));
  frame_buffer.insert("B", read_slice(result.image.data() + 2, window, x_stride, y_stride));
  try {
    file->setFrameBuffer(frame_buffer);
    file->readPixels(window.min.y, window.max.y);
  } catch (const std::exception& e) {
    throw Error(path + ": cannot read OpenEXR pixels: " + e.what());
  }
  return result;
}

// ---- Spectral (Fichet, Pacanowski & Wilkie 2021) ----

std::string spectral_exr_channel_name(double wavelength_nm) {
  if (!std::isfinite(wavelength_nm) || wavelength_nm <= 0)
    throw InvalidArgument("spectral EXR channel: wavelength " + std::to_string(wavelength_nm) +
                          " nm is not a positive finite number");
  // Fixed notation with six decimals, as the reference code's std::to_string (printf "%f"),
  // but locale-independent; then the decimal point becomes a comma, as the layout requires.
  std::array<char, 400> buffer{};
  const auto [end, ec] =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), wavelength_nm, std::chars_format::fixed, 6);
  if (ec != std::errc()) throw InvalidArgument("spectral EXR channel: cannot format wavelength");
  std::string value(buffer.data(), end);
  std::replace(value.begin(), value.end(), '.', ',');
  std::string name = "S0.";
  name.append(value).append("nm");
  return name;
}

std::optional<double> parse_spectral_exr_channel_name(std::string_view name) {
  // The layout's grammar: ^S0\.(\d*,?\d*([Ee][+-]?\d+)?)(Y|Z|E|P|T|G|M|k|h|da|d|c|m|u|n|p)?(m|Hz)$
  // (a point is accepted in place of the comma too).
  constexpr std::string_view prefix = "S0.";
  if (!name.starts_with(prefix)) return std::nullopt;
  std::string_view rest = name.substr(prefix.size());
  std::size_t i = 0;
  std::string number;
  bool digits = false;
  while (i < rest.size() && rest[i] >= '0' && rest[i] <= '9') number.push_back(rest[i++]), digits = true;
  if (i < rest.size() && (rest[i] == ',' || rest[i] == '.')) {
    number.push_back('.');
    ++i;
    while (i < rest.size() && rest[i] >= '0' && rest[i] <= '9') number.push_back(rest[i++]), digits = true;
  }
  if (!digits) return std::nullopt;
  if (i < rest.size() && (rest[i] == 'e' || rest[i] == 'E')) {
    std::size_t j = i + 1;
    std::string exponent = "e";
    if (j < rest.size() && (rest[j] == '+' || rest[j] == '-')) exponent.push_back(rest[j++]);
    const std::size_t exponent_digits = j;
    while (j < rest.size() && rest[j] >= '0' && rest[j] <= '9') exponent.push_back(rest[j++]);
    if (j > exponent_digits) {  // an 'E' without digits is the exa prefix, not an exponent
      number.append(exponent);
      i = j;
    }
  }
  double value = 0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (ec != std::errc() || end != number.data() + number.size()) return std::nullopt;

  std::string_view unit_text = rest.substr(i);
  bool hertz = false;
  if (unit_text.ends_with("Hz")) {
    hertz = true;
    unit_text.remove_suffix(2);
  } else if (unit_text.ends_with("m")) {
    unit_text.remove_suffix(1);
  } else {
    return std::nullopt;
  }
  static constexpr std::array<std::pair<std::string_view, double>, 17> si_prefixes = {{
      {"", 1.0},     {"Y", 1e24},   {"Z", 1e21},  {"E", 1e18}, {"P", 1e15}, {"T", 1e12},
      {"G", 1e9},    {"M", 1e6},    {"k", 1e3},   {"h", 1e2},  {"da", 1e1}, {"d", 1e-1},
      {"c", 1e-2},   {"m", 1e-3},   {"u", 1e-6},  {"n", 1e-9}, {"p", 1e-12},
  }};
  const auto found = std::find_if(si_prefixes.begin(), si_prefixes.end(),
                                  [&](const auto& entry) { return entry.first == unit_text; });
  if (found == si_prefixes.end()) return std::nullopt;
  double wavelength_nm = 0;
  if (hertz) {
    const double frequency_hz = value * found->second;
    if (!(frequency_hz > 0)) return std::nullopt;
    wavelength_nm = 299792458.0 / frequency_hz * 1e9;  // λ = c / f, c exact (SI)
  } else if (found->first == "n") {
    wavelength_nm = value;  // the usual case, without a rounding multiplication
  } else {
    wavelength_nm = value * found->second * 1e9;
  }
  if (!std::isfinite(wavelength_nm) || !(wavelength_nm > 0)) return std::nullopt;
  return wavelength_nm;
}

namespace {

void write_spectral(const std::string& path, const SpectralImage& image, const ImageRGB* preview,
                    const Chromaticities* preview_chromaticities, ExrPixelType pixel_type) {
  std::vector<std::string> names;
  names.reserve(image.band_count());
  for (double wl : image.wavelengths_nm()) {
    names.push_back(spectral_exr_channel_name(wl));
    if (names.size() > 1 && names.back() == names[names.size() - 2])
      throw InvalidArgument(path + ": wavelengths " + std::to_string(wl) +
                            " nm and its predecessor give the same channel name '" + names.back() + "'");
  }
  Imf::Header header(image.width(), image.height());
  header.compression() = Imf::ZIP_COMPRESSION;
  header.insert("spectralLayoutVersion", Imf::StringAttribute(std::string(kSpectralLayoutVersion)));
  header.insert("emissiveUnits", Imf::StringAttribute(std::string(kEmissiveUnits)));
  Imf::FrameBuffer frame_buffer;
  std::vector<ChannelData> storage;
  storage.reserve(image.band_count() + 3);
  if (preview != nullptr) {
    if (preview->width() != image.width() || preview->height() != image.height())
      throw InvalidArgument(path + ": the RGB preview is " + std::to_string(preview->width()) + " x " +
                            std::to_string(preview->height()) + ", the spectral image " +
                            std::to_string(image.width()) + " x " + std::to_string(image.height()));
    check_chromaticities(*preview_chromaticities, path);
    Imf::addChromaticities(header, to_imf(*preview_chromaticities));
    add_rgb_channels(header, frame_buffer, storage, *preview, pixel_type);
  }
  for (std::size_t band = 0; band < image.band_count(); ++band) {
    storage.emplace_back(pixel_type, image.data() + band, image.pixel_count(), image.band_count());
    header.channels().insert(names[band], Imf::Channel(imf_type(pixel_type)));
    frame_buffer.insert(names[band], storage.back().slice(image.width()));
  }
  write_exr_atomically(path, header, frame_buffer, image.height());
}

}  // namespace

void write_spectral_exr(const std::string& path, const SpectralImage& image, ExrPixelType pixel_type) {
  write_spectral(path, image, nullptr, nullptr, pixel_type);
}

void write_spectral_exr(const std::string& path, const SpectralImage& image, const ImageRGB& rgb_preview,
                        const Chromaticities& preview_chromaticities, ExrPixelType pixel_type) {
  write_spectral(path, image, &rgb_preview, &preview_chromaticities, pixel_type);
}

SpectralImage read_spectral_exr(const std::string& path) {
  const std::unique_ptr<Imf::InputFile> file = open_exr(path);
  const Imf::Header& header = file->header();
  std::vector<std::pair<double, std::string>> bands;
  bool reflective = false;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    const std::string name = it.name();
    if (const std::optional<double> wl = parse_spectral_exr_channel_name(name)) {
      bands.emplace_back(*wl, name);
    } else if (name.starts_with("T.")) {
      reflective = true;
    }
  }
  if (bands.empty()) {
    if (reflective)
      throw Error(path + ": a reflective spectral OpenEXR file (T.* channels); only emissive S0.* files are read");
    throw Error(path + ": not a spectral OpenEXR file: no S0.<wavelength>nm channels (channels: " +
                channel_list_text(header.channels()) + ")");
  }
  std::sort(bands.begin(), bands.end());
  for (std::size_t i = 1; i < bands.size(); ++i)
    if (bands[i].first == bands[i - 1].first)
      throw Error(path + ": channels '" + bands[i - 1].second + "' and '" + bands[i].second +
                  "' have the same wavelength");
  const auto [width, height] = data_size(header, path);
  std::vector<double> wavelengths_nm;
  wavelengths_nm.reserve(bands.size());
  for (const auto& band : bands) wavelengths_nm.push_back(band.first);
  std::optional<SpectralImage> image;
  try {
    image.emplace(width, height, std::move(wavelengths_nm));
  } catch (const InvalidArgument& e) {
    throw Error(path + ": " + e.what());
  }
  const Imath::Box2i& window = header.dataWindow();
  const std::size_t x_stride = sizeof(float) * image->band_count();
  const std::size_t y_stride = x_stride * static_cast<std::size_t>(width);
  Imf::FrameBuffer frame_buffer;
  for (std::size_t band = 0; band < bands.size(); ++band)
    frame_buffer.insert(bands[band].second, read_slice(image->data() + band, window, x_stride, y_stride));
  try {
    file->setFrameBuffer(frame_buffer);
    file->readPixels(window.min.y, window.max.y);
  } catch (const std::exception& e) {
    throw Error(path + ": cannot read OpenEXR pixels: " + e.what());
  }
  return std::move(*image);
}

}  // namespace specshade
