// Golden ("blessed") listing comparison: numbers compared to their printed precision, text exactly.
#pragma once
#include <string>
#include <vector>

namespace dynalist::testing {

struct GoldenMismatch {
  int line = 0;  // 1-based line in the expected text
  std::string expected, actual, reason;
};

// Tokens that parse as numbers (Fortran forms like -0.18704E-01, 1.021E+00, .0, 450.0000, 2)
// must agree within `digits_slack` units of their last printed digit (a mantissa printed with
// 4 digits may differ by slack in the 4th), with a floor `abs_floor` for values that print as
// near-zero noise. Whole numbers (no point, no exponent) and text must match exactly. Blank-line differences are not ignored.
std::vector<GoldenMismatch> compare_listings(const std::string& expected, const std::string& actual,
                                             double digits_slack = 2.0, double abs_floor = 0.0);

std::string read_file(const std::string& path);
// Runs a shell command, captures stdout+stderr into `output`, returns the exit status.
int run_command(const std::string& command, std::string& output);

}  // namespace dynalist::testing
