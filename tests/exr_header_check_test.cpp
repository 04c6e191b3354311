// The EXR readers check a file's header against the file before OpenEXR reads it
// (image/exr_header_check.hpp): the fuzzing findings in fuzz/regressions/ fail at once with
// a ParseError naming the file, and every kind of file OpenEXR writes — each compression,
// tiled with mip- and rip-maps, multi-part — still reads.
#include <gtest/gtest.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfStringVectorAttribute.h>
#include <ImfTiledOutputFile.h>
#include <ImfOutputFile.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "file_contents.hpp"
#include "image/exr_header_check.hpp"
#include "image/exr_io.hpp"
#include "spectral/errors.hpp"
#include "temporary_directory.hpp"

namespace specshade {
namespace {

using test_support::file_contents;
namespace fs = std::filesystem;

class ExrHeaderCheck : public ::testing::Test {
 protected:
  std::string file(const std::string& name) const { return dir_.file(name); }
  test_support::TemporaryDirectory dir_;
};

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// `read` must throw ParseError naming `path` whose message contains every fragment, within
// a second (OpenEXR's own reading of the regression files took 38 s or gigabytes).
void expect_parse_error(const std::function<void()>& read, const std::string& path,
                        const std::vector<std::string>& fragments) {
  const auto start = std::chrono::steady_clock::now();
  try {
    read();
    ADD_FAILURE() << path << ": read without error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    for (const auto& fragment : fragments) EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": not a ParseError: " << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0) << path;
}

void read_both(const std::string& path, bool spectral) {
  if (spectral) (void)read_spectral_exr(path);
  else (void)read_exr_rgb(path);
}

std::string regression(const std::string& name) { return std::string(SPECSHADE_SOURCE_DIR) + "/fuzz/regressions/" + name; }

// Position of the value of attribute `name` (after name\0type\0size).
std::size_t attribute_value(const std::string& bytes, const std::string& name, const std::string& type) {
  const std::string key = name + std::string(1, '\0') + type + std::string(1, '\0');
  const std::size_t at = bytes.find(key, 8);
  EXPECT_NE(at, std::string::npos) << name;
  return at + key.size() + 4;
}

void put_int32(std::string& bytes, std::size_t at, std::int32_t v) { std::memcpy(bytes.data() + at, &v, 4); }

// Where a single-part header ends (after its terminating null): the offset table starts there.
// For files the tests wrote, whose declared sizes are honest.
std::size_t header_end(const std::string& bytes) {
  std::size_t at = 8;
  for (;;) {
    const std::size_t name_end = bytes.find('\0', at);
    if (name_end == at) return at + 1;
    const std::size_t type_end = bytes.find('\0', name_end + 1);
    std::int32_t size = 0;
    std::memcpy(&size, bytes.data() + type_end + 1, 4);
    at = type_end + 5 + static_cast<std::size_t>(size);
  }
}

// ---- the fuzzing findings ----

TEST_F(ExrHeaderCheck, HugeStringAttributeIsRejectedBeforeOpenEXRAllocatesIt) {
  const std::string path = regression("openexr_huge_string_attribute.exr");
  for (const bool spectral : {false, true})
    expect_parse_error([&] { read_both(path, spectral); }, path,
                       {"attribute 'spectralLayoutVersion' (string) declares 1767340385 bytes", "but only 84 bytes remain",
                        "(540 bytes)"});
}

TEST_F(ExrHeaderCheck, HugeDataWindowIsRejectedBeforeTheImageIsAllocated) {
  const std::string rgb = regression("exr_rgb_data_window_16384x16384_dwab.exr");
  const std::string spectral = regression("spectral_exr_data_window_16384x16384_dwab.exr");
  for (const bool as_spectral : {false, true}) {
    expect_parse_error([&] { read_both(rgb, as_spectral); }, rgb,
                       {"data window 16384 x 16384 with 3 channels is 805306368 values",
                        "read budget of 2^28 = 268435456 values"});
    expect_parse_error([&] { read_both(spectral, as_spectral); }, spectral,
                       {"data window 16384 x 16384 with 4 channels is 1073741824 values", "read budget"});
  }
}

// ---- what the project writes still reads ----

TEST_F(ExrHeaderCheck, ASpectralRenderOfThePaperSizeReads) {
  std::vector<double> wavelengths;
  for (int wl = 380; wl <= 780; wl += 5) wavelengths.push_back(wl);
  SpectralImage image(512, 320, wavelengths);
  for (std::size_t i = 0; i < image.pixel_count() * image.band_count(); ++i)
    image.data()[i] = static_cast<float>(i % 977) * 0.01f;
  ImageRGB preview(512, 320, Eigen::Array3f(0.2f, 0.3f, 0.4f));
  const std::string path = file("render.exr");
  write_spectral_exr(path, image, preview, Chromaticities::rec709(), ExrPixelType::Half);
  EXPECT_NO_THROW(check_exr_file(path));
  const SpectralImage back = read_spectral_exr(path);
  EXPECT_EQ(back.band_count(), 81u);
  EXPECT_EQ(back.width(), 512);
  EXPECT_EQ(read_exr_rgb(path).image.height(), 320);
}

// Every compression of OpenEXR 3.1 (1, 16, 32 or 256 lines a chunk), a height that is no
// multiple of any, and a data window away from the origin.
TEST_F(ExrHeaderCheck, EveryCompressionReads) {
  const int width = 19, height = 300;
  std::vector<float> r(width * height), g(width * height), b(width * height);
  for (std::size_t i = 0; i < r.size(); ++i) {
    r[i] = static_cast<float>(i % 7) * 0.1f;
    g[i] = 0.5f;
    b[i] = static_cast<float>(i % 13);
  }
  for (int c = 0; c < Imf::NUM_COMPRESSION_METHODS; ++c) {
    const std::string path = file("c" + std::to_string(c) + ".exr");
    Imf::Header header(Imath::Box2i({0, 0}, {99, 399}), Imath::Box2i({-5, 7}, {-5 + width - 1, 7 + height - 1}));
    header.compression() = static_cast<Imf::Compression>(c);
    Imf::FrameBuffer fb;
    const Imath::Box2i& window = header.dataWindow();
    for (auto [name, data] : {std::pair{"R", &r}, std::pair{"G", &g}, std::pair{"B", &b}}) {
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      fb.insert(name, Imf::Slice::Make(Imf::FLOAT, data->data(), window, sizeof(float), sizeof(float) * width));
    }
    {
      Imf::OutputFile out(path.c_str(), header);
      out.setFrameBuffer(fb);
      out.writePixels(height);
    }
    SCOPED_TRACE("compression " + std::to_string(c));
    EXPECT_NO_THROW(check_exr_file(path));
    const ExrRgbImage back = read_exr_rgb(path);
    EXPECT_EQ(back.image.width(), width);
    EXPECT_EQ(back.image.height(), height);
    EXPECT_NEAR(back.image.at(3, 250)[1], 0.5f, 0.01f);  // DWAA/DWAB are lossy
  }
}

// Tiled files: one level, mip-maps rounding down and up, rip-maps; tiles that do not divide
// the image, and a tile larger than it. read_exr_rgb reads level 0.
TEST_F(ExrHeaderCheck, TiledFilesOfEveryLevelModeRead) {
  const int width = 37, height = 21;
  struct Case {
    Imf::LevelMode mode;
    Imf::LevelRoundingMode rounding;
    int tile;
  };
  const Case cases[] = {{Imf::ONE_LEVEL, Imf::ROUND_DOWN, 8},  {Imf::MIPMAP_LEVELS, Imf::ROUND_DOWN, 8},
                        {Imf::MIPMAP_LEVELS, Imf::ROUND_UP, 5}, {Imf::RIPMAP_LEVELS, Imf::ROUND_DOWN, 4},
                        {Imf::RIPMAP_LEVELS, Imf::ROUND_UP, 3}, {Imf::ONE_LEVEL, Imf::ROUND_DOWN, 64}};
  int n = 0;
  for (const Case& c : cases) {
    const std::string path = file("tiled" + std::to_string(n++) + ".exr");
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.setTileDescription(Imf::TileDescription(c.tile, c.tile + 1, c.mode, c.rounding));
    for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::HALF));
    {
      Imf::TiledOutputFile out(path.c_str(), header);
      for (int ly = 0; ly < out.numYLevels(); ++ly)
        for (int lx = 0; lx < out.numXLevels(); ++lx) {
          if (c.mode == Imf::MIPMAP_LEVELS && lx != ly) continue;
          const Imath::Box2i window = out.dataWindowForLevel(lx, ly);
          const int w = window.max.x - window.min.x + 1, h = window.max.y - window.min.y + 1;
          std::vector<Imath::half> values(static_cast<std::size_t>(w * h), Imath::half(0.25f));
          Imf::FrameBuffer fb;
          for (const char* name : {"R", "G", "B"})
            fb.insert(name, Imf::Slice::Make(Imf::HALF, values.data(), window, sizeof(Imath::half),
                                             sizeof(Imath::half) * static_cast<std::size_t>(w)));
          out.setFrameBuffer(fb);
          out.writeTiles(0, out.numXTiles(lx) - 1, 0, out.numYTiles(ly) - 1, lx, ly);
        }
    }
    SCOPED_TRACE(path);
    EXPECT_NO_THROW(check_exr_file(path));
    const ExrRgbImage back = read_exr_rgb(path);
    EXPECT_EQ(back.image.width(), width);
    EXPECT_FLOAT_EQ(back.image.at(36, 20)[2], 0.25f);
  }
}

TEST_F(ExrHeaderCheck, MultiPartFilesAndLegitimateVariableSizeAttributesRead) {
  const std::string path = file("multi.exr");
  std::vector<Imf::Header> headers;
  for (int p = 0; p < 2; ++p) {
    Imf::Header header(Imath::Box2i({0, 0}, {7, 39}), Imath::Box2i({0, 0}, {5 + p, 39}));
    header.setName("part" + std::to_string(p));
    header.setType(Imf::SCANLINEIMAGE);
    header.compression() = p == 0 ? Imf::PIZ_COMPRESSION : Imf::ZIP_COMPRESSION;
    for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    header.insert("notes", Imf::StringVectorAttribute({"a", "", std::string(300, 'x')}));
    headers.push_back(header);
  }
  {
    Imf::MultiPartOutputFile out(path.c_str(), headers.data(), 2);
    for (int p = 0; p < 2; ++p) {
      std::vector<float> values(static_cast<std::size_t>((6 + p) * 40), 0.75f);
      Imf::FrameBuffer fb;
      for (const char* name : {"R", "G", "B"})
        fb.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data()), sizeof(float),
                                   sizeof(float) * static_cast<std::size_t>(6 + p)));
      Imf::OutputPart part(out, p);
      part.setFrameBuffer(fb);
      part.writePixels(40);
    }
  }
  EXPECT_NO_THROW(check_exr_file(path));
  const ExrRgbImage back = read_exr_rgb(path);
  EXPECT_EQ(back.image.width(), 6);
  EXPECT_FLOAT_EQ(back.image.at(5, 39)[0], 0.75f);
}

