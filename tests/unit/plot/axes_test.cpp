#include <gtest/gtest.h>

#include <cmath>

#include "dynalist/plot/axes.hpp"

namespace dynalist::plot {
namespace {

std::vector<Tick> majors(const std::vector<Tick>& t) {
  std::vector<Tick> out;
  for (const auto& x : t) if (x.major) out.push_back(x);
  return out;
}

void expect_rel(double a, double b) { EXPECT_NEAR(a, b, 1e-12 * std::abs(b)) << a << " vs " << b; }

TEST(LogTicks, NineDecadesToThousandth) {
  const auto t = log_ticks(1e-9, 1e-3);
  const auto m = majors(t);
  ASSERT_EQ(m.size(), 7u);
  for (int k = -9; k <= -3; ++k) {
    expect_rel(m[static_cast<std::size_t>(k + 9)].value, std::pow(10.0, k));
    EXPECT_EQ(m[static_cast<std::size_t>(k + 9)].label, "10^" + std::to_string(k));
  }
  // 2..9 in each of the six full decades, none beyond 1e-3.
  EXPECT_EQ(t.size() - m.size(), 6u * 8u);
  for (const auto& x : t) {
    EXPECT_GE(x.value, 1e-9 * (1 - 1e-12));
    EXPECT_LE(x.value, 1e-3 * (1 + 1e-12));
    if (!x.major) {
      EXPECT_TRUE(x.label.empty());
      const double mant = x.value / std::pow(10.0, std::floor(std::log10(x.value) + 1e-9));
      EXPECT_NEAR(mant, std::round(mant), 1e-9);
      EXPECT_GE(std::round(mant), 2);
      EXPECT_LE(std::round(mant), 9);
    }
  }
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_LT(t[i - 1].value, t[i].value);
}

TEST(LogTicks, TenthToHundred) {
  const auto t = log_ticks(0.1, 100);
  const auto m = majors(t);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0].label, "10^-1");
  EXPECT_EQ(m[1].label, "10^0");
  EXPECT_EQ(m[2].label, "10^1");
  EXPECT_EQ(m[3].label, "10^2");
  EXPECT_EQ(t.size(), 4u + 3u * 8u);
}

TEST(LogTicks, WithinOneDecadeLabelsMinors) {
  const auto t = log_ticks(2, 8);
  ASSERT_EQ(t.size(), 7u);  // 2,3,...,8
  EXPECT_TRUE(majors(t).empty());
  for (std::size_t i = 0; i < t.size(); ++i) {
    expect_rel(t[i].value, 2.0 + static_cast<double>(i));
    EXPECT_EQ(t[i].label, std::to_string(2 + i));
  }
  const auto small = log_ticks(3e-7, 5e-7);
  ASSERT_EQ(small.size(), 3u);
  EXPECT_EQ(small[0].label, "3×10^-7");
  EXPECT_EQ(small[2].label, "5×10^-7");
}

TEST(LogTicks, OneDecadeInsideLabelsBoth) {
  const auto t = log_ticks(0.5, 5);
  ASSERT_EQ(majors(t).size(), 1u);
  EXPECT_EQ(majors(t)[0].label, "10^0");
  EXPECT_EQ(t.front().label, "0.5");
  EXPECT_EQ(t.back().label, "5");
}

TEST(LinearTicks, StepsAreOneTwoFive) {
  for (auto [lo, hi] : std::vector<std::pair<double, double>>{{0, 1}, {-3.7, 12.2}, {0, 0.2}, {-1e-4, 3e-4}, {5, 2e6}}) {
    const auto t = linear_ticks(lo, hi);
    ASSERT_GE(t.size(), 3u) << lo << " " << hi;
    EXPECT_LE(t.size(), 12u);
    const double step = t[1].value - t[0].value;
    const double mant = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mant - 1) < 1e-9 || std::abs(mant - 2) < 1e-9 || std::abs(mant - 5) < 1e-9) << step;
    for (std::size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i].value - t[i - 1].value, step, 1e-9 * step);
    EXPECT_GE(t.front().value, lo - 1e-9 * step);
    EXPECT_LT(t.front().value - step, lo);
    EXPECT_LE(t.back().value, hi + 1e-9 * step);
    EXPECT_GT(t.back().value + step, hi);
    for (const auto& x : t) {
      EXPECT_TRUE(x.major);
      if (x.value == 0) EXPECT_EQ(x.label, "0");
      else EXPECT_NE(x.label.find_first_of("123456789"), std::string::npos) << x.label;  // no "-0.0"
      EXPECT_NEAR(std::remainder(x.value, step), 0.0, 1e-9 * step);
    }
  }
}

