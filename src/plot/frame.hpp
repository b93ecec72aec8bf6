// Private to src/plot: a linear plot frame (data to page inches) and its axes, ticks, grid
// and labels; shared by the sweep and study pages.
#pragma once
#include <numbers>
#include <string>

#include "canvas.hpp"
#include "dynalist/plot/axes.hpp"

namespace dynalist::plot {

struct Frame {
  double x, y, w, h;  // inches, top-left origin
  AxisRange xr, yr;
  double px(double v) const { return x + (v - xr.lo) / (xr.hi - xr.lo) * w; }
  double py(double v) const { return y + h - (v - yr.lo) / (yr.hi - yr.lo) * h; }
};

inline void draw_axes(Canvas& c, const Frame& f, const std::string& xlabel, const std::string& ylabel, double fs) {
  c.pen({0, 0, 0}, 0.012);
  c.rect(f.x, f.y, f.w, f.h);
  for (const Tick& t : linear_ticks(f.xr.lo, f.xr.hi)) {
    const double X = f.px(t.value);
    c.pen({0.85, 0.85, 0.85}, 0.006);
    c.line(X, f.y, X, f.y + f.h);
    c.pen({0, 0, 0}, 0.01);
    c.line(X, f.y + f.h, X, f.y + f.h - 0.08);
    c.text(X, f.y + f.h + 0.08, t.label, fs, 0.5, 1);
  }
  for (const Tick& t : linear_ticks(f.yr.lo, f.yr.hi)) {
    const double Y = f.py(t.value);
    c.pen({0.85, 0.85, 0.85}, 0.006);
    c.line(f.x, Y, f.x + f.w, Y);
    c.pen({0, 0, 0}, 0.01);
    c.line(f.x, Y, f.x + 0.08, Y);
    c.text(f.x - 0.08, Y, t.label, fs, 1, 0.5);
  }
  c.text(f.x + f.w / 2, f.y + f.h + 0.45, xlabel, fs * 1.1, 0.5, 1);
  c.text(f.x - 0.75, f.y + f.h / 2, ylabel, fs * 1.1, 0.5, 0.5, false, -std::numbers::pi / 2);
}

}  // namespace dynalist::plot
