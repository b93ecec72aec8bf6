// The speed-sweep pages through their plan: which modes are in colour, the legend, the critical
// speed's label and the axis ranges of the zoomed and full root locus, damping and Campbell panels.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "dynalist/plot/root_locus.hpp"

namespace dynalist::plot {
namespace {

std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

double zeta(std::complex<double> l) { return -l.real() / std::abs(l); }

// Velocities 10..20. Conjugate pairs (ids 2k, 2k+1) and one real pole far to the left:
//   0/1  Re -1 + 0.15 (v - 10), Im +-10: crosses Re = 0 at v = 16.67 (the critical mode is 1, the
//        member with negative Im, as the sweep may report it);
//   2/3  -0.5 +- 20i;  4/5  -3 +- 5i;  6  -2500;  7/8  -2 +- 40i;  9/10  -4 +- 30i;  11/12  -6 +- 60i.
std::complex<double> pole(int mode, double v) {
  const double sign = mode % 2 == 0 ? 1.0 : -1.0;
  switch (mode) {
    case 0: case 1: return {-1 + 0.15 * (v - 10), sign * 10};
    case 2: case 3: return {-0.5, sign * 20};
    case 4: case 5: return {-3, sign * 5};
    case 6: return {-2500, 0};
    case 7: return {-2, 40};
    case 8: return {-2, -40};
    case 9: return {-4, 30};
    case 10: return {-4, -30};
    case 11: return {-6, 60};
    default: return {-6, -60};
  }
}

LocusJob job_of_poles() {
  LocusJob job;
  job.title = "T";
  job.velocity_unit = "ft/s";
  for (int k = 0; k <= 10; ++k)
    for (int m = 0; m <= 12; ++m) {
      const double v = 10.0 + k;
      const auto l = pole(m, v);
      job.points.push_back({v, m, l.real(), l.imag(), zeta(l)});
    }
  job.critical_mode = 1;
  job.critical_velocity = 10 + 1 / 0.15;
  return job;
}

TEST(SweepPlan, CriticalAndLeastDampedModesInColourTheRestGrey) {
  const SweepPlotPlan plan = plan_sweep_plots(job_of_poles());
  ASSERT_EQ(plan.curves.size(), 13u);  // every mode once
  std::vector<int> coloured, grey;
  for (const SweepCurve& c : plan.curves) {
    (c.highlighted ? coloured : grey).push_back(c.mode);
    const bool is_grey = c.colour.r == kMutedMode.r && c.colour.g == kMutedMode.g && c.colour.b == kMutedMode.b;
    EXPECT_EQ(is_grey, !c.highlighted) << c.mode;
    EXPECT_EQ(c.label.empty(), !c.highlighted) << c.mode;
  }
  // Critical first, then by least damping; a conjugate of a chosen mode is passed over.
  EXPECT_EQ(coloured, (std::vector<int>{1, 2, 7, 11, 9}));
  EXPECT_EQ(grey, (std::vector<int>{0, 3, 4, 5, 6, 8, 10, 12}));
  // Grey curves come first so the coloured ones are drawn over them.
  EXPECT_FALSE(plan.curves.front().highlighted);
  EXPECT_TRUE(plan.curves.back().highlighted);
  const double z1 = zeta(pole(1, 20));  // the critical mode's least damping: at the top speed
  EXPECT_LT(z1, 0);
  EXPECT_EQ(plan.legend(), (std::vector<std::string>{"mode 2 (critical), min damping " + g3(z1),
                                                      "mode 3, min damping " + g3(zeta(pole(2, 10))),
                                                      "mode 8, min damping " + g3(zeta(pole(7, 10))),
                                                      "mode 12, min damping " + g3(zeta(pole(11, 10))),
                                                      "mode 10, min damping " + g3(zeta(pole(9, 10)))}));
  EXPECT_EQ(plan.critical_label, "critical speed 16.6667 ft/s");
  // Distinct colours for the highlighted modes.
  for (std::size_t a = 0; a < plan.curves.size(); ++a)
    for (std::size_t b = a + 1; b < plan.curves.size(); ++b)
      if (plan.curves[a].highlighted && plan.curves[b].highlighted) {
        const Colour ca = plan.curves[a].colour, cb = plan.curves[b].colour;
        EXPECT_FALSE(ca.r == cb.r && ca.g == cb.g && ca.b == cb.b) << plan.curves[a].mode << " " << plan.curves[b].mode;
      }
}

TEST(SweepPlan, RootLocusZoomedOnTheLeastDampedModesWithTheFullExtentSecond) {
  const SweepPlotPlan plan = plan_sweep_plots(job_of_poles());
  ASSERT_EQ(plan.pages.size(), 3u);
  EXPECT_EQ(plan.pages[0].stem, "sweep_root_locus");
  EXPECT_EQ(plan.pages[1].stem, "sweep_root_locus_full");
  EXPECT_EQ(plan.pages[2].stem, "sweep_damping");
  const SweepPanel& zoom = plan.pages[0].panels.at(0);
  const SweepPanel& full = plan.pages[1].panels.at(0);
  // Zoomed: the highlighted poles (Re -6 .. 0.5, |Im| 10 .. 60) and the imaginary axis; not -2500.
  EXPECT_LE(zoom.x.lo, -6);
  EXPECT_GT(zoom.x.lo, -8);
  EXPECT_GE(zoom.x.hi, 0.5);
  EXPECT_LT(zoom.x.hi, 2);
  EXPECT_LE(zoom.y.lo, 10);
  EXPECT_GE(zoom.y.lo, 0);  // the upper half-plane only
  EXPECT_GE(zoom.y.hi, 60);
  EXPECT_LE(zoom.y.hi, 70);
  // Full: every pole, both half-planes.
  EXPECT_LE(full.x.lo, -2500);
  EXPECT_GE(full.x.hi, 0.5);
  EXPECT_LE(full.y.lo, -60);
  EXPECT_GE(full.y.hi, 60);
  EXPECT_EQ(full.x_title, "real part (1/s)");
  // The critical point (ringed and labelled) is always in the zoomed view.
  LocusJob job = job_of_poles();
  job.critical_point = LocusPoint{16.7, 1, 0.0, -75.0, 0.0};
  const SweepPanel zoom2 = plan_sweep_plots(job).pages[0].panels.at(0);
  EXPECT_GE(zoom2.y.hi, 75);
  EXPECT_LT(zoom2.y.hi, 90);
  EXPECT_EQ(zoom2.x.lo, zoom.x.lo);
}

TEST(SweepPlan, DampingBesideTheCampbellDiagram) {
  const SweepPlotPlan plan = plan_sweep_plots(job_of_poles());
  const SweepPage& page = plan.pages.at(2);
  ASSERT_EQ(page.panels.size(), 2u);
  const SweepPanel& damping = page.panels[0];
  const SweepPanel& campbell = page.panels[1];
  for (const SweepPanel* p : {&damping, &campbell}) {
    EXPECT_EQ(p->x.lo, 10);  // the sweep's own range
    EXPECT_EQ(p->x.hi, 20);
    EXPECT_EQ(p->x_title, "velocity (ft/s)");
  }
  EXPECT_EQ(damping.y_title, "damping ratio");
  EXPECT_EQ(campbell.y_title, "frequency (Hz)");
  // Damping: the highlighted modes' ratios (the critical mode's negative one to mode 10's 0.13)
  // and zero; not the real pole's 1.
  EXPECT_LE(damping.y.lo, zeta(pole(1, 20)));
  EXPECT_GE(damping.y.hi, zeta(pole(9, 10)));
  EXPECT_LT(damping.y.hi, 0.5);
  // Campbell: every frequency from zero (the real pole) to 60 rad/s.
  EXPECT_LE(campbell.y.lo, 0);
  EXPECT_GE(campbell.y.hi, 60 / (2 * std::numbers::pi));
  EXPECT_LT(campbell.y.hi, 12);
}

TEST(SweepPlan, StableSweepHasNoCriticalLabelAndNoCriticalMode) {
  LocusJob job = job_of_poles();
  job.critical_mode.reset();
  job.critical_velocity.reset();
  const SweepPlotPlan plan = plan_sweep_plots(job);
  EXPECT_EQ(plan.critical_label, "");
  const auto legend = plan.legend();
  ASSERT_EQ(legend.size(), kHighlightedModes);
  EXPECT_EQ(legend.front(), "mode 1, min damping " + g3(zeta(pole(0, 20))));  // least damped of the pair, first id
  // A mode unstable throughout (no critical speed) is labelled so.
  job.critical_mode = 4;
  EXPECT_EQ(plan_sweep_plots(job).legend().front(), "mode 5 (unstable), min damping " + g3(zeta(pole(4, 10))));
}

TEST(SweepPlan, ASweepWithoutPointsStillHasItsPages) {
  const SweepPlotPlan plan = plan_sweep_plots(LocusJob{});
  ASSERT_EQ(plan.pages.size(), 3u);
  EXPECT_TRUE(plan.curves.empty());
  EXPECT_TRUE(plan.legend().empty());
  EXPECT_EQ(plan.pages[2].panels.at(0).x.lo, 0);
  EXPECT_EQ(plan.pages[2].panels.at(0).x.hi, 1);
  std::vector<Raster> pages;
  auto sink = open_raster_sink(pages);
  EXPECT_EQ(render_sweep_plots(LocusJob{}, *sink), 3);
}

}  // namespace
}  // namespace dynalist::plot
