#include "cli/output_paths.hpp"

#include "image/atomic_write.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "spectral/errors.hpp"

namespace specshade::cli {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& option, const std::string& path, const std::string& message) {
  throw Error(std::string(option).append(": ").append(path).append(": ").append(message));
}

// The directory must allow creating files in it (write and search permission).
void check_writable(const std::string& option, const std::string& path, const fs::path& directory) {
  if (::access(directory.c_str(), W_OK | X_OK) != 0)
    fail(option, path, "directory '" + directory.string() + "' is not writable (" + std::strerror(errno) + ")");
}

}  // namespace

void check_output_file(const std::string& option, const std::string& path) {
  if (is_standard_output(path)) return;
  const fs::path target(path);
  if (path.empty() || target.filename().empty()) fail(option, path, "the path names no file");
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::exists(directory, ec)) fail(option, path, "directory '" + directory.string() + "' does not exist");
  if (!fs::is_directory(directory, ec)) fail(option, path, "'" + directory.string() + "' is not a directory");
  if (fs::is_directory(target, ec)) fail(option, path, "it is a directory; expected a file name");
  check_writable(option, path, directory);
}

void check_output_directory(const std::string& option, const std::string& path) {
  if (path.empty()) fail(option, path, "expected a directory name");
  std::error_code ec;
  fs::path existing = fs::path(path).lexically_normal();
  if (existing.filename().empty()) existing = existing.parent_path();  // "out/" → "out"
  // The nearest part of the path that exists: the directory itself, or where creation starts.
  while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
  if (existing.empty()) existing = fs::path(path).is_absolute() ? fs::path("/") : fs::path(".");
  if (!fs::is_directory(existing, ec))
    fail(option, path, "'" + existing.string() + "' is not a directory, so the output directory cannot be created");
  check_writable(option, path, existing);
}

void create_output_directory(const std::string& path, const std::string& what) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (!fs::is_directory(path)) throw Error(path + ": cannot create the " + what + " directory: " + ec.message());
}

void write_text_output(const std::string& path, const std::string& text, std::ostream& out) {
  if (path.empty() || is_standard_output(path)) out << text;
  else write_file_atomically(path, text);
}

}  // namespace specshade::cli
