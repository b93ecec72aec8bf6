// Drawing the Segment 4 plots: header, framed panels with ticks and grid, clipped curves, legend.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

#include "canvas.hpp"
#include "dynalist/plot/plots.hpp"
#include "plot_data.hpp"

namespace dynalist::plot {
namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{1, 1, 1};
constexpr Rgb kGrid{0.82, 0.82, 0.82};
constexpr Rgb kMinorGrid{0.92, 0.92, 0.92};
constexpr Rgb kResponse{0.05, 0.25, 0.70};  // dark blue, solid
constexpr Rgb kInput{0.85, 0.35, 0.0};      // orange, dashed: distinct in grey too
constexpr Rgb kNote{0.55, 0.0, 0.0};

const char* kind_name(int kind) {
  return kind == 1 ? "VELOCITY" : kind == 2 ? "ACCELERATION" : "DISPLACEMENT";
}

std::string sci(double v) {  // 1.234E-03, C locale
  char buf[48];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, 3);
  std::string s(buf, res.ptr);
  for (auto& ch : s) if (ch == 'e') ch = 'E';
  return s;
}

// All lengths are multiples of the page height over 11 in, so SIZE scales everything.
struct Style {
  double f;
  double title() const { return 0.20 * f; }
  double heading() const { return 0.18 * f; }
  double label() const { return 0.15 * f; }
  double tick_label() const { return 0.14 * f; }
  double small() const { return 0.12 * f; }
  double frame() const { return 0.014 * f; }
  double curve() const { return 0.022 * f; }
  double grid() const { return 0.007 * f; }
  double major_tick() const { return 0.10 * f; }
  double minor_tick() const { return 0.055 * f; }
  double dash() const { return 0.10 * f; }
};

struct Rect { double x, y, w, h; };

struct Axis {
  AxisRange r;
  double a0, a1;  // page coordinates of r.lo and r.hi
  double map(double v) const {
    const double t = r.log ? (std::log10(v) - std::log10(r.lo)) / (std::log10(r.hi) - std::log10(r.lo))
                           : (v - r.lo) / (r.hi - r.lo);
    return a0 + t * (a1 - a0);
  }
  bool usable(double v) const { return std::isfinite(v) && (!r.log || v > 0); }
};

std::vector<Tick> ticks_for(const AxisRange& r, bool phase) {
  if (r.log) return log_ticks(r.lo, r.hi);
  return phase ? phase_ticks(r.lo, r.hi) : linear_ticks(r.lo, r.hi);
}

