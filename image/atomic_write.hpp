#pragma once
// Writing an output file so that a failed or interrupted run never leaves it half-written:
// the bytes go to a temporary file in the same directory (so the final rename stays on one
// file system and is atomic, POSIX rename(2)), which replaces the target only once it is
// complete and flushed. On any failure the temporary file is removed and an earlier file at
// the target path is left byte-identical.
// Every writer of the engine and of the CLI (images, CSV, JSON, HTML) goes through it.
// A path naming a symbolic link replaces the file the link names (the link stays); a path
// naming a device, pipe or socket (/dev/null, /dev/stdout, a named pipe) is written in place,
// as there is no file to keep whole.

#include <fstream>
#include <string>
#include <string_view>

namespace specshade {

// A temporary file beside `path`, opened for binary writing. commit() flushes, closes and
// renames it over `path`; destroying the writer without commit() removes the temporary.
// Throws specshade::Error naming `path` when the directory is missing or not writable, when
// `path` names a directory, or when writing, flushing or renaming fails.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  std::ofstream& stream() { return out_; }
  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return temporary_; }  // empty when writing in place

  // Flushes, closes and renames. Throws Error (after removing the temporary) on failure.
  void commit();

 private:
  void discard() noexcept;

  std::string path_;
  std::string target_;     // the file replaced: path_, or what a symbolic link path_ names
  std::string temporary_;  // empty when writing in place
  bool writes_in_place_ = false;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes contents to path atomically (see above).
void write_file_atomically(const std::string& path, std::string_view contents);

}  // namespace specshade
