// Writes the dynalist(1) manual page (dynalist/cli/man_page.hpp) to standard output; the build
// runs it to make dynalist.1 for `cmake --install`. Argument: the installed documentation folder.
#include <iostream>

#include "dynalist/cli/man_page.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: dynalist_man_page DOC_DIR\n";
    return 1;
  }
  std::cout << dynalist::cli::man_page(argv[1]);
  return std::cout.good() ? 0 : 1;
}
