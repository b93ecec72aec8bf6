// `dynalist compare OLD NEW`: the listing comparison (dynalist/compare/listing_compare.hpp) on
// two files, one line per difference and a summary, or the same as JSON.
#pragma once
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "dynalist/compare/listing_compare.hpp"

namespace dynalist::cli {

struct ParsedCompare {
  compare::Options options;
  std::string old_path, new_path;
  bool json = false;
  bool help = false;
  std::string error;  // non-empty: usage error (exit 2)
};
// args after "compare".
ParsedCompare parse_compare_options(const std::vector<std::string>& args);
std::string compare_usage();

// "OLD:12: NEW:1392: SYSTEM EIGENVALUES, row 1/column 3 (MAGNITUDE): 4.443E+00 vs 4.4530E+00"
std::string format_finding(const compare::Finding& f, const std::string& old_name, const std::string& new_name);

// The whole file at path (a pipe read to its end) in text, or the reason it cannot be read ("" on
// success): the system's reason, "Is a directory", or "longer than N bytes (is it a listing?)"
// past max_bytes, so that /dev/zero or a disk image is refused without filling memory.
inline constexpr std::size_t kMaxListingBytes = std::size_t{1} << 30;
std::string read_listing_text(const std::string& path, std::string& text, std::size_t max_bytes = kMaxListingBytes);

// The whole command: exit 0 when everything compared is equal, 1 when something differs,
// 2 when a file cannot be read or the command line is wrong.
int run_compare_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace dynalist::cli
