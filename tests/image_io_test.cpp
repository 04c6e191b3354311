// Image containers and their files: OpenEXR RGB (half/float, chromaticities), spectral
// OpenEXR in the layout of Fichet, Pacanowski & Wilkie (JCGT 10(3), 2021), 8-bit PNG, and the
// atomic-write guarantees of all three. Every round trip goes through a real file.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "file_contents.hpp"
#include "image/atomic_write.hpp"
#include "image/exr_io.hpp"
#include "image/image.hpp"
#include "image/png_io.hpp"
#include "spectral/errors.hpp"
#include "temporary_directory.hpp"

namespace specshade {
namespace {

using test_support::file_contents;
namespace fs = std::filesystem;

using TempDir = test_support::TemporaryDirectory;

template <typename F>
void expect_error_naming(F&& f, const std::string& path, const std::string& fragment = "") {
  try {
    f();
    ADD_FAILURE() << "expected specshade::Error naming " << path;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    if (!fragment.empty()) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

ImageRGB random_image(int width, int height, float low, float high, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dist(low, high);
  ImageRGB image(width, height);
  for (std::size_t i = 0; i < 3 * image.pixel_count(); ++i) image.data()[i] = dist(rng);
  return image;
}

Chromaticities acescg() {  // ACES AP1 primaries, ACES white (SMPTE ST 2065-1 / S-2014-004)
  return Chromaticities{{0.713, 0.293}, {0.165, 0.830}, {0.128, 0.044}, {0.32168, 0.33767}};
}

// The file stores chromaticities as float: what comes back is the float nearest to what went
// in. Compared in float, because GCC 12's SLP vectorizer at -O2 folds a pair of
// double -> float -> double conversions away (wrong code), so a "float_rounded" expected
// value computed in double is not reliable.
void expect_float_equal(const Eigen::Vector2d& got, const Eigen::Vector2d& want, const char* what) {
  EXPECT_EQ(static_cast<float>(got.x()), static_cast<float>(want.x())) << what;
  EXPECT_EQ(static_cast<float>(got.y()), static_cast<float>(want.y())) << what;
}

// ---- A minimal, independent reader of an OpenEXR header (OpenEXR File Layout, "Header"):
// attributes as name\0 type\0 int32 size, value; ends with an empty name. Used to check
// what the writer put in the file without going through the library's reader.
struct RawExrHeader {
  std::vector<std::string> channel_names;  // in file order (OpenEXR sorts them)
  std::vector<int> channel_types;          // 0 UINT, 1 HALF, 2 FLOAT
  std::map<std::string, std::string> string_attributes;
  std::set<std::string> attribute_names;
};

RawExrHeader parse_exr_header(const std::string& bytes) {
  RawExrHeader header;
  std::size_t pos = 8;  // magic 76 2f 31 01, version
  auto read_cstring = [&]() {
    const std::size_t end = bytes.find('\0', pos);
    EXPECT_NE(end, std::string::npos);
    std::string s = bytes.substr(pos, end - pos);
    pos = end + 1;
    return s;
  };
  auto read_int32 = [&](std::size_t at) {
    std::int32_t v;
    std::memcpy(&v, bytes.data() + at, 4);  // little-endian file, little-endian machine
    return v;
  };
  EXPECT_EQ(bytes.substr(0, 4), std::string("\x76\x2f\x31\x01", 4));
  while (pos < bytes.size()) {
    const std::string name = read_cstring();
    if (name.empty()) break;
    const std::string type = read_cstring();
    const auto size = static_cast<std::size_t>(read_int32(pos));
    pos += 4;
    const std::string value = bytes.substr(pos, size);
    pos += size;
    header.attribute_names.insert(name);
    if (type == "string") header.string_attributes[name] = value;
    if (type == "chlist") {
      std::size_t p = 0;
      while (p < value.size() && value[p] != '\0') {
        const std::size_t end = value.find('\0', p);
        header.channel_names.push_back(value.substr(p, end - p));
        std::int32_t pixel_type;
        std::memcpy(&pixel_type, value.data() + end + 1, 4);
        header.channel_types.push_back(pixel_type);
        p = end + 1 + 16;  // pixel type, pLinear + 3 reserved, x and y sampling
      }
    }
  }
  return header;
}

// Lowers the maximum file size of this process for the scope (RLIMIT_FSIZE), so that a write
// fails part-way with EFBIG, as on a full disk; SIGXFSZ is ignored meanwhile.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &previous_);
    rlimit limited = previous_;
    limited.rlim_cur = bytes;
    EXPECT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previous_handler_);
  }

