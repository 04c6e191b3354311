#include "image/atomic_write.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <unistd.h>

#include "spectral/errors.hpp"

namespace specshade {

namespace {

namespace fs = std::filesystem;

// A name no other writer in this or another process uses at the same time: the target's
// name, the process id and a per-process counter; hidden (leading dot) while incomplete.
std::string temporary_name(const fs::path& target) {
  static std::atomic<unsigned long> counter{0};
  std::string name = ".";
  name.append(target.filename().string())
      .append(".tmp.")
      .append(std::to_string(::getpid()))
      .append(".")
      .append(std::to_string(counter.fetch_add(1)));
  return name;
}

std::string errno_text() { return errno != 0 ? std::strerror(errno) : "I/O error"; }

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  fs::path target(path_);
  if (target.filename().empty()) throw Error(path_ + ": cannot write: the path names no file");
  std::error_code ec;
  const fs::file_status status = fs::status(target, ec);  // of what a symbolic link names
  if (fs::is_directory(status)) throw Error(path_ + ": cannot write: it is a directory");
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    // A device, pipe or socket (/dev/null, /dev/stdout, a named pipe) is written in place:
    // renaming a file over it would put a regular file where the device or pipe was.
    writes_in_place_ = true;
    errno = 0;
    out_.open(path_, std::ios::binary | std::ios::trunc);
    if (!out_) throw Error(path_ + ": cannot write: " + errno_text());
    return;
  }
  // A symbolic link stays: the file it names is the one replaced.
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    const fs::path named = fs::weakly_canonical(target, ec);
    if (!ec) target = named;
  }
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(directory, ec))
    throw Error(path_ + ": cannot write: directory '" + directory.string() + "' does not exist");
  temporary_ = (directory / temporary_name(target)).string();
  target_ = target.string();
  errno = 0;
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    const std::string reason = errno_text();
    discard();
    throw Error(path_ + ": cannot write: " + reason);
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) discard();
}

void AtomicFileWriter::discard() noexcept {
  if (out_.is_open()) out_.close();
  std::error_code ec;
  if (!temporary_.empty()) fs::remove(temporary_, ec);
}

void AtomicFileWriter::commit() {
  if (committed_) return;
  errno = 0;
  out_.flush();
  if (!out_) {
    const std::string reason = errno_text();
    discard();
    throw Error(path_ + ": write failed: " + reason);
  }
  out_.close();
  if (out_.fail()) {
    const std::string reason = errno_text();
    discard();
    throw Error(path_ + ": write failed on close: " + reason);
  }
  if (writes_in_place_) {
    committed_ = true;
    return;
  }
  std::error_code ec;
  fs::rename(temporary_, target_, ec);
  if (ec) {
    discard();
    throw Error(path_ + ": cannot replace the file: " + ec.message());
  }
  committed_ = true;
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  AtomicFileWriter writer(path);
  errno = 0;
  writer.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  if (!writer.stream()) throw Error(path + ": write failed: " + errno_text());
  writer.commit();
}

}  // namespace specshade