// Liang-Barsky: clip segment to a (generous) box so cairo never sees huge coordinates.
bool clip_segment(double& x0, double& y0, double& x1, double& y1, const Rect& b) {
  double t0 = 0, t1 = 1;
  const double dx = x1 - x0, dy = y1 - y0;
  const std::array<double, 4> p{-dx, dx, -dy, dy};
  const std::array<double, 4> q{x0 - b.x, b.x + b.w - x0, y0 - b.y, b.y + b.h - y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return false;
  const double nx0 = x0 + t0 * dx, ny0 = y0 + t0 * dy;
  x1 = x0 + t1 * dx; y1 = y0 + t1 * dy;
  x0 = nx0; y0 = ny0;
  return true;
}

class Page {
 public:
  Page(Canvas& c, const PlotJob& job, double w, double h) : c_(c), job_(job), w_(w), h_(h), s_{h / 11.0} {}

  void header(const std::string& heading, const std::string& stats) {
    c_.fill_background(w_, h_, kWhite);
    c_.pen(kBlack, s_.frame());
    const double left = 0.6 * s_.f, right = w_ - 0.6 * s_.f;
    double y = 0.55 * s_.f;
    // An 80-column title card must not run into the case label: shrink it to fit.
    const double room = right - left - c_.text_width(job_.case_label, s_.label()) - 0.3 * s_.f;
    double ts = s_.title();
    const double tw = c_.text_width(job_.title, ts, true);
    if (tw > room && room > 0) ts *= room / tw;
    c_.text(left, y, job_.title, ts, 0, 0, true);
    c_.text(right, y, job_.case_label, s_.label(), 1, 0);
    y += 0.32 * s_.f;
    c_.text(left, y, heading, s_.heading(), 0, 0, true);
    if (!stats.empty()) c_.text(left, y + 0.27 * s_.f, stats, s_.label(), 0, 0);
  }

  Rect full_area() const {
    const Box b = plot_area_in(h_);
    return {b.x, b.y, b.w, b.h};
  }

  // Frame, grid, ticks and labels of one panel; returns the axes for the curves.
  std::pair<Axis, Axis> panel(const Rect& a, const AxisRange& xr, const AxisRange& yr, const std::string& xtitle,
                              const std::string& ytitle, bool x_labels, bool y_phase = false) {
    Axis ax{xr, a.x, a.x + a.w}, ay{yr, a.y + a.h, a.y};
    const auto xt = ticks_for(xr, false), yt = ticks_for(yr, y_phase);
    // Minor ticks and their grid only when a decade is long enough to hold them.
    const bool x_minor = !xr.log || decade_len(ax) > 0.35 * s_.f;
    const bool y_minor = !yr.log || decade_len(ay) > 0.35 * s_.f;
    // Grid first, under everything: minor lines, then major lines over them. Each group and the
    // ticks are one path and one stroke (a stroke per line multiplied the PDF's size and time).
    for (const bool major : {false, true}) {
      for (const auto& t : xt)
        if (t.major == major && (major || x_minor)) {
          const double x = ax.map(t.value);
          c_.segment(x, a.y, x, a.y + a.h);
        }
      for (const auto& t : yt)
        if (t.major == major && (major || y_minor)) {
          const double y = ay.map(t.value);
          c_.segment(a.x, y, a.x + a.w, y);
        }
      c_.pen(major ? kGrid : kMinorGrid, s_.grid());
      c_.stroke();
    }
    c_.pen(kBlack, s_.frame());
    c_.rect(a.x, a.y, a.w, a.h);
    for (const auto& t : xt) {
      if (!t.major && !x_minor) continue;
      const double x = ax.map(t.value), len = t.major ? s_.major_tick() : s_.minor_tick();
      c_.segment(x, a.y + a.h, x, a.y + a.h - len);
      c_.segment(x, a.y, x, a.y + len);
    }
    for (const auto& t : yt) {
      if (!t.major && !y_minor) continue;
      const double y = ay.map(t.value), len = t.major ? s_.major_tick() : s_.minor_tick();
      c_.segment(a.x, y, a.x + len, y);
      c_.segment(a.x + a.w, y, a.x + a.w - len, y);
    }
    c_.stroke();
    // Labels: majors first, then minors where they fit; never two overlapping.
    const double ts = s_.tick_label();
    const double gap = 0.4 * ts;
    if (x_labels) {
      std::vector<std::pair<double, double>> used;
      for (int pass = 0; pass < 2; ++pass)
        for (const auto& t : xt) {
          if (t.label.empty() || t.major != (pass == 0)) continue;
          const double x = ax.map(t.value), hw = 0.5 * c_.text_width(t.label, ts);
          if (!fits(used, x - hw - gap, x + hw + gap)) continue;
          used.push_back({x - hw - gap, x + hw + gap});
          c_.text(x, a.y + a.h + 0.12 * s_.f, t.label, ts, 0.5, 1.0);
        }
      c_.text(a.x + 0.5 * a.w, a.y + a.h + 0.55 * s_.f, xtitle, s_.label(), 0.5, 0.0, true);
    }
    double widest = 0;
    std::vector<std::pair<double, double>> used;
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& t : yt) {
        if (t.label.empty() || t.major != (pass == 0)) continue;
        const double y = ay.map(t.value), hh = 0.5 * 1.25 * ts;  // superscripts stand taller
        if (!fits(used, y - hh - gap, y + hh + gap)) continue;
        used.push_back({y - hh - gap, y + hh + gap});
        c_.text(a.x - 0.08 * s_.f, y, t.label, ts, 1.0, 0.5);
        widest = std::max(widest, c_.text_width(t.label, ts));
      }
    c_.text(a.x - 0.08 * s_.f - widest - 0.18 * s_.f, a.y + 0.5 * a.h, ytitle, s_.label(), 0.5, 0.0, true,
            -std::numbers::pi / 2);
    return {ax, ay};
  }

  // A polyline clipped to the panel; breaks at unusable points and (phase) at wraps.
  void curve(const Rect& a, const Axis& ax, const Axis& ay, const std::vector<double>& xs,
             const std::vector<double>& ys, Rgb colour, bool dashed, double wrap_jump = 0) {
    c_.save();
    const double half = 0.5 * s_.curve();  // a curve on the frame stays visible
    c_.clip_to(a.x - half, a.y - half, a.w + 2 * half, a.h + 2 * half);
    c_.pen(colour, s_.curve(), dashed ? s_.dash() : 0);
    const Rect box{a.x - a.w, a.y - a.h, 3 * a.w, 3 * a.h};
    cairo_t* cr = c_.cr();
    bool open = false;
    double ex = 0, ey = 0;  // end of the current subpath
    const std::size_t n = std::min(xs.size(), ys.size());
    for (std::size_t i = 1; i < n; ++i) {
      if (!ax.usable(xs[i - 1]) || !ax.usable(xs[i]) || !ay.usable(ys[i - 1]) || !ay.usable(ys[i]) ||
          (wrap_jump > 0 && std::abs(ys[i] - ys[i - 1]) > wrap_jump)) {
        open = false;
        continue;
      }
      double x0 = ax.map(xs[i - 1]), y0 = ay.map(ys[i - 1]), x1 = ax.map(xs[i]), y1 = ay.map(ys[i]);
      if (!clip_segment(x0, y0, x1, y1, box)) { open = false; continue; }
      if (!open || x0 != ex || y0 != ey) cairo_move_to(cr, x0, y0);
      cairo_line_to(cr, x1, y1);
      open = true; ex = x1; ey = y1;
    }
    cairo_stroke(cr);
    c_.restore();
  }

  struct Entry { std::string label; Rgb colour; bool dashed; };
  // Legend in the panel corner holding the fewest curve points.
  void legend(const Rect& a, const Axis& ax, const Axis& ay, const std::vector<Entry>& entries,
              const std::vector<std::pair<const std::vector<double>*, const std::vector<double>*>>& data) {
    const double ls = s_.label(), row = 1.6 * ls, sample = 0.6 * s_.f, pad = 0.12 * s_.f;
    double tw = 0;
    for (const auto& e : entries) tw = std::max(tw, c_.text_width(e.label, ls));
    const double bw = pad * 3 + sample + tw, bh = pad * 2 + row * static_cast<double>(entries.size()) - (row - ls);
    const double m = 0.15 * s_.f;
    const std::array<std::pair<double, double>, 4> corners{{{a.x + a.w - m - bw, a.y + m},
                                                            {a.x + m, a.y + m},
                                                            {a.x + a.w - m - bw, a.y + a.h - m - bh},
                                                            {a.x + m, a.y + a.h - m - bh}}};
    std::size_t best = 0, best_hits = SIZE_MAX;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      std::size_t hits = 0;
      for (const auto& [xs, ys] : data)
        for (std::size_t i = 0; i < std::min(xs->size(), ys->size()); ++i) {
          if (!ax.usable((*xs)[i]) || !ay.usable((*ys)[i])) continue;
          const double x = ax.map((*xs)[i]), y = ay.map((*ys)[i]);
          if (x >= corners[k].first && x <= corners[k].first + bw && y >= corners[k].second &&
              y <= corners[k].second + bh)
            ++hits;
        }
      if (hits < best_hits) { best_hits = hits; best = k; }
    }
    const auto [bx, by] = corners[best];
    cairo_t* cr = c_.cr();
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_fill(cr);
    c_.pen(kBlack, s_.grid() * 1.5);
    c_.rect(bx, by, bw, bh);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const double y = by + pad + 0.5 * ls + row * static_cast<double>(k);
      c_.pen(entries[k].colour, s_.curve(), entries[k].dashed ? s_.dash() : 0);
      c_.line(bx + pad, y, bx + pad + sample, y);
      c_.pen(kBlack, s_.frame());
      c_.text(bx + 2 * pad + sample, y, entries[k].label, ls, 0, 0.5);
    }
  }

  void notes(const std::vector<std::string>& lines) {
    double y = h_ - 0.25 * s_.f;
    for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
      c_.pen(kNote, s_.frame());
      c_.text(0.6 * s_.f, y, "NOTE: " + *it, s_.small(), 0, 0);
      y -= 1.5 * s_.small();
    }
  }

  double f() const { return s_.f; }

 private:
  static bool fits(const std::vector<std::pair<double, double>>& used, double lo, double hi) {
    return std::none_of(used.begin(), used.end(), [&](const auto& u) { return lo < u.second && hi > u.first; });
  }
  static double decade_len(const Axis& a) {
    return std::abs(a.a1 - a.a0) / std::max(1e-12, std::log10(a.r.hi) - std::log10(a.r.lo));
  }
  Canvas& c_;
  const PlotJob& job_;
  double w_, h_;
  Style s_;
};