 private:
  rlimit previous_{};
  void (*previous_handler_)(int) = nullptr;
};

// ---- ImageRGB / SpectralImage ----

TEST(ImageIoImage, RejectsInvalidSizes) {
  EXPECT_THROW(ImageRGB(0, 5), InvalidArgument);
  EXPECT_THROW(ImageRGB(5, 0), InvalidArgument);
  EXPECT_THROW(ImageRGB(-3, 5), InvalidArgument);
  EXPECT_THROW(ImageRGB(16385, 1), InvalidArgument);
  EXPECT_THROW(ImageRGB(1, 16385), InvalidArgument);
  EXPECT_NO_THROW(ImageRGB(16384, 1));
  EXPECT_NO_THROW(validate_image_size(16384, 16384));  // exactly 2^28 pixels is allowed
  EXPECT_THROW(validate_image_size(16384, 16385), InvalidArgument);
  try {
    ImageRGB(0, 7);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("0 x 7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SpectralImage(0, 1, {550}), InvalidArgument);
  EXPECT_THROW(SpectralImage(1, 1, {}), InvalidArgument);
  EXPECT_THROW(SpectralImage(1, 1, {500, 500}), InvalidArgument);
  EXPECT_THROW(SpectralImage(1, 1, {600, 500}), InvalidArgument);
  EXPECT_THROW(SpectralImage(1, 1, {-5, 500}), InvalidArgument);
  EXPECT_THROW(SpectralImage(1, 1, {NAN}), InvalidArgument);
  // 2^28 pixels x 5 bands > 2^30 values: refused before allocating.
  EXPECT_THROW(SpectralImage(16384, 16384, {400, 500, 600, 700, 800}), InvalidArgument);
}

TEST(ImageIoImage, PixelAccessAndFill) {
  ImageRGB image(4, 3, Eigen::Array3f(0.25f, 0.5f, 0.75f));
  EXPECT_EQ(image.width(), 4);
  EXPECT_EQ(image.height(), 3);
  EXPECT_EQ(image.pixel_count(), 12u);
  EXPECT_TRUE((image.at(3, 2) == Eigen::Array3f(0.25f, 0.5f, 0.75f)).all());
  image.at(1, 2) = Eigen::Array3f(1, 2, 3);
  const Eigen::Array3f p = image.at(1, 2);
  EXPECT_EQ(p[1], 2.0f);
  EXPECT_EQ(image.data()[3 * (2 * 4 + 1) + 2], 3.0f);  // row-major, interleaved
  EXPECT_THROW(image.at(4, 0), InvalidArgument);
  EXPECT_THROW(image.at(0, -1), InvalidArgument);
  image.fill(Eigen::Array3f::Zero());
  EXPECT_TRUE((image.at(1, 2) == 0).all());

  SpectralImage spectral(2, 2, {450, 550, 650});
  spectral.value(1, 0, 2) = 7;
  EXPECT_EQ(spectral.spectrum(1, 0)[2], 7.0f);
  EXPECT_EQ(spectral.data()[1 * 3 + 2], 7.0f);
  EXPECT_THROW(spectral.value(0, 0, 3), InvalidArgument);
  EXPECT_THROW(spectral.spectrum(2, 0), InvalidArgument);
}

// ---- OpenEXR RGB ----

TEST(ImageIoExr, FloatRoundTripIsExactWithChromaticities) {
  TempDir dir;
  const std::string path = dir.file("float.exr");
  ImageRGB image = random_image(37, 21, -2.0f, 1000.0f, 1);
  image.at(0, 0) = Eigen::Array3f(1e-30f, 3.4e38f, -0.0f);
  write_exr_rgb(path, image, ExrPixelType::Float, acescg());
  const ExrRgbImage back = read_exr_rgb(path);
  EXPECT_EQ(back.image, image);  // float channels: bit-exact
  EXPECT_TRUE(back.has_chromaticities);
  const Chromaticities c = acescg();
  expect_float_equal(back.chromaticities.red_xy, c.red_xy, "red");
  expect_float_equal(back.chromaticities.green_xy, c.green_xy, "green");
  expect_float_equal(back.chromaticities.blue_xy, c.blue_xy, "blue");
  expect_float_equal(back.chromaticities.white_xy, c.white_xy, "white");

  const RawExrHeader header = parse_exr_header(file_contents(path));
  EXPECT_EQ(header.channel_names, (std::vector<std::string>{"B", "G", "R"}));
  EXPECT_EQ(header.channel_types, (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(header.attribute_names.count("chromaticities"), 1u);
}

TEST(ImageIoExr, HalfRoundTripWithinHalfPrecision) {
  TempDir dir;
  const std::string path = dir.file("half.exr");
  // Normal half range: 2^-14 .. 65504; rounding to nearest is within 2^-11 relative.
  ImageRGB image = random_image(64, 16, 0.001f, 60000.0f, 2);
  image.at(1, 1) = Eigen::Array3f(-0.125f, 6.2e-5f, 1.0f);
  image.at(2, 1) = Eigen::Array3f(1e6f, -1e6f, 65504.0f);  // beyond half: clamped to ±65504
  write_exr_rgb(path, image, ExrPixelType::Half, Chromaticities::rec709());
  const ExrRgbImage back = read_exr_rgb(path);
  ASSERT_EQ(back.image.width(), 64);
  ASSERT_EQ(back.image.height(), 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 64; ++x) {
      if (x == 2 && y == 1) continue;
      for (int c = 0; c < 3; ++c) {
        const float want = image.at(x, y)[c], got = back.image.at(x, y)[c];
        EXPECT_LE(std::abs(got - want), std::ldexp(1.0f, -11) * std::abs(want)) << x << "," << y << "," << c;
      }
    }
  EXPECT_TRUE((back.image.at(2, 1) == Eigen::Array3f(65504.0f, -65504.0f, 65504.0f)).all());
  expect_float_equal(back.chromaticities.red_xy, Chromaticities::rec709().red_xy, "red");
  expect_float_equal(back.chromaticities.white_xy, Chromaticities::rec709().white_xy, "white");
  const RawExrHeader header = parse_exr_header(file_contents(path));
  EXPECT_EQ(header.channel_types, (std::vector<int>{1, 1, 1}));
}

TEST(ImageIoExr, ReadErrorsNameThePath) {
  TempDir dir;
  expect_error_naming([&] { read_exr_rgb(dir.file("missing.exr")); }, dir.file("missing.exr"), "no such file");
  const std::string text = dir.file("text.exr");
  std::ofstream(text) << "not an image\n";
  expect_error_naming([&] { read_exr_rgb(text); }, text, "OpenEXR");
  // A spectral file without an RGB preview is not an RGB image.
  const std::string spectral = dir.file("spectral.exr");
  write_spectral_exr(spectral, SpectralImage(2, 2, {500, 600}));
  expect_error_naming([&] { read_exr_rgb(spectral); }, spectral, "not an RGB OpenEXR file: no channel 'R'");
}

// ---- Spectral OpenEXR (Fichet, Pacanowski & Wilkie 2021) ----

TEST(ImageIoSpectralExr, ChannelNamesUseTheJcgtFormat) {
  EXPECT_EQ(spectral_exr_channel_name(550), "S0.550,000000nm");
  EXPECT_EQ(spectral_exr_channel_name(380.5), "S0.380,500000nm");
  EXPECT_EQ(spectral_exr_channel_name(1234.0000004), "S0.1234,000000nm");
  EXPECT_EQ(spectral_exr_channel_name(0.25), "S0.0,250000nm");
  EXPECT_THROW(spectral_exr_channel_name(0), InvalidArgument);
  EXPECT_THROW(spectral_exr_channel_name(-550), InvalidArgument);
  EXPECT_THROW(spectral_exr_channel_name(INFINITY), InvalidArgument);
}

TEST(ImageIoSpectralExr, ParsesChannelNamesOfTheLayout) {
  auto parse = [](const char* name) { return parse_spectral_exr_channel_name(name); };
  EXPECT_EQ(parse("S0.550,000000nm"), 550.0);
  EXPECT_EQ(parse("S0.550nm"), 550.0);
  EXPECT_EQ(parse("S0.550,5nm"), 550.5);
  EXPECT_EQ(parse("S0.550.5nm"), 550.5);  // a decimal point is accepted too
  EXPECT_EQ(parse("S0.,5nm"), 0.5);
  EXPECT_NEAR(*parse("S0.0,55um"), 550.0, 1e-9);
  EXPECT_NEAR(*parse("S0.5,5E-7m"), 550.0, 1e-9);
  EXPECT_NEAR(*parse("S0.5,5e2nm"), 550.0, 1e-12);
  EXPECT_NEAR(*parse("S0.5500Em"), 5500e18 * 1e9, 1e20);  // 'E' without digits: the exa prefix
  EXPECT_NEAR(*parse("S0.545,0772THz"), 299792458.0 / 545.0772e12 * 1e9, 1e-9);
  EXPECT_NEAR(*parse("S0.550dam"), 550e10, 1);
  for (const char* name : {"R", "S1.550nm", "T.550nm", "S0.nm", "S0.550", "S0.550xm", "S0.-5nm", "S0.550nmx",
                           "S0.0nm", "S0.0Hz", "S0.550,0,0nm", "s0.550nm", "S0.550 nm"})
    EXPECT_FALSE(parse(name).has_value()) << name;
}

TEST(ImageIoSpectralExr, RoundTripWithLayoutAttributesAndPreview) {
  TempDir dir;
  const std::string path = dir.file("spectral.exr");
  std::vector<double> wavelengths;
  for (double wl = 380; wl <= 780; wl += 10) wavelengths.push_back(wl);
  wavelengths.insert(wavelengths.begin() + 18, 555.5);  // between 550 and 560
  SpectralImage image(9, 5, wavelengths);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> dist(0.0f, 50.0f);
  for (std::size_t i = 0; i < image.pixel_count() * image.band_count(); ++i) image.data()[i] = dist(rng);
  const ImageRGB preview = random_image(9, 5, 0.0f, 1.0f, 4);
  write_spectral_exr(path, image, preview, Chromaticities::rec709());

  const RawExrHeader header = parse_exr_header(file_contents(path));
  EXPECT_EQ(header.string_attributes.at("spectralLayoutVersion"), "1.0");
  EXPECT_EQ(header.string_attributes.at("emissiveUnits"), "W.m^-2.sr^-1");
  std::set<std::string> names(header.channel_names.begin(), header.channel_names.end());
  EXPECT_EQ(names.size(), wavelengths.size() + 3);
  for (const char* expected : {"R", "G", "B", "S0.380,000000nm", "S0.550,000000nm", "S0.555,500000nm",
                               "S0.780,000000nm"})
    EXPECT_EQ(names.count(expected), 1u) << expected;
  for (int type : header.channel_types) EXPECT_EQ(type, 2);  // FLOAT

  const SpectralImage back = read_spectral_exr(path);
  EXPECT_EQ(back.wavelengths_nm(), wavelengths);  // sorted by wavelength, not by name
  EXPECT_EQ(back, image);
  const ExrRgbImage rgb = read_exr_rgb(path);
  EXPECT_EQ(rgb.image, preview);
  EXPECT_TRUE(rgb.has_chromaticities);
}

TEST(ImageIoSpectralExr, HalfSpectralAndWithoutPreview) {
  TempDir dir;
  const std::string path = dir.file("half.exr");
  SpectralImage image(3, 2, {400.25, 500, 600});
  image.fill(0.3f);
  image.value(2, 1, 0) = 123.456f;
  write_spectral_exr(path, image, ExrPixelType::Half);
  const RawExrHeader header = parse_exr_header(file_contents(path));
  EXPECT_EQ(header.channel_names, (std::vector<std::string>{"S0.400,250000nm", "S0.500,000000nm", "S0.600,000000nm"}));
  EXPECT_EQ(header.channel_types, (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(header.attribute_names.count("chromaticities"), 0u);
  const SpectralImage back = read_spectral_exr(path);
  EXPECT_EQ(back.wavelengths_nm(), image.wavelengths_nm());
  EXPECT_NEAR(back.value(2, 1, 0), 123.456f, 123.456f * std::ldexp(1.0f, -11));
  EXPECT_NEAR(back.value(0, 0, 2), 0.3f, 0.3f * std::ldexp(1.0f, -11));
}

TEST(ImageIoSpectralExr, RejectsNonSpectralFilesAndBadArguments) {
  TempDir dir;
  const std::string rgb = dir.file("rgb.exr");
  write_exr_rgb(rgb, ImageRGB(2, 2), ExrPixelType::Half, Chromaticities::rec709());
  expect_error_naming([&] { read_spectral_exr(rgb); }, rgb, "not a spectral OpenEXR file");
  expect_error_naming([&] { read_spectral_exr(dir.file("none.exr")); }, dir.file("none.exr"), "no such file");
  // Two wavelengths that print the same with six decimals.
  EXPECT_THROW(write_spectral_exr(dir.file("dup.exr"), SpectralImage(1, 1, {550.0000001, 550.0000002})),
               InvalidArgument);
  EXPECT_THROW(write_spectral_exr(dir.file("size.exr"), SpectralImage(2, 2, {550}), ImageRGB(3, 2),
                                  Chromaticities::rec709()),
               InvalidArgument);
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"rgb.exr"}));
}

// ---- PNG ----

TEST(ImageIoPng, RoundTripBytesTextAndSrgbChunk) {
  TempDir dir;
  const std::string path = dir.file("image.png");
  const int width = 37, height = 23;
  std::vector<std::uint8_t> rgb(3 * width * height);
  std::mt19937 rng(5);
  for (auto& b : rgb) b = static_cast<std::uint8_t>(rng() & 0xFF);
  PngWriteOptions options;
  options.text = {{"Software", "specshade"}, {"Comment", "λ in nm"}};  // ASCII -> tEXt, UTF-8 -> iTXt
  options.srgb_chunk = true;
  write_png_rgb8(path, Image8(width, height, rgb), options);
  const PngImage back = read_png_rgb8(path);
  EXPECT_EQ(back.image.width(), width);
  EXPECT_EQ(back.image.height(), height);
  EXPECT_EQ(back.image.bytes(), rgb);
  EXPECT_EQ(back.text, options.text);
  EXPECT_TRUE(back.has_srgb_chunk);
  const std::string bytes = file_contents(path);
  EXPECT_NE(bytes.find("sRGB"), std::string::npos);
  EXPECT_NE(bytes.find(std::string("tEXtSoftware\0specshade", 22)), std::string::npos);
  EXPECT_NE(bytes.find("iTXtComment"), std::string::npos);
  // sRGB's companions (PNG sec. 11.3.3.5): gAMA 45455 = 1/2.2 and the cHRM of Rec. 709 / D65.
  EXPECT_NE(bytes.find(std::string("gAMA\x00\x00\xB1\x8F", 8)), std::string::npos);
  EXPECT_NE(bytes.find(std::string("cHRM\x00\x00\x7A\x26", 8)), std::string::npos);  // white x 31270

  write_png_rgb8(path, Image8(width, height, rgb));  // overwrite, no options
  const PngImage plain = read_png_rgb8(path);
  EXPECT_EQ(plain.image.bytes(), rgb);
  EXPECT_FALSE(plain.has_srgb_chunk);
  EXPECT_TRUE(plain.text.empty());
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"image.png"}));
}

TEST(ImageIoPng, RejectsBadArgumentsBeforeTouchingTheFile) {
  TempDir dir;
  const std::string path = dir.file("bad.png");
  EXPECT_THROW(write_png_rgb8(path, Image8(2, 2, std::vector<std::uint8_t>(11))), InvalidArgument);
  EXPECT_THROW(write_png_rgb8(path, Image8(0, 2, {})), InvalidArgument);
  EXPECT_THROW(write_png_rgb8(path, Image8(16385, 1, std::vector<std::uint8_t>(3 * 16385))), InvalidArgument);
  for (const std::string& key : {std::string(), std::string(" lead"), std::string("trail "),
                                std::string("two  spaces"), std::string("tab\there"), std::string(80, 'k')}) {
    PngWriteOptions options;
    options.text = {{key, "value"}};
    EXPECT_THROW(write_png_rgb8(path, Image8(1, 1, {1, 2, 3}), options), InvalidArgument) << key;
  }
  PngWriteOptions nul;
  nul.text = {{"Comment", std::string("a\0b", 3)}};
  EXPECT_THROW(write_png_rgb8(path, Image8(1, 1, {1, 2, 3}), nul), InvalidArgument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ImageIoPng, ReadErrorsNameThePath) {
  TempDir dir;
  expect_error_naming([&] { read_png_rgb8(dir.file("missing.png")); }, dir.file("missing.png"), "no such file");
  const std::string text = dir.file("text.png");
  std::ofstream(text) << "not a png at all\n";
  expect_error_naming([&] { read_png_rgb8(text); }, text, "not a PNG");
  // A PNG cut in half: the library's error comes back as an Error naming the file.
  const std::string good = dir.file("good.png");
  std::vector<std::uint8_t> rgb(3 * 64 * 64);
  std::mt19937 rng(6);
  for (auto& b : rgb) b = static_cast<std::uint8_t>(rng() & 0xFF);
  write_png_rgb8(good, Image8(64, 64, rgb));
  const std::string bytes = file_contents(good);
  const std::string cut = dir.file("cut.png");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expect_error_naming([&] { read_png_rgb8(cut); }, cut, "malformed PNG");
  std::string corrupt = bytes;
  corrupt[40] = static_cast<char>(corrupt[40] ^ 0x55);  // inside IHDR/IDAT: CRC mismatch
  const std::string bad = dir.file("corrupt.png");
  std::ofstream(bad, std::ios::binary) << corrupt;
  expect_error_naming([&] { read_png_rgb8(bad); }, bad, "malformed PNG");
}

TEST(ImageIoPng, EncodeSrgb8) {
  ImageRGB image(6, 1);
  image.at(0, 0) = Eigen::Array3f(0.0f, 1.0f, 0.5f);
  image.at(1, 0) = Eigen::Array3f(-1.0f, 2.0f, NAN);
  image.at(2, 0) = Eigen::Array3f(0.0031308f, 0.18f, INFINITY);
  const std::vector<std::uint8_t> bytes = encode_srgb8(image).bytes();
  ASSERT_EQ(bytes.size(), 18u);
  EXPECT_EQ(bytes[0], 0);
  EXPECT_EQ(bytes[1], 255);
  EXPECT_EQ(bytes[2], 188);  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.73536 -> 187.5 -> 188
  EXPECT_EQ(bytes[3], 0);
  EXPECT_EQ(bytes[4], 255);
  EXPECT_EQ(bytes[5], 0);
  EXPECT_EQ(bytes[6], 10);   // 12.92 * 0.0031308 = 0.04045 -> 10.3
  EXPECT_EQ(bytes[7], 118);  // 18 % grey -> 0.4614 -> 117.7
  EXPECT_EQ(bytes[8], 255);
}

TEST(ImageIoPng, QuantiseTo8Bits) {
  EXPECT_EQ(quantise_8bit(0.0), 0);
  EXPECT_EQ(quantise_8bit(1.0), 255);
  EXPECT_EQ(quantise_8bit(-0.5), 0);
  EXPECT_EQ(quantise_8bit(7.0), 255);
  EXPECT_EQ(quantise_8bit(NAN), 0);
  EXPECT_EQ(quantise_8bit(0.25), 64);           // 63.75
  EXPECT_EQ(quantise_8bit(127.5 / 255.0), 128);  // a half rounds away from zero
  EXPECT_EQ(quantise_8bit(126.5 / 255.0), 127);
  // Bytes survive the round trip through display values.
  std::vector<std::uint8_t> all(3 * 86);
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint8_t>(i);
  const Image8 image(86, 1, all);
  EXPECT_EQ(quantise_8bit(display_values(image)), image);
  EXPECT_THROW(Image8(2, 2, std::vector<std::uint8_t>(11)), InvalidArgument);
  EXPECT_THROW(Image8(0, 1), InvalidArgument);
}

// ---- Atomic writes ----

TEST(ImageIoAtomic, MissingDirectoryThrowsNamingThePath) {
  TempDir dir;
  const std::string exr = dir.file("no/such/dir/out.exr");
  const std::string spectral = dir.file("no/such/dir/spectral.exr");
  const std::string png = dir.file("no/such/dir/out.png");
  expect_error_naming([&] { write_exr_rgb(exr, ImageRGB(2, 2), ExrPixelType::Float, Chromaticities::rec709()); },
                      exr, "does not exist");
  expect_error_naming([&] { write_spectral_exr(spectral, SpectralImage(2, 2, {550})); }, spectral,
                      "does not exist");
  expect_error_naming([&] { write_png_rgb8(png, Image8(1, 1, {1, 2, 3})); }, png, "does not exist");
  expect_error_naming([&] { write_file_atomically(dir.file("no/x.txt"), "x"); }, dir.file("no/x.txt"),
                      "does not exist");
  // A directory in the way of the target.
  fs::create_directory(dir.file("taken.png"));
  expect_error_naming([&] { write_png_rgb8(dir.file("taken.png"), Image8(1, 1, {1, 2, 3})); }, dir.file("taken.png"),
                      "directory");
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"taken.png"}));  // nothing created, no temporaries
}

