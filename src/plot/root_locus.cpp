// Drawing the speed-sweep pages (root_locus.hpp) from plan_sweep_plots.
#include "dynalist/plot/root_locus.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "canvas.hpp"
#include "frame.hpp"

namespace dynalist::plot {
namespace {

using Track = std::vector<const LocusPoint*>;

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

Rgb rgb(Colour c) { return {c.r, c.g, c.b}; }

// A polyline through (x(p), y(p)) of a track, in the frame (the caller clips).
template <class X, class Y>
void track_line(Canvas& c, const Frame& f, const Track& pts, Colour col, double width, X x, Y y) {
  if (pts.empty()) return;
  c.pen(rgb(col), width);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const double X0 = f.px(x(*pts[k])), Y0 = f.py(y(*pts[k]));
    if (k == 0) cairo_move_to(c.cr(), X0, Y0);
    else cairo_line_to(c.cr(), X0, Y0);
  }
  cairo_stroke(c.cr());
}

void header(Canvas& c, double W, double H, double fs, const std::string& title, const SweepPage& page) {
  c.fill_background(W, H, {1, 1, 1});
  c.pen({0, 0, 0}, 0.01);  // text takes the current source
  c.text(W / 2, 0.5, title, fs * 1.3, 0.5, 1, true);
  c.text(W / 2, 0.85, page.heading, fs, 0.5, 1);
  if (!page.note.empty()) c.text(W / 2, 1.12, page.note, 0.85 * fs, 0.5, 1);
}

// The legend entries in columns of three rows from (x, y).
void legend(Canvas& c, double x, double y, double column_w, double fs, const std::vector<SweepCurve>& curves) {
  int k = 0;
  for (const SweepCurve& s : curves) {
    if (!s.highlighted) continue;
    const double X = x + column_w * (k / 3), Y = y + 1.6 * fs * (k % 3);
    c.pen(rgb(s.colour), 0.03);
    c.line(X, Y, X + 0.4, Y);
    c.pen({0, 0, 0}, 0.01);
    c.text(X + 0.5, Y, s.label, fs, 0, 0.5);
    ++k;
  }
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
  const SweepPlotPlan plan = plan_sweep_plots(job);
  const double H = job.size_in, W = page_width_in(H), fs = 0.018 * H;
  std::map<int, Track> tracks;
  for (const LocusPoint& p : job.points) tracks[p.mode].push_back(&p);
  double vlo = 0, vhi = 1;
  if (!job.points.empty()) {
    const auto [lo, hi] = std::minmax_element(job.points.begin(), job.points.end(),
                                              [](const LocusPoint& a, const LocusPoint& b) { return a.velocity < b.velocity; });
    vlo = lo->velocity;
    vhi = hi->velocity;
  }
  const std::string bar = "velocity (" + job.velocity_unit + ")";

  // The two root-locus pages: the zoomed one plots |Im| (the locus is symmetric about the real axis).
  for (int zoomed = 1; zoomed >= 0; --zoomed) {
    const SweepPage& page = plan.pages[zoomed ? 0 : 1];
    const SweepPanel& panel = page.panels.front();
    sink.page(page.stem, W, H, [&](Canvas& c) {
      header(c, W, H, fs, job.title, page);
      const double legend_h = zoomed ? 3 * 1.6 * fs + 0.2 : 0.0;
      Frame f{1.3, 1.3, W - 3.2, H - 2.5 - legend_h, panel.x, panel.y};
      draw_axes(c, f, panel.x_title, panel.y_title, fs);
      c.save();
      c.clip_to(f.x, f.y, f.w, f.h);
      c.pen({0.6, 0, 0}, 0.02, 0.08);  // the stability boundary
      c.line(f.px(0), f.y, f.px(0), f.y + f.h);
      const auto im = [&](const LocusPoint& p) { return zoomed ? std::abs(p.im) : p.im; };
      if (zoomed)
        for (const SweepCurve& s : plan.curves)
          if (s.highlighted) track_line(c, f, tracks[s.mode], s.colour, 0.012, [](const LocusPoint& p) { return p.re; }, im);
      for (const auto& p : job.points) dot(c, f.px(p.re), f.py(im(p)), 0.025, velocity_colour(p.velocity, vlo, vhi));
      if (job.critical_point && !plan.critical_label.empty()) {
        // A ring round the critical point, its label to the left (the unstable side is to the right).
        const double X = f.px(job.critical_point->re), Y = f.py(im(*job.critical_point));
        c.pen({0.8, 0, 0}, 0.02);
        cairo_new_sub_path(c.cr());
        cairo_arc(c.cr(), X, Y, 0.09, 0, 2 * std::numbers::pi);
        cairo_stroke(c.cr());
        const double w = c.text_width(plan.critical_label, fs);
        cairo_set_source_rgb(c.cr(), 1, 1, 1);  // on a white patch: the label stays readable over points
        cairo_rectangle(c.cr(), X - 0.14 - w - 0.04, Y - 0.12 - 1.1 * fs, w + 0.08, 1.4 * fs);
        cairo_fill(c.cr());
        c.pen({0.8, 0, 0}, 0.01);
        c.text(X - 0.14, Y - 0.12, plan.critical_label, fs, 1.0, 0);
      }
      c.restore();
      colour_bar(c, W - 1.5, f.y + 0.3, 0.25, f.h - 0.6, vlo, vhi, fs, bar);
      if (zoomed) legend(c, f.x, f.y + f.h + 0.85, 0.5 * f.w, fs, plan.curves);
    });
  }

  // Damping ratio (left) and Campbell diagram (right) against speed, one legend below both.
  const SweepPage& page = plan.pages[2];
  sink.page(page.stem, W, H, [&](Canvas& c) {
    header(c, W, H, fs, job.title, page);
    const double gap = 1.1, x0 = 1.1, w = (W - x0 - 0.4 - gap) / 2, h = H - 3.3;
    for (std::size_t k = 0; k < page.panels.size(); ++k) {
      const SweepPanel& panel = page.panels[k];
      const Frame f{x0 + static_cast<double>(k) * (w + gap), 1.3, w, h, panel.x, panel.y};
      draw_axes(c, f, panel.x_title, panel.y_title, fs);
      c.save();
      c.clip_to(f.x, f.y, f.w, f.h);
      c.pen({0.6, 0, 0}, 0.015, 0.08);
      c.line(f.x, f.py(0), f.x + f.w, f.py(0));
      if (job.critical_velocity) {
        c.pen({0.8, 0, 0}, 0.02);
        c.line(f.px(*job.critical_velocity), f.y, f.px(*job.critical_velocity), f.y + f.h);
      }
      const auto v = [](const LocusPoint& p) { return p.velocity; };
      const auto y = [&](const LocusPoint& p) {
        return k == 0 ? p.damping_ratio : std::abs(p.im) / (2 * std::numbers::pi);
      };
      for (const SweepCurve& s : plan.curves)  // muted first, the highlighted on top
        track_line(c, f, tracks[s.mode], s.colour, s.highlighted ? 0.03 : 0.01, v, y);
      c.restore();
      if (job.critical_velocity) {
        c.pen({0.8, 0, 0}, 0.01);
        // Centred over the line, or ending at it near the panel's right edge.
        const double X = f.px(*job.critical_velocity), half = 0.5 * c.text_width(plan.critical_label, fs);
        c.text(X, f.y - 0.08, plan.critical_label, fs, X + half > f.x + f.w ? 1.0 : 0.5, 0);
      }
    }
    legend(c, x0, 1.3 + h + 0.85, 0.5 * (W - x0 - 0.4), fs, plan.curves);
  });
  return static_cast<int>(plan.pages.size());
}

}  // namespace dynalist::plot
