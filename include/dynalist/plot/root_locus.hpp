// Plots of a speed sweep (`dynalist sweep`), into a PlotSink:
// 1. "sweep_root_locus": the root locus (Re vs |Im|, points coloured by velocity, colour bar,
//    imaginary axis marked) zoomed on the least-damped modes, whose tracks are drawn in colour,
//    the critical point ringed and labelled with the critical speed;
// 2. "sweep_root_locus_full": the same over the full extent of every pole (Re vs Im);
// 3. "sweep_damping": damping ratio against speed (left) and the Campbell diagram, frequency
//    against speed (right): the critical mode and the few least-damped modes in colour with a
//    legend, every other mode in light grey, the critical speed marked and labelled.
// plan_sweep_plots() says what the pages show before anything is drawn (tests check it).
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
  std::optional<double> critical_velocity;  // marked on the damping and Campbell panels
  std::optional<int> critical_mode;         // the critical (or unstable-throughout) mode's id
  std::optional<LocusPoint> critical_point; // the critical mode at the critical speed: ringed and
                                            // labelled on the root locus pages
  std::string velocity_unit = "length units/s";  // the velocity axes' unit
  std::string method;                       // the system method, a line under each page's heading
                                            // ("SYSTEM METHOD DENSE: ..."); "" = no line
  double size_in = 8.5;                     // page height in inches
};

// The colour of velocity v on the bar from lo (blue) to hi (red); RGB in 0..1.
struct Colour { double r, g, b; };
Colour velocity_colour(double v, double lo, double hi);

// How many modes are drawn in colour: the critical mode and the least-damped others.
inline constexpr std::size_t kHighlightedModes = 5;
// The colour of every other mode's curve.
inline constexpr Colour kMutedMode{0.82, 0.82, 0.82};

// One tracked mode's curve on the damping and Campbell panels.
struct SweepCurve {
  int mode = 0;              // tracked mode id (0-based)
  bool highlighted = false;  // in colour and in the legend
  Colour colour = kMutedMode;
  std::string label;         // the legend entry ("mode 1 (critical), min damping -0.0151"); "" when muted
  double min_damping = 0;    // the smallest damping ratio over the sweep
};

struct SweepPanel {
  AxisRange x, y;
  std::string x_title, y_title;
};
struct SweepPage {
  std::string stem, heading;
  std::string note;                // the job's method line under the heading ("" = none)
  std::vector<SweepPanel> panels;  // the damping page has two: damping ratio, then frequency
};

struct SweepPlotPlan {
  std::vector<SweepPage> pages;    // in drawing order (the stems of the header comment)
  // Every tracked mode once: the muted ones first, then the highlighted ones in legend order
  // (critical first, then by increasing minimum damping), so colour is drawn over grey.
  std::vector<SweepCurve> curves;
  std::string critical_label;      // "critical speed 632.85 ft/s"; "" without a critical speed
  std::vector<std::string> legend() const;  // the highlighted curves' labels, in order
};

// The pages, ranges and curve styles. Highlighted: the critical mode, then the modes of least
// minimum damping ratio, at most kHighlightedModes in all; a mode that is the complex conjugate
// of one already chosen (the same curves) is passed over. The zoomed locus spans the highlighted
// modes' points and the critical point (Im as |Im|: the locus is symmetric about the real axis)
// and the imaginary axis;
// the damping panel spans the highlighted modes' damping ratios and zero; the Campbell panel
// every mode's frequency |Im|/2pi and zero.
SweepPlotPlan plan_sweep_plots(const LocusJob& job);

// Draws the pages of plan_sweep_plots(job); returns how many (3).
int render_sweep_plots(const LocusJob& job, PlotSink& sink);

}  // namespace dynalist::plot
