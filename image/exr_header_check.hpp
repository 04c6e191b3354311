#pragma once
// Checking an OpenEXR file against its own header before the OpenEXR library reads it.
//
// OpenEXR 3.1 trusts the sizes a header declares: it allocates and zero-fills an attribute
// value at its declared size before reading it, sizes its chunk offset table and its line or
// tile buffers from the data window and the channel list, and specshade's readers allocate
// the whole image from the data window before the first pixel is read. So a file of a few
// hundred bytes could cost gigabytes (fuzz/README.md, findings 1 and 2). check_exr_file walks
// the headers itself, the way OpenEXR 3.1's Header::readFrom reads them, and throws
// ParseError(path, 0, ...) naming the file when
//   - an attribute declares a value larger than the bytes left in the file (or a preview
//     image, or a string of a string vector, does);
//   - the pixel data of the part OpenEXR reads exceeds the read budget kMaxExrReadValues;
//   - the chunk offset table does not fit in the file, one of its entries points outside the
//     file's pixel data, or a chunk declares more bytes than the file has after it (a
//     truncated or incomplete file, e.g. one whose writer stopped before writing the table).
// It also rejects what OpenEXR rejects anyway when the walk depends on it (no magic number, a
// version other than 2, a truncated header, an empty data window, a tile size of 0); every
// other property of the values is left to OpenEXR.

#include <cstdint>
#include <string>

namespace specshade {

// The read budget: the channels x width x height of the image part OpenEXR reads — at least
// one chunk's lines of a scan-line file, one tile of a tiled one — may be at most 2^28 values,
// 1 GiB as float. For comparison: a 512 x 320 render with 81 bands and an RGB preview is
// 13.8 M values, 471 bands (1 nm) 77.6 M, an 8192 x 8192 RGB image 201 M.
inline constexpr std::uint64_t kMaxExrReadValues = std::uint64_t{1} << 28;

// Throws ParseError(path, 0, ...) as above; returns when OpenEXR may open the file. The file
// must exist (ParseError "cannot open file for reading" otherwise). Reads the headers, the
// offset tables and the first bytes of each chunk, no pixel data.
void check_exr_file(const std::string& path);

}  // namespace specshade