std::string heading(const char* what, const PlotJob& job, int u) {
  return std::string(what) + "  -  " + kind_name(job.kind) + " AT u-COORDINATE " + std::to_string(u);
}

void draw_frequency(Canvas& c, const PlotJob& job, const PlotPage& p, const solve::FrequencyCurve& fc,
                    double w, double h) {
  Page pg(c, job, w, h);
  pg.header(heading("FREQUENCY RESPONSE", job, p.u), "");
  const Rect full = pg.full_area();
  const double gap = 0.35 * pg.f();
  const Rect top{full.x, full.y, full.w, 0.66 * (full.h - gap)};
  const Rect bottom{full.x, top.y + top.h + gap, full.w, full.h - top.h - gap};
  const auto xs = values_of(fc.freq_hz);
  const auto amp = amplitudes(fc.response);
  const auto lag = phase_lags_deg(fc.response);
  const std::string kind = kind_name(job.kind);
  auto [ax, ay] = pg.panel(top, p.x, p.y, "", kind + " AMPLITUDE", false);
  pg.curve(top, ax, ay, xs, amp, kResponse, false);
  auto [bx, by] = pg.panel(bottom, p.x, p.phase, "FREQUENCY (Hz)", "PHASE LAG (deg)", true, true);
  pg.curve(bottom, bx, by, xs, lag, kResponse, false, 180.0);
  pg.notes(p.notes);
}

