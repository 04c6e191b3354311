#pragma once
// Reader of hyperspectral cubes in the ENVI format: a text header FILE.hdr and a raw binary
// data file (ENVI Header Format, L3Harris Geospatial / Exelis VIS documentation, "ENVI Header
// Format"; the same rules as Spectral Python's spectral.io.envi, 0.22).
//
// Header. The first line starts with "ENVI". Every other line is `key = value`; keys are
// case-insensitive and may contain spaces; a line starting with ';' is a comment, a line without
// '=' is ignored. A value starting with '{' runs, possibly over several lines, to the line
// ending in '}'. Keys read:
//   samples, lines, bands        width, height and band count (required, integers >= 1)
//   data type                    1 uint8, 2 int16, 3 int32, 4 float32, 5 float64, 12 uint16,
//                                13 uint32, 14 int64, 15 uint64 (required; complex 6 and 9
//                                are refused)
//   interleave                   bsq, bil or bip, any case (required)
//   byte order                   0 little-endian, 1 big-endian (required)
//   header offset                bytes before the data in the data file (default 0)
//   file type                    "ENVI Standard" or absent; anything else (a spectral library,
//                                a classification) is refused
//   wavelength = { ... }         band centres, exactly `bands` of them (optional here; the
//                                `image` command needs them)
//   wavelength units             Nanometers / nm, Micrometers / um / µm (converted to nm),
//                                absent or Unknown: values all below 100 are taken as µm (VNIR
//                                and SWIR cubes in µm run 0.35 … 2.5), others as nm; other
//                                units (Index, Wavenumber, GHz, …) are refused
//   reflectance scale factor     data values are divided by it (ENVI: "the value that, when
//                                divided into your data, would scale it from 0-1 reflectance")
//   band names = { ... }         one per band when present
//   description = { ... }        free text, kept as written
//   major/minor frame offsets    refused unless all zero (as Spectral Python)
// Other keys (map info, fwhm, bbl, sensor type, …) are kept in `keys` but not interpreted.
// Numbers go through parse_finite_number (spectral/io/text_input.hpp).
//
// Data file. Given no explicit path, the data file is searched beside the header as Spectral
// Python does: the header's name without ".hdr", then with the extensions img, dat, sli,
// hyspex, raw and the interleave's name (bsq, bil, bip), first in lower then in upper case.
// Its size must be at least header offset + samples × lines × bands × the type's size.
//
// Strips. EnviReader opens the header and the data file once; read_rows(y0, y1, out) reads
// image rows [y0, y1) of all bands with pread(2) (one read per band for BSQ, one for BIL and
// BIP), converting byte order and type, into out pixel-major with bands last (BIP order):
// out[((y - y0) · samples + x) · bands + b]. Memory is the caller's buffer plus the strip's raw
// bytes, so a cube of any size is converted strip by strip.
//
// Values: converted to double exactly (every type but (u)int64 beyond 2^53), divided by the
// reflectance scale factor in double; the float overload rounds that to float (relative error
// ≤ 2^-24 ≈ 6e-8). NaN and infinity are refused: read_rows throws ParseError naming the data
// file, the pixel (x, y) and the band — a cube with holes is not silently integrated.
//
// Malformed headers throw ParseError(header, line, message) saying what was expected; a data
// file that is missing, unreadable or too short throws ParseError naming it (line 0) and the
// sizes.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace specshade {

enum class EnviDataType : int {
  UInt8 = 1,
  Int16 = 2,
  Int32 = 3,
  Float32 = 4,
  Float64 = 5,
  UInt16 = 12,
  UInt32 = 13,
  Int64 = 14,
  UInt64 = 15,
};

// Bytes per value of a data type.
std::size_t envi_value_size(EnviDataType type);
std::string to_string(EnviDataType type);  // "uint8", "int16", …, "float32", "float64"

enum class EnviInterleave {
  BSQ,  // band sequential: band 0's lines, then band 1's, …
  BIL,  // band interleaved by line: line 0 of every band, then line 1, …
  BIP,  // band interleaved by pixel: every band of pixel 0, then pixel 1, …
};

std::string to_string(EnviInterleave interleave);  // "bsq", "bil", "bip"

struct EnviHeader {
  std::string path;  // the header file (the source name of errors)
  std::size_t samples = 0;  // width
  std::size_t lines = 0;    // height
  std::size_t bands = 0;
  EnviDataType data_type = EnviDataType::Float32;
  EnviInterleave interleave = EnviInterleave::BSQ;
  bool big_endian = false;  // byte order 1
  std::uint64_t header_offset = 0;
  std::string file_type;                // as written, "" when absent
  std::vector<double> wavelength_nm;    // band centres in nm, converted from µm; empty if absent
  std::string wavelength_units;         // as written ("" when absent)
  bool wavelengths_were_micrometres = false;  // converted (by the units or by the rule above)
  std::optional<double> reflectance_scale_factor;
  std::vector<std::string> band_names;  // empty if absent
  std::string description;
  std::map<std::string, std::string> keys;  // every key (lower case, spaces kept) → raw value
  std::map<std::string, std::size_t> key_lines;  // the line each key was on

  std::size_t value_count() const { return samples * lines * bands; }  // checked not to overflow
};

// The header text (source_name names it in errors). Throws ParseError.
EnviHeader parse_envi_header(std::string_view text, const std::string& source_name);
// The header file at path. Throws ParseError (line 0 when it cannot be read).
EnviHeader read_envi_header(const std::string& path);

// The data file of a header by Spectral Python's search (see above); throws ParseError naming
// the header and the names tried when none exists.
std::string find_envi_data_file(const std::string& header_path, EnviInterleave interleave);

class EnviReader {
 public:
  // Reads the header and opens the data file (found beside it when data_path is empty),
  // checking its size. Throws ParseError.
  explicit EnviReader(const std::string& header_path, const std::string& data_path = {});
  ~EnviReader();
  EnviReader(const EnviReader&) = delete;
  EnviReader& operator=(const EnviReader&) = delete;

  const EnviHeader& header() const { return header_; }
  const std::string& data_path() const { return data_path_; }
  std::size_t width() const { return header_.samples; }
  std::size_t height() const { return header_.lines; }
  std::size_t band_count() const { return header_.bands; }

  // Rows [y0, y1) of every band into out (size (y1 - y0) · width · bands), pixel-major with
  // bands last, divided by the reflectance scale factor. Throws InvalidArgument for a bad
  // range or size, ParseError for a read error or a non-finite value (naming x, y, band).
  void read_rows(std::size_t y0, std::size_t y1, std::span<float> out);
  void read_rows(std::size_t y0, std::size_t y1, std::span<double> out);

 private:
  template <class T>
  void read_rows_as(std::size_t y0, std::size_t y1, std::span<T> out);
  void pread_exactly(std::uint64_t offset, std::size_t size, unsigned char* into);

  EnviHeader header_;
  std::string data_path_;
  int fd_ = -1;
  std::vector<unsigned char> raw_;  // the strip's bytes
};

}  // namespace specshade
