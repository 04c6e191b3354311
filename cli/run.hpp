#pragma once
// The specshade program as a function (main.cpp, and the tests in-process), without CLI11:
// including this costs nothing of the command-line library's compile time.

#include <ostream>

namespace specshade::cli {

// Runs the program on argv; returns the exit status (0 success, 1 error in the input or
// computation, 2 bad command line, 3 results beyond a limit the user set, e.g. delta-e
// --fail-above). Errors go to err as "specshade: ...".
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace specshade::cli