void draw_two_curves(Canvas& c, const PlotJob& job, const PlotPage& p, const std::string& title,
                     const std::string& stats, const std::vector<double>& xs, const std::vector<double>& in,
                     const std::vector<double>& out, const std::string& xtitle, const std::string& ytitle,
                     const std::string& in_label, const std::string& out_label, double w, double h) {
  Page pg(c, job, w, h);
  pg.header(heading(title.c_str(), job, p.u), stats);
  const Rect a = pg.full_area();
  auto [ax, ay] = pg.panel(a, p.x, p.y, xtitle, ytitle, true);
  pg.curve(a, ax, ay, xs, in, kInput, true);
  pg.curve(a, ax, ay, xs, out, kResponse, false);
  pg.legend(a, ax, ay, {{in_label, kInput, true}, {out_label, kResponse, false}}, {{&xs, &in}, {&xs, &out}});
  pg.notes(p.notes);
}

}  // namespace

Box plot_area_in(double size_in) {
  const double f = size_in / 11.0;
  return {1.45 * f, 1.55 * f, page_width_in(size_in) - 2.05 * f, size_in - 2.65 * f};
}

int render_response(const solve::ResponseResult& result, const PlotJob& job, PlotSink& sink) {
  const double h = job.size_in > 0 ? job.size_in : 11.0;
  const double w = page_width_in(h);
  const std::string kind = kind_name(job.kind);
  int drawn = 0;
  for (const PlotPage& p : plan_plots(result, job)) {
    const auto j = static_cast<std::size_t>(p.look_index);
    const int u0 = p.u - 1;
    switch (p.type) {
      case PlotType::frequency: {
        const auto* fc = find_curve(result.frequency, j, u0);
        sink.page(p.stem, w, h, [&](Canvas& c) { draw_frequency(c, job, p, *fc, w, h); });
        break;
      }
      case PlotType::psd: {
        const auto* pc = find_curve(result.psd, j, u0);
        const std::string stats = "RMS RESPONSE " + sci(pc->rms) + ",  MEDIAN FREQUENCY " + sci(pc->median_hz) +
                                  " Hz;   RMS INPUT " + sci(pc->input_rms) + ",  MEDIAN FREQUENCY " +
                                  sci(pc->input_median_hz) + " Hz";
        const auto xs = values_of(pc->freq_hz), in = values_of(pc->input), out = values_of(pc->response);
        sink.page(p.stem, w, h, [&](Canvas& c) {
          draw_two_curves(c, job, p, "POWER SPECTRAL DENSITY", stats, xs, in, out, "FREQUENCY (Hz)",
                          "PSD (per Hz)", "INPUT PSD", kind + " RESPONSE PSD", w, h);
        });
        break;
      }
      case PlotType::sine: {
        const auto* sc = find_curve(result.sine, j, u0);
        const auto xs = values_of(sc->freq_hz), in = values_of(sc->input), out = values_of(sc->response);
        sink.page(p.stem, w, h, [&](Canvas& c) {
          draw_two_curves(c, job, p, "SINUSOIDAL INPUT", "", xs, in, out, "FREQUENCY (Hz)", "MAGNITUDE",
                          "INPUT MAGNITUDE", kind + " RESPONSE MAGNITUDE", w, h);
        });
        break;
      }
      case PlotType::periodic: {
        const auto* pc = find_curve(result.periodic, j, u0);
        const auto xs = values_of(pc->time), out = values_of(pc->value);
        std::vector<double> in;
        if (result.input_wave) in = values_of(result.input_wave->value);
        const std::string stats = "RESPONSE  MAX " + sci(pc->max) + " AT " + sci(pc->t_max) + " s,  MIN " +
                                  sci(pc->min) + " AT " + sci(pc->t_min) + " s,  RMS " + sci(pc->rms);
        // The input wave is sampled at its own times (normally the same T/100 grid).
        const auto in_xs = result.input_wave ? values_of(result.input_wave->time) : std::vector<double>{};
        sink.page(p.stem, w, h, [&](Canvas& c) {
          Page pg(c, job, w, h);
          pg.header(heading("PERIODIC RESPONSE OVER ONE PERIOD", job, p.u), stats);
          const Rect full = pg.full_area();
          if (in.empty()) {
            auto [ax, ay] = pg.panel(full, p.x, p.y, "TIME (s)", kind + " RESPONSE", true);
            pg.curve(full, ax, ay, xs, out, kResponse, false);
          } else {
            // Response above (PERDSC), input below, each on its own vertical scale.
            const double gap = 0.35 * pg.f();
            const Rect top{full.x, full.y, full.w, 0.6 * (full.h - gap)};
            const Rect bottom{full.x, top.y + top.h + gap, full.w, full.h - top.h - gap};
            auto [ax, ay] = pg.panel(top, p.x, p.y, "", kind + " RESPONSE", false);
            pg.curve(top, ax, ay, xs, out, kResponse, false);
            auto [bx, by] = pg.panel(bottom, p.x, p.input, "TIME (s)", "INPUT WAVEFORM", true);
            pg.curve(bottom, bx, by, in_xs, in, kInput, true);
          }
          pg.notes(p.notes);
        });
        break;
      }
    }
    ++drawn;
  }
  return drawn;
}

}  // namespace dynalist::plot
