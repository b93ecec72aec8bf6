// Golden ("blessed") listing comparison: the same comparison as `dynalist compare --complete`
// (dynalist/compare/listing_compare.hpp), with the golden listing as OLD.
#pragma once
#include <string>
#include <vector>

namespace dynalist::testing {

struct GoldenMismatch {
  int line = 0;      // 1-based line in the expected (golden) text; 0 when only the new listing has it
  int new_line = 0;  // 1-based line in the new listing; 0 when it lacks the golden line
  std::string reason;  // "SECTION, row/column: 'old' vs 'new'"
};

// Numbers must agree within `digits_slack` units of the last digit printed (a mantissa printed
// with 4 digits may differ by the slack in the 4th); whole numbers (coordinates, counts, degrees)
// and words exactly. Headings and rows of either listing that the other lacks are mismatches.
// The card echo and the column-location rulers, which the comparison ignores, must be the
// same text.
std::vector<GoldenMismatch> compare_listings(const std::string& expected, const std::string& actual,
                                             double digits_slack = 2.0);

std::string read_file(const std::string& path);
// The lines of a text, without their '\n'.
std::vector<std::string> text_lines(const std::string& text);
// Runs a shell command, captures stdout+stderr into `output`, returns the exit status.
int run_command(const std::string& command, std::string& output);

}  // namespace dynalist::testing
