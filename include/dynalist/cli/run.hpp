// Command-line entry: parses options, drives the segments, prints diagnostics, returns the exit status.
#pragma once
#include <ostream>

#include "dynalist/cli/listing_file.hpp"

namespace dynalist::cli {

int run(int argc, char** argv, std::ostream& out, std::ostream& err);

// At start: a closed standard input, output or error gets /dev/null opened read-only in its
// place, so no file the run opens later takes descriptor 0, 1 or 2 (the listing would go into a
// tape) and a write to a closed standard output still fails (EBADF) and is reported.
void guard_standard_descriptors();

// At exit: writes what is left of standard output (`out`, a ListingFile on descriptor 1),
// closes it and reports a failed write there ("standard output: error: cannot write (write
// standard output): <reason>", exit 2 when the run had succeeded): a listing lost on a full
// disk or a closed standard output is not a success. A status up to `result_statuses` is a
// result, not an error (dynalist compare's 1, "different"), and a failed write makes it 2 too.
int finish_standard_output(int status, ListingFile& out, std::ostream& err, int result_statuses = 0);

// The highest exit status that the command in argv reports as a result rather than an error:
// 1 for dynalist compare (the listings differ), else 0.
int result_statuses(int argc, char** argv);

}  // namespace dynalist::cli