// ---- malformed headers and files ----

// A small float RGB file: ZIP, 4 x 20 pixels, so two chunks of 16 lines.
std::string small_rgb(const std::string& path) {
  ImageRGB image(4, 20, Eigen::Array3f(0.1f, 0.2f, 0.3f));
  write_exr_rgb(path, image, ExrPixelType::Float, Chromaticities::rec709());
  return file_contents(path);
}

TEST_F(ExrHeaderCheck, AttributeSizesBeyondTheFileAreRejectedForEveryKind) {
  const std::string original = small_rgb(file("ok.exr"));
  ASSERT_NO_THROW(read_exr_rgb(file("ok.exr")));
  const std::string path = file("bad.exr");

  std::string bytes = original;  // a string attribute's size
  put_int32(bytes, attribute_value(bytes, "chromaticities", "chromaticities") - 4, 1 << 30);
  write_bytes(path, bytes);
  expect_parse_error([&] { read_exr_rgb(path); }, path,
                     {"attribute 'chromaticities' (chromaticities) declares 1073741824 bytes", "bytes remain in the file"});

  bytes = original;  // a negative size
  put_int32(bytes, attribute_value(bytes, "lineOrder", "lineOrder") - 4, -2);
  write_bytes(path, bytes);
  expect_parse_error([&] { read_exr_rgb(path); }, path, {"attribute 'lineOrder' (lineOrder) declares a negative size"});

  // An attribute name without its end within 255 bytes.
  bytes = original.substr(0, 8) + std::string(300, 'n') + original.substr(8);
  write_bytes(path, bytes);
  expect_parse_error([&] { read_exr_rgb(path); }, path, {"attribute name", "longer than 255 bytes"});
}

