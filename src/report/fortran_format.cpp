#include "dynalist/report/fortran_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace dynalist::report {
namespace {

std::string stars(int w) { return std::string(static_cast<std::size_t>(w > 0 ? w : 0), '*'); }

std::string fit(std::string s, int w) {
  if (static_cast<int>(s.size()) > w) return stars(w);
  return pad_left(s, static_cast<std::size_t>(w));
}

// Decimal digits of |value| rounded to `digits` significant digits, half away from zero as the
// CDC Fortran library did (printf rounds exact ties to even: 2.8125 -> 2.812, Fortran 2.813).
// Returns the digit string and exp10 such that |value| = 0.DDDD x 10^exp10.
// The expansions come from std::to_chars, which prints what printf's %.*e / %.*f print (both are
// correctly rounded) several times faster: the listing's numbers were a tenth of Sample Problem
// 1's time. First with 3 digits beyond the kept ones (rounded): only when they read 500 can the
// value be an exact tie, which is then decided on 20 more digits.
constexpr int kGuardDigits = 3;

bool could_be_tie(const char* guard) { return guard[0] == '5' && guard[1] == '0' && guard[2] == '0'; }

void decompose(double value, int digits, std::string& mant, int& exp10) {
  char buf[64];
  const int guarded = digits - 1 + kGuardDigits;  // decimals after the first digit
  std::to_chars_result r =
      std::to_chars(buf, buf + sizeof buf, std::fabs(value), std::chars_format::scientific, std::min(guarded, 40));
  if (r.ec == std::errc() && (guarded > 40 || could_be_tie(buf + digits + 1)))
    r = std::to_chars(buf, buf + sizeof buf, std::fabs(value), std::chars_format::scientific,
                      std::min(digits + 20, 40));
  const std::string s = r.ec == std::errc() ? std::string(buf, r.ptr) : std::string("0e+00");
  auto epos = s.find('e');
  int e = std::atoi(s.c_str() + epos + 1);
  std::string all;
  for (std::size_t i = 0; i < epos; ++i)
    if (s[i] != '.') all.push_back(s[i]);
  mant = all.substr(0, static_cast<std::size_t>(digits));
  if (all[static_cast<std::size_t>(digits)] >= '5') {
    int k = digits - 1;
    while (k >= 0 && mant[static_cast<std::size_t>(k)] == '9') mant[static_cast<std::size_t>(k--)] = '0';
    if (k >= 0) {
      ++mant[static_cast<std::size_t>(k)];
    } else {
      mant = "1" + mant.substr(0, static_cast<std::size_t>(digits - 1));
      ++e;
    }
  }
  exp10 = e + 1;  // 0.ddd form
}

// E+dd, or +ddd from 100 on (Fortran drops the E).
std::string exponent_text(int e) {
  const int a = std::abs(e);
  std::string out = a < 100 ? "E" : "";
  out += e < 0 ? '-' : '+';
  if (a >= 1000) return out + std::to_string(a);  // beyond any double: not reached
  if (a >= 100) out += static_cast<char>('0' + a / 100);
  out += static_cast<char>('0' + a / 10 % 10);
  out += static_cast<char>('0' + a % 10);
  return out;
}

}  // namespace

std::string pad_left(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : std::string(w - s.size(), ' ') + s;
}
std::string pad_right(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : s + std::string(w - s.size(), ' ');
}

std::string fmt_e(double value, int w, int d) {
  if (!std::isfinite(value)) return fit(std::isnan(value) ? "NaN" : (value > 0 ? "Inf" : "-Inf"), w);
  std::string mant;
  int e = 0;
  if (value == 0.0) {
    mant.assign(static_cast<std::size_t>(d), '0');
    e = 0;
  } else {
    decompose(value, d, mant, e);
  }
  std::string s = (value < 0 && value != 0.0 ? "-" : "") + std::string("0.") + mant + exponent_text(e);
  if (static_cast<int>(s.size()) > w && s[0] == '0') s.erase(0, 1);
  if (static_cast<int>(s.size()) > w && s.size() > 1 && s[0] == '-' && s[1] == '0') s.erase(1, 1);
  return fit(s, w);
}

