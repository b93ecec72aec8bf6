// The dynalist executable: everything but main() lives in the library.
#include <iostream>
#include <ostream>

#include "dynalist/cli/run.hpp"
#include "dynalist/core/output_file.hpp"

int main(int argc, char** argv) {
  dynalist::cli::guard_standard_descriptors();
  // An interrupted run (Ctrl-C, kill, a closed terminal or pipe) leaves no temporary files.
  dynalist::core::remove_temporaries_on_signals();
  // Standard output through the checked writer, so a failed write there is reported (exit 2).
  dynalist::cli::ListingFile out_buffer(dynalist::core::OutputFile::Descriptor{1, "standard output"});
  std::ostream out(&out_buffer);
  const int status = dynalist::cli::run(argc, argv, out, std::cerr);
  return dynalist::cli::finish_standard_output(status, out_buffer, std::cerr,
                                               dynalist::cli::result_statuses(argc, argv));
}