// Inserts an attribute at the start of the header and moves the chunk offsets after it, so
// that the file stays valid apart from what the attribute says.
std::string with_attribute(const std::string& bytes, const std::string& name, const std::string& type,
                           std::int32_t declared_size, const std::string& value, std::size_t chunks) {
  std::string attribute = name + std::string(1, '\0') + type + std::string(1, '\0') + std::string(4, '\0') + value;
  put_int32(attribute, name.size() + type.size() + 2, declared_size);
  std::string out = bytes.substr(0, 8) + attribute + bytes.substr(8);
  const std::size_t table = header_end(bytes) + attribute.size();
  for (std::size_t i = 0; i < chunks; ++i) {
    std::uint64_t offset = 0;
    const std::size_t at = table + 8 * i;
    std::memcpy(&offset, out.data() + at, 8);
    offset += attribute.size();
    std::memcpy(out.data() + at, &offset, 8);
  }
  return out;
}

TEST_F(ExrHeaderCheck, PreviewsStringVectorsAndUnknownTypesAreCheckedAsOpenEXRAllocatesThem) {
  const std::string original = small_rgb(file("ok.exr"));
  const std::string path = file("bad.exr");
  auto int32_bytes = [](std::int32_t v) {
    std::string s(4, '\0');
    std::memcpy(s.data(), &v, 4);
    return s;
  };

  // Well-formed ones read.
  write_bytes(path, with_attribute(original, "thumb", "preview", 8 + 4 * 2 * 3,
                                   int32_bytes(2) + int32_bytes(3) + std::string(24, '\x7f'), 2));
  EXPECT_NO_THROW(read_exr_rgb(path));
  write_bytes(path, with_attribute(original, "mine", "myOwnType", 5, "hello", 2));
  EXPECT_NO_THROW(read_exr_rgb(path));
  write_bytes(path, with_attribute(original, "list", "stringvector", 4 + 2 + 4, int32_bytes(2) + "ab" + int32_bytes(0), 2));
  EXPECT_NO_THROW(read_exr_rgb(path));

  // A preview's size comes from its width and height, not from the declared size.
  write_bytes(path, with_attribute(original, "thumb", "preview", 8, int32_bytes(40000) + int32_bytes(40000), 2));
  expect_parse_error([&] { read_exr_rgb(path); }, path,
                     {"attribute 'thumb' declares a 40000 x 40000 preview image of 6400000000 bytes"});
  // An unknown type is read at its declared size.
  write_bytes(path, with_attribute(original, "mine", "myOwnType", 2000000000, "", 2));
  expect_parse_error([&] { read_exr_rgb(path); }, path, {"attribute 'mine' (myOwnType) declares 2000000000 bytes"});
  // Each string of a string vector at its own size.
  write_bytes(path, with_attribute(original, "list", "stringvector", 8, int32_bytes(1 << 30) + "abcd", 2));
  expect_parse_error([&] { read_exr_rgb(path); }, path,
                     {"a string of attribute 'list' (stringvector) declares 1073741824 bytes"});
}

