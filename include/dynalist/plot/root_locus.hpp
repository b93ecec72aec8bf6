// Plots of a speed sweep (`dynalist sweep`): root locus (Re vs Im, points coloured by velocity, colour
// bar, imaginary axis marked) and damping ratio vs speed, one page each, into a PlotSink.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "dynalist/plot/plots.hpp"

namespace dynalist::plot {

struct LocusPoint {
  double velocity = 0;
  int mode = 0;  // tracked mode id (0-based)
  double re = 0, im = 0, damping_ratio = 0;
};
struct LocusJob {
  std::string title;
  std::vector<LocusPoint> points;
  std::optional<double> critical_velocity;  // marked on the damping plot
  std::string velocity_unit = "length units/s";  // the velocity axes' unit
  double size_in = 8.5;                     // page height in inches
};

// The colour of velocity v on the bar from lo (blue) to hi (red); RGB in 0..1.
struct Colour { double r, g, b; };
Colour velocity_colour(double v, double lo, double hi);

// Draws the two pages (PNG stems "sweep_root_locus", "sweep_damping"); returns 2.
int render_sweep_plots(const LocusJob& job, PlotSink& sink);

}  // namespace dynalist::plot
