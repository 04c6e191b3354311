#pragma once
// Output paths checked before a command computes anything: a path that cannot be written
// fails at once, naming the option, before any file is touched. (The writers themselves
// are atomic, image/atomic_write.hpp: a run that fails later leaves earlier files intact.)

#include <string>

namespace specshade::cli {

// A file to be written: its directory must exist and be writable, and the path must not
// name a directory. Throws Error "OPTION: PATH: ...".
void check_output_file(const std::string& option, const std::string& path);

// A directory to write into, created if missing (as create_directories): it must be a
// writable directory, or its nearest existing ancestor must be. Throws Error "OPTION: PATH: ...".
void check_output_directory(const std::string& option, const std::string& path);

}  // namespace specshade::cli