std::string fmt_1pe(double value, int w, int d) {
  if (!std::isfinite(value)) return fit(std::isnan(value) ? "NaN" : (value > 0 ? "Inf" : "-Inf"), w);
  std::string mant;
  int e = 1;
  if (value == 0.0) mant.assign(static_cast<std::size_t>(d + 1), '0');
  else decompose(value, d + 1, mant, e);
  std::string s = (value < 0 ? "-" : "") + mant.substr(0, 1) + "." + mant.substr(1) + exponent_text(value == 0.0 ? 0 : e - 1);
  return fit(s, w);
}

std::string fmt_f_fraction(double value, int d) {
  const std::string narrow = fmt_f(value, d + (value < 0 ? 2 : 1), d);
  if (narrow.find('*') == std::string::npos) return narrow;
  const std::string wide = fmt_f(value, 24, d);
  return wide.substr(std::min(wide.find_first_not_of(' '), wide.size()));
}

std::string fmt_f(double value, int w, int d) {
  if (!std::isfinite(value)) return fit(std::isnan(value) ? "NaN" : (value > 0 ? "Inf" : "-Inf"), w);
  // Exact decimal expansion, then round half away from zero at d decimals (see decompose).
  double a = std::fabs(value);
  // 309 integer digits at most for a double, the point, d + 20 decimals.
  std::string buf(static_cast<std::size_t>(d) + 340, '\0');
  std::to_chars_result r =
      std::to_chars(buf.data(), buf.data() + buf.size(), a, std::chars_format::fixed, d + kGuardDigits);
  if (r.ec == std::errc() && could_be_tie(r.ptr - kGuardDigits))
    r = std::to_chars(buf.data(), buf.data() + buf.size(), a, std::chars_format::fixed, d + 20);
  if (r.ec != std::errc()) return stars(w);
  buf.resize(static_cast<std::size_t>(r.ptr - buf.data()));
  auto point = buf.find('.');
  std::string digits = buf.substr(0, point) + buf.substr(point + 1, static_cast<std::size_t>(d));
  if (buf[point + 1 + static_cast<std::size_t>(d)] >= '5') {
    int k = static_cast<int>(digits.size()) - 1;
    while (k >= 0 && digits[static_cast<std::size_t>(k)] == '9') digits[static_cast<std::size_t>(k--)] = '0';
    if (k >= 0) ++digits[static_cast<std::size_t>(k)];
    else digits = "1" + digits;
  }
  std::size_t int_len = digits.size() - static_cast<std::size_t>(d);
  std::string s = digits.substr(0, int_len) + "." + digits.substr(int_len);
  bool nonzero = s.find_first_of("123456789") != std::string::npos;
  if (value < 0 && nonzero) s = "-" + s;
  if (static_cast<int>(s.size()) > w) {
    if (s.rfind("0.", 0) == 0) s.erase(0, 1);
    else if (s.rfind("-0.", 0) == 0) s.erase(1, 1);
  }
  return fit(s, w);
}

std::string fmt_i(long value, int w) { return fit(std::to_string(value), w); }

std::string fmt_g(double value, int w, int d) {
  double a = std::fabs(value);
  if (a == 0.0 || (a >= 0.1 && a < std::pow(10.0, d))) {
    // Fortran G: F(w-4).(d - digits before point), then 4 blanks
    int before = a == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(a))) + 1;
    if (before < 0) before = 0;
    int dd = d - before;
    if (dd < 0) dd = 0;
    return fmt_f(value, w - 4, dd) + "    ";
  }
  return fmt_e(value, w, d);
}

std::string fmt_complex(std::complex<double> value, int w, int d) {
  auto trim = [](std::string s) {
    auto p = s.find_first_not_of(' ');
    return p == std::string::npos ? s : s.substr(p);
  };
  return "(" + trim(fmt_e(value.real(), w, d)) + ", " + trim(fmt_e(value.imag(), w, d)) + ")";
}

std::string zero_as_dot0(double value, std::size_t w, std::string printed) {
  return value == 0.0 ? pad_left(".0", w) : printed;
}

}  // namespace dynalist::report
