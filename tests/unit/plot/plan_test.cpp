#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dynalist/plot/plots.hpp"
#include "unit/plot/oscillator.hpp"

namespace dynalist::plot {
namespace {

PlotJob job_for(std::vector<int> look, std::vector<int> nplot) {
  PlotJob j;
  j.title = "TEST OSCILLATOR";
  j.case_label = "case 5 (Segment 4)";
  j.case_number = 5;
  j.look = std::move(look);
  j.nplot = std::move(nplot);
  return j;
}

double max_amp(const solve::FrequencyCurve& c) { return c.response.cwiseAbs().maxCoeff(); }
double min_amp(const solve::FrequencyCurve& c) { return c.response.cwiseAbs().minCoeff(); }

TEST(Plan, FourPagesPerPlottedCoordinateInLookOrder) {
  const auto r = testing::oscillator_result({9, 10, 19});
  const auto pages = plan_plots(r, job_for({10, 11, 20}, {1, 0, 1}));
  ASSERT_EQ(pages.size(), 8u);
  EXPECT_EQ(pages[0].stem, "case05_u010_freq");
  EXPECT_EQ(pages[1].stem, "case05_u010_psd");
  EXPECT_EQ(pages[2].stem, "case05_u010_sine");
  EXPECT_EQ(pages[3].stem, "case05_u010_periodic");
  EXPECT_EQ(pages[4].stem, "case05_u020_freq");
  EXPECT_EQ(pages[4].look_index, 2);
}

TEST(Plan, NplotZeroOrMissingDrawsNothing) {
  const auto r = testing::oscillator_result({9, 10});
  EXPECT_TRUE(plan_plots(r, job_for({10, 11}, {0, 0})).empty());
  EXPECT_TRUE(plan_plots(r, job_for({10, 11}, {})).empty());
}

TEST(Plan, CurvesFoundByCoordinateWhenOutOfOrder) {
  auto r = testing::oscillator_result({9, 10});
  std::swap(r.frequency[0], r.frequency[1]);
  const auto pages = plan_plots(r, job_for({10}, {1}));
  ASSERT_FALSE(pages.empty());
  const auto& c = r.frequency[1];  // u0 = 9 after the swap
  ASSERT_EQ(c.u, 9);
  EXPECT_LE(pages[0].y.lo, min_amp(c));
  EXPECT_GE(pages[0].y.hi, max_amp(c));
}

TEST(Plan, AutomaticFrequencyScaleSpansDataInWholeDecades) {
  const auto r = testing::oscillator_result({9});
  auto job = job_for({10}, {1});
  job.freqsc = {{0.0, 1e-2}};  // one zero bound = automatic
  const auto p = plan_plots(r, job).at(0);
  EXPECT_FALSE(p.y_fixed);
  EXPECT_TRUE(p.y.log);
  const double lmin = std::log10(p.y.lo), lmax = std::log10(p.y.hi);
  EXPECT_NEAR(lmin, std::round(lmin), 1e-9);
  EXPECT_NEAR(lmax, std::round(lmax), 1e-9);
  EXPECT_LE(p.y.lo, min_amp(r.frequency[0]));
  EXPECT_GE(p.y.hi, max_amp(r.frequency[0]));
  EXPECT_GT(p.y.lo * 10, min_amp(r.frequency[0]));  // no spare decade
  EXPECT_LT(p.y.hi / 10, max_amp(r.frequency[0]));
  // Frequencies 0.1 .. 100 Hz are whole decades already.
  EXPECT_NEAR(p.x.lo, 0.1, 1e-12);
  EXPECT_NEAR(p.x.hi, 100, 1e-9);
  // Phase lag of a force-driven oscillator runs 0..180 degrees.
  EXPECT_EQ(p.phase.lo, 0);
  EXPECT_EQ(p.phase.hi, 180);
}

TEST(Plan, FixedScaleHonouredWhenDataExceedIt) {
  const auto r = testing::oscillator_result({9});
  auto job = job_for({10}, {1});
  job.freqsc = {{1e-4, 1e-3}};
  job.psdsc = {{1e-9, 1e-6}};
  job.perdsc = {{0.0, 1e-3}};  // PERDSC: one non-zero bound already fixes the scale
  ASSERT_GT(max_amp(r.frequency[0]), 1e-3);
  ASSERT_LT(min_amp(r.frequency[0]), 1e-4);
  const auto pages = plan_plots(r, job);
  ASSERT_EQ(pages.size(), 4u);
  EXPECT_TRUE(pages[0].y_fixed);
  EXPECT_EQ(pages[0].y.lo, 1e-4);
  EXPECT_EQ(pages[0].y.hi, 1e-3);
  ASSERT_EQ(pages[0].notes.size(), 1u);
  EXPECT_NE(pages[0].notes[0].find("clipped"), std::string::npos);
  EXPECT_EQ(pages[1].y.lo, 1e-9);
  EXPECT_EQ(pages[1].y.hi, 1e-6);
  EXPECT_FALSE(pages[2].y_fixed);  // no SINESC given
  EXPECT_TRUE(pages[3].y_fixed);
  EXPECT_FALSE(pages[3].y.log);
  EXPECT_EQ(pages[3].y.lo, 0.0);
  EXPECT_EQ(pages[3].y.hi, 1e-3);
  EXPECT_EQ(pages[3].x.lo, 0.0);
  EXPECT_DOUBLE_EQ(pages[3].x.hi, 0.2);  // exactly one period
}

TEST(Plan, UnusableLogScaleFallsBackWithNote) {
  const auto r = testing::oscillator_result({9});
  auto job = job_for({10}, {1});
  job.freqsc = {{-1.0, 1.0}};
  const auto p = plan_plots(r, job).at(0);
  EXPECT_FALSE(p.y_fixed);
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_NE(p.notes[0].find("FREQSC ignored"), std::string::npos);
  EXPECT_LE(p.y.lo, min_amp(r.frequency[0]));
}

TEST(Plan, AccelerationPhaseLagNearMinus180AtLowFrequency) {
  const auto r = testing::oscillator_result({9}, 2);
  const auto p = plan_plots(r, job_for({10}, {1})).at(0);
  // (iW)^2 H: lag -180 + small at low frequency, up to 0 above resonance; (-180, 180].
  EXPECT_EQ(p.phase.lo, -180);
  EXPECT_EQ(p.phase.hi, 0);
}

}  // namespace
}  // namespace dynalist::plot

namespace dynalist::plot {
namespace {

TEST(Plan, ZeroResponseIsSaidNotLeftBlank) {
  auto r = testing::oscillator_result({0});
  r.frequency[0].response.setZero();
  PlotJob job;
  job.look = {1};
  job.nplot = {1};
  const auto p = plan_plots(r, job).at(0);
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_NE(p.notes[0].find("no positive value"), std::string::npos);
}

}  // namespace
}  // namespace dynalist::plot

namespace dynalist::plot {
namespace {

TEST(Plan, AutomaticScaleCapsDecadesAndSaysSo) {
  auto r = testing::oscillator_result({0});
  r.frequency[0].response[5] = 1e-60;
  PlotJob job;
  job.look = {1};
  job.nplot = {1};
  const auto p = plan_plots(r, job).at(0);
  EXPECT_NEAR(std::log10(p.y.hi) - std::log10(p.y.lo), kMaxDecades, 1e-9);
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_NE(p.notes[0].find("20 decades"), std::string::npos);
}

}  // namespace
}  // namespace dynalist::plot