TEST(ImageIoAtomic, FailedWriteLeavesTheEarlierFileByteIdentical) {
  TempDir dir;
  const std::string png = dir.file("out.png");
  const std::string exr = dir.file("out.exr");
  const std::string spectral = dir.file("spectral.exr");
  write_png_rgb8(png, Image8(1, 1, {10, 20, 30}), {{{"Software", "specshade"}}, false});
  write_exr_rgb(exr, ImageRGB(2, 2, Eigen::Array3f(0.5f, 0.25f, 1.0f)), ExrPixelType::Half, Chromaticities::rec709());
  write_spectral_exr(spectral, SpectralImage(2, 2, {500, 600}));
  const std::string png_before = file_contents(png), exr_before = file_contents(exr), spectral_before = file_contents(spectral);
  ASSERT_LT(std::max({png_before.size(), exr_before.size(), spectral_before.size()}), 2048u);

  // Big, incompressible replacements that cannot be written within the size limit: the
  // write fails part-way (EFBIG), like a full disk.
  std::vector<std::uint8_t> noise(3 * 200 * 200);
  std::mt19937 rng(7);
  for (auto& b : noise) b = static_cast<std::uint8_t>(rng() & 0xFF);
  const ImageRGB big = random_image(200, 200, 0.0f, 1.0f, 8);
  SpectralImage big_spectral(100, 100, {450, 550, 650});
  for (std::size_t i = 0; i < 3 * big_spectral.pixel_count(); ++i) big_spectral.data()[i] = big.data()[i];
  {
    const FileSizeLimit limit(8192);
    expect_error_naming([&] { write_png_rgb8(png, Image8(200, 200, noise)); }, png, "write failed");
    expect_error_naming([&] { write_exr_rgb(exr, big, ExrPixelType::Float, Chromaticities::rec709()); }, exr);
    expect_error_naming([&] { write_spectral_exr(spectral, big_spectral); }, spectral);
  }
  EXPECT_EQ(file_contents(png), png_before);
  EXPECT_EQ(file_contents(exr), exr_before);
  EXPECT_EQ(file_contents(spectral), spectral_before);
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"out.exr", "out.png", "spectral.exr"}));  // no temporaries
  // And without the limit the same writes succeed and replace the files.
  write_png_rgb8(png, Image8(200, 200, noise));
  EXPECT_EQ(read_png_rgb8(png).image.bytes(), noise);
  write_exr_rgb(exr, big, ExrPixelType::Float, Chromaticities::rec709());
  EXPECT_EQ(read_exr_rgb(exr).image, big);
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"out.exr", "out.png", "spectral.exr"}));
}

