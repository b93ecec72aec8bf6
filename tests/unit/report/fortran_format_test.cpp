#include "dynalist/report/fortran_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace dynalist::report {
namespace {

TEST(FortranFormat, EwdUsesZeroPointMantissaAsAppendixC) {
  EXPECT_EQ(fmt_e(-0.018704, 12, 5), "-0.18704E-01");
  EXPECT_EQ(fmt_e(-0.36709, 12, 5), "-0.36709E+00");
  EXPECT_EQ(fmt_e(1.0, 12, 5), " 0.10000E+01");
  EXPECT_EQ(fmt_e(0.0, 12, 5), " 0.00000E+00");
  EXPECT_EQ(fmt_e(-0.0, 12, 5), " 0.00000E+00");
}

TEST(FortranFormat, EwdRoundsIntoTheNextDecade) {
  // 0.999996 rounds to 1.0000 with 5 digits: 0.10000E+01, not 0.99999E+00 or 0.100000E+01
  EXPECT_EQ(fmt_e(0.999996, 12, 5), " 0.10000E+01");
  EXPECT_EQ(fmt_e(9.99996e-4, 12, 5), " 0.10000E-02");
}

TEST(FortranFormat, EwdDropsLeadingZeroWhenNarrow) {
  EXPECT_EQ(fmt_e(-0.018704, 11, 5), "-.18704E-01");
  EXPECT_EQ(fmt_e(0.5, 10, 5), ".50000E+00");
  EXPECT_EQ(fmt_e(-0.5, 9, 5), "*********");
}

TEST(FortranFormat, ThreeDigitExponentsDropTheE) {
  EXPECT_EQ(fmt_e(1.5e-101, 12, 5), " 0.15000-100");
  EXPECT_EQ(fmt_1pe(2.5e150, 10, 3), " 2.500+150");
}

TEST(FortranFormat, OnePeMatchesListingForms) {
  EXPECT_EQ(fmt_1pe(1.021, 10, 3), " 1.021E+00");
  EXPECT_EQ(fmt_1pe(-1550.0, 10, 3), "-1.550E+03");
  EXPECT_EQ(fmt_1pe(281250.0, 10, 3), " 2.813E+05");
  EXPECT_EQ(fmt_1pe(-2063.962860, 16, 9), "-2.063962860E+03");
  EXPECT_EQ(fmt_1pe(0.99996, 10, 3), " 1.000E+00");
  EXPECT_EQ(fmt_f(2.5, 4, 0), "  3.");
  EXPECT_EQ(fmt_f(0.00049, 6, 3), " 0.000");
  EXPECT_EQ(fmt_f(0.0005, 6, 3), " 0.001");
  EXPECT_EQ(fmt_f(99.96, 5, 1), "100.0");
  EXPECT_EQ(fmt_1pe(-0.0, 10, 3), " 0.000E+00");
  EXPECT_EQ(fmt_1pe(5.77348e-3, 12, 5), " 5.77348E-03");
}

TEST(FortranFormat, FwdAndIw) {
  EXPECT_EQ(fmt_f(450.0, 9, 4), " 450.0000");
  EXPECT_EQ(fmt_f(0.1, 6, 5), ".10000");
  EXPECT_EQ(fmt_f(0.1, 8, 5), " 0.10000");
  EXPECT_EQ(fmt_f(-0.00001, 6, 3), " 0.000");
  EXPECT_EQ(fmt_f(-0.5, 5, 3), "-.500");
  EXPECT_EQ(fmt_f(12345.0, 5, 1), "*****");
  EXPECT_EQ(fmt_i(23, 5), "   23");
  EXPECT_EQ(fmt_i(-123456, 5), "*****");
}

TEST(FortranFormat, NonFiniteValuesAreVisible) {
  EXPECT_EQ(fmt_1pe(std::nan(""), 10, 3), "       NaN");
  EXPECT_EQ(fmt_e(-INFINITY, 8, 3), "    -Inf");
}

TEST(FortranFormat, ComplexPairs) {
  EXPECT_EQ(fmt_complex({-0.018704, -0.36709}, 12, 5), "(-0.18704E-01, -0.36709E+00)");
}

TEST(FortranFormat, GwdSwitchesBetweenFAndE) {
  EXPECT_EQ(fmt_g(0.5, 12, 5), " 0.50000    ");
  EXPECT_EQ(fmt_g(1.0e-3, 12, 5), " 0.10000E-02");
}

// Whether the exact expansion `digits` (printf with 40 more digits than kept) ends in 5000...0
// right after the `kept` digits: an exact tie, which Fortran rounds away from zero and printf to even.
bool exact_tie(const std::string& digits, std::size_t kept) {
  return digits.size() > kept && digits[kept] == '5' && digits.find_first_not_of('0', kept + 1) == std::string::npos;
}

std::string digits_only(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == 'E' || c == 'e') break;
    if (c >= '0' && c <= '9') out += c;
  }
  return out;
}

// Away from exact ties, Fortran's half-away rounding and C's printf agree, so printf is an
// independent reference for the digits over many magnitudes.
TEST(FortranFormat, DigitsAgreeWithPrintfOverManyMagnitudes) {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-95, 95), digits(1, 12);
  char want[96];
  int compared = 0;
  for (int k = 0; k < 20000; ++k) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    const int d = digits(rng);
    char exact[128];
    std::snprintf(exact, sizeof exact, "%.*E", d + 40, v);
    if (exact_tie(digits_only(exact), static_cast<std::size_t>(d) + 1)) continue;
    ++compared;
    std::snprintf(want, sizeof want, "%.*E", d, v);
    const std::string expected = want;
    if (expected.size() - expected.find('E') > 4) continue;  // 3-digit exponents: Fortran spells them +ddd
    ASSERT_EQ(fmt_1pe(v, 40, d), pad_left(expected, 40)) << v << " d=" << d;
  }
  for (int k = 0; k < 20000; ++k) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng) / 8);
    const int d = digits(rng);
    char exact[160];
    std::snprintf(exact, sizeof exact, "%.*f", d + 40, v);
    const std::string all = digits_only(exact);
    if (exact_tie(all, all.size() - 40)) continue;
    ++compared;
    std::snprintf(want, sizeof want, "%.*f", d, v);
    std::string expected = want;
    if (expected.find_first_of("123456789") == std::string::npos && expected[0] == '-') expected.erase(0, 1);
    ASSERT_EQ(fmt_f(v, 60, d), pad_left(expected, 60)) << v << " d=" << d;
  }
  EXPECT_GT(compared, 39000);  // ties and 3-digit exponents are rare
}

TEST(FortranFormat, ZeroAsDot0RightJustifiedWhateverTheFormat) {
  EXPECT_EQ(zero_as_dot0(0.0, 11, " " + fmt_1pe(0.0, 10, 3)), "         .0");
  EXPECT_EQ(zero_as_dot0(-0.0, 6, fmt_f(-0.0, 6, 2)), "    .0");
  EXPECT_EQ(zero_as_dot0(2.5, 11, " " + fmt_1pe(2.5, 10, 3)), "  2.500E+00");
  EXPECT_EQ(zero_as_dot0(1e-300, 10, fmt_1pe(1e-300, 10, 3)), fmt_1pe(1e-300, 10, 3));  // tiny is not zero
}

}  // namespace
}  // namespace dynalist::report
