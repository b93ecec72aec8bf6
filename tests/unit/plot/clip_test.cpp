// Pixel checks on pages kept in memory: curves stay inside the plot area (clipping), and a fixed
// scale is the one drawn.
#include <gtest/gtest.h>

#include <cmath>

#include "dynalist/plot/plots.hpp"
#include "unit/plot/oscillator.hpp"

namespace dynalist::plot {
namespace {

// The response curve is blue; grid and text are grey/black, the input curve orange, notes red.
bool bluish(std::uint32_t p) {
  const int r = static_cast<int>((p >> 16) & 0xFF), g = static_cast<int>((p >> 8) & 0xFF),
            b = static_cast<int>(p & 0xFF);
  return b > r + 40 && b > g + 20;
}

struct Counts { long inside = 0, outside = 0; int top_row = -1; };

Counts count_blue(const Raster& r, double size_in) {
  const Box a = plot_area_in(size_in);
  const double ppi = kPngPixelsPerInch;
  // Allow the half line width that straddles the frame.
  const double slack = 3;
  Counts c;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      if (!bluish(r.at(x, y))) continue;
      const bool in = x >= a.x * ppi - slack && x <= (a.x + a.w) * ppi + slack && y >= a.y * ppi - slack &&
                      y <= (a.y + a.h) * ppi + slack;
      (in ? c.inside : c.outside)++;
      if (in && (c.top_row < 0 || y < c.top_row)) c.top_row = y;
    }
  return c;
}

PlotJob job_for(double size) {
  PlotJob j;
  j.title = "CLIP TEST";
  j.case_label = "case 1 (Segment 4)";
  j.case_number = 1;
  j.size_in = size;
  j.look = {10};
  j.nplot = {1};
  return j;
}

TEST(Clip, FixedScaleCurveIsClippedToThePlotArea) {
  const auto r = testing::oscillator_result({9});
  auto job = job_for(8.0);
  job.freqsc = {{1e-4, 1e-3}};  // the resonance peak (about 2e-3) goes off the top
  job.perdsc = {{-1e-4, 1e-4}};  // the waveform (about 3.3e-4) goes off both ends
  std::vector<Raster> pages;
  auto sink = open_raster_sink(pages);
  ASSERT_EQ(render_response(r, job, *sink), 4);
  ASSERT_EQ(pages.size(), 4u);
  EXPECT_EQ(pages[0].height, 800);
  EXPECT_EQ(pages[0].width, 1035);
  for (const auto& p : pages) {
    const Counts c = count_blue(p, 8.0);
    EXPECT_GT(c.inside, 300) << p.stem;
    EXPECT_EQ(c.outside, 0) << p.stem;
  }
  // The peak leaves through the top of the frame: blue reaches the frame's top row.
  const Box a = plot_area_in(8.0);
  EXPECT_LE(count_blue(pages[0], 8.0).top_row, static_cast<int>(a.y * kPngPixelsPerInch) + 3);
  EXPECT_LE(count_blue(pages[3], 8.0).top_row, static_cast<int>(a.y * kPngPixelsPerInch) + 3);
}

TEST(Clip, AutomaticScaleKeepsThePeakBelowTheFrame) {
  const auto r = testing::oscillator_result({9});
  std::vector<Raster> pages;
  auto sink = open_raster_sink(pages);
  ASSERT_EQ(render_response(r, job_for(8.0), *sink), 4);
  const Box a = plot_area_in(8.0);
  const Counts c = count_blue(pages[0], 8.0);
  EXPECT_EQ(c.outside, 0);
  // Automatic: 1e-6 .. 1e-2 over the amplitude panel; the 2e-3 peak sits well below the top.
  EXPECT_GT(c.top_row, static_cast<int>(a.y * kPngPixelsPerInch) + 20);
}

}  // namespace
}  // namespace dynalist::plot
