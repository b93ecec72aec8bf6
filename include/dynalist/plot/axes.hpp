// Axis arithmetic of the plots: ranges and ticks. Pure functions, no drawing.
#pragma once
#include <string>
#include <vector>

namespace dynalist::plot {

// Labels use '^' for a superscript exponent: "10^-3", "2×10^-5" (drawn raised by the renderer).
struct Tick { double value; bool major; std::string label; };

// Decades 10^k in [lo, hi] are major and labelled; 2..9 x 10^k are minor. When fewer than two
// decades fall inside, the minor ticks are labelled too (the renderer drops labels that would
// overlap). lo, hi > 0.
std::vector<Tick> log_ticks(double lo, double hi);

// Ticks at multiples of a 1/2/5 x 10^k step chosen so that about `target` ticks fall in
// [lo, hi]; all major and labelled.
std::vector<Tick> linear_ticks(double lo, double hi, int target = 6);

// The step linear_ticks uses.
double nice_step(double lo, double hi, int target = 6);

struct AxisRange {
  double lo = 0, hi = 1;
  bool log = false;
};

// Automatic log range: whole decades around the positive finite values (non-positive are
// skipped); at most kMaxDecades below the largest value. No positive value gives 1..10.
// An extreme closer than headroom_decades to its bounding decade gets one decade more (so a
// curve never lies on the frame); 0 for frequency axes, kHeadroomDecades for amplitudes.
inline constexpr int kMaxDecades = 20;
inline constexpr double kHeadroomDecades = 0.03;
AxisRange auto_log_range(const std::vector<double>& values, double headroom_decades = 0);

// Automatic linear range: the data widened by 2% and rounded out to the tick step; a constant
// gets +-1 (or +-10%).
AxisRange auto_linear_range(const std::vector<double>& values, int target = 6);

// Phase lag in degrees: multiples of 90 around the data; ticks every 45 (span <= 180) or 90.
AxisRange phase_range(const std::vector<double>& degrees);
std::vector<Tick> phase_ticks(double lo, double hi);

}  // namespace dynalist::plot
