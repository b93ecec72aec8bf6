// Command-line entry: parses options, drives the segments, prints diagnostics, returns the exit status.
#pragma once
#include <ostream>

namespace dynalist::cli {

int run(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace dynalist::cli