TEST(LinearTicks, Labels) {
  const auto t = linear_ticks(0, 1);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].label, "0");
  EXPECT_EQ(t[1].label, "0.2");
  EXPECT_EQ(t[5].label, "1.0");
  const auto n = linear_ticks(-20, 20);
  EXPECT_EQ(n.front().label, "-20");
  const auto tiny = linear_ticks(0, 4e-6);
  EXPECT_EQ(tiny.back().label, "4.0×10^-6");
}

TEST(AutoRange, LogSpansWholeDecadesAndSkipsNonPositive) {
  auto r = auto_log_range({3e-5, 0.2, 0.0, -4.0});
  EXPECT_TRUE(r.log);
  expect_rel(r.lo, 1e-5);
  expect_rel(r.hi, 1.0);
  r = auto_log_range({1e-3, 1e-1});  // exact decades are not widened (frequency axes)
  expect_rel(r.lo, 1e-3);
  expect_rel(r.hi, 1e-1);
  r = auto_log_range({1e-3, 0.098}, kHeadroomDecades);  // amplitudes: curves off the frame
  expect_rel(r.lo, 1e-4);
  expect_rel(r.hi, 1.0);
  r = auto_log_range({1.1e-3, 0.09}, kHeadroomDecades);
  expect_rel(r.lo, 1e-3);
  expect_rel(r.hi, 0.1);
  r = auto_log_range({0.0, -1.0});
  expect_rel(r.lo, 1.0);
  expect_rel(r.hi, 10.0);
  r = auto_log_range({1e-300, 2.0});
  expect_rel(r.hi, 10.0);
  expect_rel(r.lo, std::pow(10.0, 1 - kMaxDecades));
}

TEST(AutoRange, LinearContainsDataOnTicks) {
  const auto r = auto_linear_range({-0.31, 1.72, 0.5});
  EXPECT_LE(r.lo, -0.31);
  EXPECT_GE(r.hi, 1.72);
  // The bounds are ticks of the range, and at most one step of slack lies beyond the data.
  const auto t = linear_ticks(r.lo, r.hi);
  ASSERT_GE(t.size(), 2u);
  const double step = t[1].value - t[0].value;
  EXPECT_NEAR(t.front().value, r.lo, 1e-12);
  EXPECT_NEAR(t.back().value, r.hi, 1e-12);
  EXPECT_LT(r.hi - 1.72, step);
  EXPECT_LT(-0.31 - r.lo, step);
  // An extreme exactly on a tick still gets headroom.
  const auto e = auto_linear_range({0.0, 1.0});
  EXPECT_GT(e.hi, 1.0);
  EXPECT_LT(e.lo, 0.0);
  const auto c = auto_linear_range({2.0, 2.0});
  EXPECT_LT(c.lo, 2.0);
  EXPECT_GT(c.hi, 2.0);
}

TEST(Phase, RangeAndTicks) {
  const auto r = phase_range({5, 90, 170});
  EXPECT_EQ(r.lo, 0);
  EXPECT_EQ(r.hi, 180);
  const auto t = phase_ticks(r.lo, r.hi);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[1].label, "45");
  const auto wide = phase_ticks(-180, 180);
  ASSERT_EQ(wide.size(), 5u);
  EXPECT_EQ(wide[0].label, "-180");
}

}  // namespace
}  // namespace dynalist::plot
