#include "support/golden.hpp"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace dynalist::testing {
namespace {

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<std::string> split_tokens(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == ',' || c == '(' || c == ')' || c == '=') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// Parses a Fortran-printed number; returns false if the token is not one. `ulp` receives the
// value of one unit in the last printed digit.
bool parse_number(const std::string& t, double& value, double& ulp) {
  if (t.empty()) return false;
  std::size_t i = 0;
  if (t[i] == '+' || t[i] == '-') ++i;
  std::size_t digits_before = 0, digits_after = 0;
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits_before;
  bool point = false;
  if (i < t.size() && t[i] == '.') {
    point = true;
    ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits_after;
  }
  if (digits_before + digits_after == 0) return false;
  int exponent = 0;
  if (i < t.size()) {
    if (t[i] != 'E' && t[i] != 'e' && t[i] != 'D' && t[i] != '+' && t[i] != '-') return false;
    if (t[i] == 'E' || t[i] == 'e' || t[i] == 'D') ++i;
    std::size_t start = i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t ed = 0;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++ed;
    if (ed == 0 || i != t.size()) return false;
    exponent = std::atoi(t.substr(start).c_str());
  }
  std::string mant = t.substr(0, t.find_first_of("EeD", 1) == std::string::npos ? t.size() : t.find_first_of("EeD", 1));
  // Exponent without E (e.g. 1.5-101): the mantissa ends before the exponent sign.
  if (mant.size() > 1) {
    auto s = mant.find_first_of("+-", 1);
    if (s != std::string::npos) mant = mant.substr(0, s);
  }
  value = std::strtod(mant.c_str(), nullptr) * std::pow(10.0, exponent);
  // Whole numbers (coordinate numbers, tape numbers, counts, degrees) must match exactly.
  bool whole = !point && t.find_first_of("EeD") == std::string::npos && exponent == 0;
  ulp = whole ? 0.0 : std::pow(10.0, exponent - static_cast<int>(point ? digits_after : 0));
  return true;
}

}  // namespace

std::vector<GoldenMismatch> compare_listings(const std::string& expected, const std::string& actual,
                                             double digits_slack, double abs_floor) {
  std::vector<GoldenMismatch> out;
  auto e = split_lines(expected), a = split_lines(actual);
  if (e.size() != a.size())
    out.push_back({0, std::to_string(e.size()) + " lines", std::to_string(a.size()) + " lines", "line count differs"});
  std::size_t n = std::min(e.size(), a.size());
  for (std::size_t k = 0; k < n && out.size() < 50; ++k) {
    auto te = split_tokens(e[k]), ta = split_tokens(a[k]);
    if (te.size() != ta.size()) {
      out.push_back({static_cast<int>(k + 1), e[k], a[k], "token count differs"});
      continue;
    }
    for (std::size_t t = 0; t < te.size(); ++t) {
      double ve, ue, va, ua;
      bool ne = parse_number(te[t], ve, ue), na = parse_number(ta[t], va, ua);
      if (ne && na) {
        double tol = digits_slack * std::max(ue, ua);
        if (std::fabs(ve - va) > std::max(tol, abs_floor)) {
          out.push_back({static_cast<int>(k + 1), e[k], a[k], "number '" + te[t] + "' vs '" + ta[t] + "'"});
          break;
        }
      } else if (te[t] != ta[t]) {
        out.push_back({static_cast<int>(k + 1), e[k], a[k], "text '" + te[t] + "' vs '" + ta[t] + "'"});
        break;
      }
    }
  }
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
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