TEST_F(ExrHeaderCheck, TruncatedIncompleteAndCorruptFilesAreRejected) {
  const std::string original = small_rgb(file("ok.exr"));
  const std::string path = file("bad.exr");
  // Every prefix is an error (ParseError from the check, or Error from OpenEXR), never a crash.
  for (std::size_t length = 0; length < original.size(); ++length) {
    write_bytes(path, original.substr(0, length));
    EXPECT_THROW(read_exr_rgb(path), Error) << length;
  }
  write_bytes(path, original.substr(0, 100));
  expect_parse_error([&] { read_exr_rgb(path); }, path, {"it ends (at 100 bytes) inside"});

  // An offset table of zeros, as a writer that stopped before closing the file leaves it.
  std::string bytes = original;
  const std::size_t table = header_end(bytes);
  std::memset(bytes.data() + table + 8, 0, 8);
  write_bytes(path, bytes);
  expect_parse_error([&] { read_exr_rgb(path); }, path,
                     {"chunk offset table entry 1 is 0, outside the pixel data", "truncated or incomplete"});

  // A chunk whose data size runs past the end of the file.
  bytes = original;
  std::uint64_t second = 0;
  std::memcpy(&second, bytes.data() + table + 8, 8);
  put_int32(bytes, second + 4, 1 << 20);
  write_bytes(path, bytes);
  expect_parse_error([&] { read_exr_rgb(path); }, path, {"chunk 1 at byte", "declares 1048576 bytes of pixel data"});

  // A data window whose offset table cannot be in the file.
  bytes = original;
  const std::size_t window = attribute_value(bytes, "dataWindow", "box2i");
  put_int32(bytes, window + 12, 15999999);  // y max: 16 M lines, 192 M values, within the budget
  write_bytes(path, bytes);
  expect_parse_error([&] { read_exr_rgb(path); }, path, {"chunk offset table of 1000000 entries", "does not fit"});
  put_int32(bytes, window + 12, -100);
  write_bytes(path, bytes);
  expect_parse_error([&] { read_exr_rgb(path); }, path, {"data window (0, 0) - (3, -100)", "is empty"});
}

