#include "support/golden.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "dynalist/compare/listing_compare.hpp"

namespace dynalist::testing {
namespace {

// The card-echo header (up to its first blank line), which the comparison ignores.
std::string card_echo(const std::string& listing) {
  const auto start = listing.find("PROGRAM CARD INPUT");
  if (start == std::string::npos) return {};
  const auto end = listing.find("\n\n", start);
  return listing.substr(0, end == std::string::npos ? listing.size() : end);
}

}  // namespace

std::vector<GoldenMismatch> compare_listings(const std::string& expected, const std::string& actual, double digits_slack) {
  compare::Options options;
  options.ulps = digits_slack;
  options.complete = true;
  std::vector<GoldenMismatch> out;
  if (card_echo(expected) != card_echo(actual)) out.push_back({1, 1, "the card echo differs"});
  // The column-location rulers, which the comparison ignores too, as text.
  const auto old_rulers = compare::column_ruler_lines(expected), new_rulers = compare::column_ruler_lines(actual);
  for (std::size_t k = 0; k < std::max(old_rulers.size(), new_rulers.size()); ++k) {
    const compare::PrintedLine none;
    const auto& o = k < old_rulers.size() ? old_rulers[k] : none;
    const auto& n = k < new_rulers.size() ? new_rulers[k] : none;
    if (o.line != 0 && n.line != 0 && o.text == n.text) continue;
    out.push_back({o.line, n.line, "column-location ruler: '" + o.text + "' vs '" + n.text + "'"});
    break;  // the rest would only be shifted
  }
  for (const auto& f : compare::compare_listings(expected, actual, options).findings) {
    if (!f.is_difference()) continue;
    std::string reason = f.section + (f.place.empty() ? "" : ", " + f.place) + ": ";
    switch (f.kind) {
      case compare::FindingKind::missing_in_new: reason += "not in the new listing"; break;
      case compare::FindingKind::extra_in_new: reason += "only in the new listing"; break;
      default: reason += "'" + f.old_text + "' vs '" + f.new_text + "'";
    }
    out.push_back({f.old_line, f.new_line, reason});
  }
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> text_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

int run_command(const std::string& command, std::string& output) {
  output.clear();
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace dynalist::testing