TEST(ImageIoAtomic, WriterDiscardsTheTemporaryWithoutCommit) {
  TempDir dir;
  const std::string path = dir.file("kept.txt");
  write_file_atomically(path, "first");
  {
    AtomicFileWriter writer(path);
    writer.stream() << "second, never committed";
    EXPECT_EQ(fs::path(writer.temporary_path()).parent_path(), fs::path(path).parent_path());
    EXPECT_EQ(dir.entries().size(), 2u);  // the target and the hidden temporary
  }
  EXPECT_EQ(file_contents(path), "first");
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"kept.txt"}));
  write_file_atomically(path, "third");
  EXPECT_EQ(file_contents(path), "third");
}

// `-o /dev/null` once put a regular file in place of /dev/null (the temporary renamed over
// it). A named pipe stands in for the device here: it must stay a pipe and get the bytes.
// The test holds it open for reading and writing, so that opening it to write never blocks
// and the bytes wait in the pipe.
TEST(ImageIoAtomic, DevicesAndPipesAreWrittenInPlace) {
  TempDir dir;
  const std::string pipe = dir.file("pipe");
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0) << std::strerror(errno);
  const int held = ::open(pipe.c_str(), O_RDWR | O_NONBLOCK);
  ASSERT_GE(held, 0) << std::strerror(errno);
  write_file_atomically(pipe, "through the pipe");
  EXPECT_TRUE(fs::is_fifo(pipe));
  char received[64] = {};
  const ssize_t n = ::read(held, received, sizeof received);
  ::close(held);
  EXPECT_EQ(std::string(received, n > 0 ? static_cast<std::size_t>(n) : 0), "through the pipe");
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"pipe"}));  // no temporary beside it
}

// A symbolic link stays a link; the file it names gets the new contents, atomically (its
// temporary in that file's directory).
TEST(ImageIoAtomic, SymbolicLinkStaysAndItsFileIsReplaced) {
  TempDir dir;
  fs::create_directory(dir.file("data"));
  const std::string file = dir.file("data/colours.csv"), link = dir.file("colours.csv");
  write_file_atomically(file, "old");
  fs::create_symlink("data/colours.csv", link);
  write_file_atomically(link, "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(file_contents(file), "new");
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"colours.csv", "data"}));
}

}  // namespace
}  // namespace specshade
