// Root locus and damping-ratio-vs-speed pages of a speed sweep (root_locus.hpp).
#include "dynalist/plot/root_locus.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "canvas.hpp"
#include "frame.hpp"

namespace dynalist::plot {
namespace {

void colour_bar(Canvas& c, double x, double y, double w, double h, double lo, double hi, double fs,
                const std::string& label) {
  const int n = 100;
  for (int i = 0; i < n; ++i) {
    const double v = lo + (hi - lo) * (i + 0.5) / n;
    const Colour col = velocity_colour(v, lo, hi);
    cairo_set_source_rgb(c.cr(), col.r, col.g, col.b);
    cairo_rectangle(c.cr(), x, y + h - h * (i + 1) / n, w, h / n + 1e-3);
    cairo_fill(c.cr());
  }
  c.pen({0, 0, 0}, 0.01);
  c.rect(x, y, w, h);
  for (const Tick& t : linear_ticks(lo, hi, 5)) {
    if (t.value < lo || t.value > hi) continue;
    const double Y = y + h - (t.value - lo) / (hi - lo) * h;
    c.line(x + w, Y, x + w + 0.06, Y);
    c.text(x + w + 0.1, Y, t.label, fs, 0, 0.5);
  }
  c.text(x + w / 2, y - 0.12, label, fs, 0.5, 0);
}

void dot(Canvas& c, double x, double y, double r, Colour col) {
  cairo_set_source_rgb(c.cr(), col.r, col.g, col.b);
  cairo_new_sub_path(c.cr());
  cairo_arc(c.cr(), x, y, r, 0, 2 * std::numbers::pi);
  cairo_fill(c.cr());
}

}  // namespace

Colour velocity_colour(double v, double lo, double hi) {
  double t = hi > lo ? (v - lo) / (hi - lo) : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  // Blue -> cyan -> green -> yellow -> red.
  const double s = 4.0 * t;
  if (s < 1) return {0, s, 1};
  if (s < 2) return {0, 1, 2 - s};
  if (s < 3) return {s - 2, 1, 0};
  return {1, 4 - s, 0};
}

int render_sweep_plots(const LocusJob& job, PlotSink& sink) {
  const double H = job.size_in, W = page_width_in(H), fs = 0.018 * H;
  std::vector<double> re, im, vel, zeta;
  for (const auto& p : job.points) {
    re.push_back(p.re);
    im.push_back(p.im);
    vel.push_back(p.velocity);
    zeta.push_back(p.damping_ratio);
  }
  re.push_back(0.0);  // the imaginary axis is always in view
  const double vlo = vel.empty() ? 0 : *std::min_element(vel.begin(), vel.end());
  const double vhi = vel.empty() ? 1 : *std::max_element(vel.begin(), vel.end());

  sink.page("sweep_root_locus", W, H, [&](Canvas& c) {
    c.fill_background(W, H, {1, 1, 1});
    c.pen({0, 0, 0}, 0.01);  // text takes the current source
    c.text(W / 2, 0.5, job.title, fs * 1.3, 0.5, 1, true);
    c.text(W / 2, 0.85, "ROOT LOCUS OF THE SYSTEM MODES OVER THE SPEED SWEEP", fs, 0.5, 1);
    Frame f{1.3, 1.3, W - 3.2, H - 2.5, auto_linear_range(re), auto_linear_range(im)};
    draw_axes(c, f, "real part (1/s)", "imaginary part (rad/s)", fs);
    c.save();
    c.clip_to(f.x, f.y, f.w, f.h);
    c.pen({0.6, 0, 0}, 0.02, 0.08);  // the stability boundary
    c.line(f.px(0), f.y, f.px(0), f.y + f.h);
    for (const auto& p : job.points) dot(c, f.px(p.re), f.py(p.im), 0.025, velocity_colour(p.velocity, vlo, vhi));
    c.restore();
    colour_bar(c, W - 1.5, f.y + 0.3, 0.25, f.h - 0.6, vlo, vhi, fs, "velocity (" + job.velocity_unit + ")");
  });

  sink.page("sweep_damping", W, H, [&](Canvas& c) {
    c.fill_background(W, H, {1, 1, 1});
    c.pen({0, 0, 0}, 0.01);  // text takes the current source
    c.text(W / 2, 0.5, job.title, fs * 1.3, 0.5, 1, true);
    c.text(W / 2, 0.85, "DAMPING RATIO OF EACH TRACKED MODE VS SPEED", fs, 0.5, 1);
    std::vector<double> zr = zeta;
    zr.push_back(0.0);
    Frame f{1.3, 1.3, W - 2.3, H - 2.5, {vlo, vhi > vlo ? vhi : vlo + 1}, auto_linear_range(zr)};
    draw_axes(c, f, "velocity (" + job.velocity_unit + ")", "damping ratio", fs);
    c.save();
    c.clip_to(f.x, f.y, f.w, f.h);
    c.pen({0.6, 0, 0}, 0.015, 0.08);
    c.line(f.x, f.py(0), f.x + f.w, f.py(0));
    if (job.critical_velocity) {
      c.pen({0.8, 0, 0}, 0.02);
      c.line(f.px(*job.critical_velocity), f.y, f.px(*job.critical_velocity), f.y + f.h);
    }
    std::map<int, std::vector<const LocusPoint*>> by_mode;
    for (const auto& p : job.points) by_mode[p.mode].push_back(&p);
    for (const auto& [mode, pts] : by_mode) {
      const double hue = std::fmod(0.618034 * mode, 1.0);
      const Colour col = velocity_colour(hue, 0, 1);
      cairo_set_source_rgb(c.cr(), 0.8 * col.r, 0.8 * col.g, 0.8 * col.b);
      cairo_set_line_width(c.cr(), 0.015);
      cairo_set_dash(c.cr(), nullptr, 0, 0);
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const double X = f.px(pts[k]->velocity), Y = f.py(pts[k]->damping_ratio);
        if (k == 0) cairo_move_to(c.cr(), X, Y); else cairo_line_to(c.cr(), X, Y);
      }
      cairo_stroke(c.cr());
    }
    c.restore();
    if (job.critical_velocity)
      c.text(f.px(*job.critical_velocity), f.y - 0.1, "critical speed", fs, 0.5, 0);
  });
  return 2;
}

}  // namespace dynalist::plot