// A block of lines can be larger than the image: 256 lines of DWAB for an image 1 line high.
TEST_F(ExrHeaderCheck, TheBudgetCountsWholeChunks) {
  std::vector<double> wavelengths;
  for (int i = 0; i < 65; ++i) wavelengths.push_back(400 + i);
  const std::string path = file("wide.exr");
  write_spectral_exr(path, SpectralImage(1, 1, wavelengths));
  std::string bytes = file_contents(path);
  bytes[attribute_value(bytes, "compression", "compression")] = 9;  // DWAB
  put_int32(bytes, attribute_value(bytes, "dataWindow", "box2i") + 8, 16383);  // x max
  write_bytes(path, bytes);
  expect_parse_error([&] { read_spectral_exr(path); }, path,
                     {"a block of 256 lines 16384 wide with 65 channels is 272629760 values", "read budget"});
}

TEST_F(ExrHeaderCheck, NotOpenEXRAndMissingFiles) {
  const std::string path = file("text.exr");
  write_bytes(path, "not an image at all\n");
  expect_parse_error([&] { check_exr_file(path); }, path, {"not an OpenEXR file"});
  write_bytes(path, std::string("\x76\x2f\x31\x01\x01\x00\x00\x00", 8));
  expect_parse_error([&] { check_exr_file(path); }, path, {"version 1; only version 2"});
  expect_parse_error([&] { check_exr_file(file("missing.exr")); }, file("missing.exr"), {"cannot open"});
  expect_parse_error([&] { check_exr_file(dir_.root().string()); }, dir_.root().string(), {"cannot open"});
}

}  // namespace
}  // namespace specshade
