// specshade: command-line entry point.
#include <iostream>

#include "cli/run.hpp"

int main(int argc, char** argv) { return specshade::cli::run(argc, argv, std::cout, std::cerr); }
