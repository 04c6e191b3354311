#pragma once
// Test support: the specshade program run in-process (cli/run.hpp), its exit status and
// what it wrote on stdout and stderr.

#include <sstream>
#include <string>
#include <vector>

#include "cli/run.hpp"

namespace specshade::test_support {

struct CliResult {
  int status;
  std::string out, err;
};

// args without the program name, e.g. {"colour", "-o", "out.csv"}.
inline CliResult run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "specshade");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int status = cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

}  // namespace specshade::test_support
