// The dynalist executable: everything but main() lives in the library.
#include <iostream>

#include "dynalist/cli/run.hpp"

int main(int argc, char** argv) { return dynalist::cli::run(argc, argv, std::cout, std::cerr); }
