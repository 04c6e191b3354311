#pragma once
// Output paths checked before a command computes anything: a path that cannot be written
// fails at once, naming the option, before any file is touched. (The writers themselves
// are atomic, image/atomic_write.hpp: a run that fails later leaves earlier files intact.)

#include <ostream>
#include <string>

namespace specshade::cli {

// "-" as an output path: standard output.
inline bool is_standard_output(const std::string& path) { return path == "-"; }

// A file to be written: its directory must exist and be writable, and the path must not
// name a directory. Throws Error "OPTION: PATH: ...".
void check_output_file(const std::string& option, const std::string& path);

// A directory to write into, created if missing (as create_directories): it must be a
// writable directory, or its nearest existing ancestor must be. Throws Error "OPTION: PATH: ...".
void check_output_directory(const std::string& option, const std::string& path);

// Creates directory path (and its parents) once the computation is done; throws Error
// "PATH: cannot create the WHAT directory: ..." (what: "output", "report", ...) when it cannot.
void create_output_directory(const std::string& path, const std::string& what);

// text to path (atomically: image/atomic_write.hpp), or to out when path is empty or "-".
void write_text_output(const std::string& path, const std::string& text, std::ostream& out);

}  // namespace specshade::cli
