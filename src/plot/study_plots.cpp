// The pages of a parameter study (study_plots.hpp).
#include "dynalist/plot/study_plots.hpp"

#include <algorithm>
#include <cmath>

#include "canvas.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/plot/root_locus.hpp"
#include "frame.hpp"

namespace dynalist::plot {
namespace {

std::size_t count(const StudyPlotJob& job, std::size_t axis) {
  return axis < job.axis_values.size() ? job.axis_values[axis].size() : 1;
}

// The critical speed at (i0, i1), the later axes at their first value.
double at(const StudyPlotJob& job, std::size_t i0, std::size_t i1) {
  std::size_t stride = 1;
  for (std::size_t k = 2; k < job.axis_values.size(); ++k) stride *= job.axis_values[k].size();
  const std::size_t index = (i0 * count(job, 1) + i1) * stride;
  return index < job.critical_speed.size() ? job.critical_speed[index] : std::nan("");
}

void heading(Canvas& c, double W, double H, double fs, const std::string& title, const std::string& what) {
  c.fill_background(W, H, {1, 1, 1});
  c.pen({0, 0, 0}, 0.01);  // text takes the current source
  c.text(W / 2, 0.5, title, fs * 1.3, 0.5, 1, true);
  c.text(W / 2, 0.85, what, fs, 0.5, 1);
}

AxisRange range_of(std::vector<double> v) {
  std::erase_if(v, [](double x) { return !std::isfinite(x); });
  if (v.empty()) v = {0.0, 1.0};
  return auto_linear_range(v);
}

void fill(Canvas& c, double x, double y, double w, double h, Colour col) {
  cairo_set_source_rgb(c.cr(), col.r, col.g, col.b);
  cairo_rectangle(c.cr(), x, y, w, h);
  cairo_fill(c.cr());
}

}  // namespace

int render_study_plots(const StudyPlotJob& job, PlotSink& sink) {
  if (job.axis_values.empty()) return 0;
  const double H = job.size_in, W = page_width_in(H), fs = 0.018 * H;
  const std::vector<double>& x = job.axis_values[0];
  const std::size_t curves = count(job, 1);
  std::vector<double> shown;
  for (std::size_t i1 = 0; i1 < curves; ++i1)
    for (std::size_t i0 = 0; i0 < x.size(); ++i0) shown.push_back(at(job, i0, i1));
  const AxisRange yr = range_of(shown);

  sink.page("study_critical_speed", W, H, [&](Canvas& c) {
    heading(c, W, H, fs, job.title, "CRITICAL SPEED AGAINST " + job.axis_names[0]);
    Frame f{1.3, 1.3, W - (curves > 1 ? 4.2 : 2.3), H - 2.5, range_of(x), yr};
    draw_axes(c, f, job.axis_names[0], "critical speed", fs);
    for (std::size_t i1 = 0; i1 < curves; ++i1) {
      const Colour col = curves > 1 ? velocity_colour(static_cast<double>(i1), 0, static_cast<double>(curves - 1))
                                    : Colour{0, 0, 0.7};
      c.save();
      c.clip_to(f.x, f.y, f.w, f.h);
      cairo_set_source_rgb(c.cr(), 0.85 * col.r, 0.85 * col.g, 0.85 * col.b);
      cairo_set_line_width(c.cr(), 0.02);
      cairo_set_dash(c.cr(), nullptr, 0, 0);
      bool open = false;
      for (std::size_t i0 = 0; i0 < x.size(); ++i0) {
        const double v = at(job, i0, i1);
        if (!std::isfinite(v)) {
          open = false;
          continue;
        }
        if (open) cairo_line_to(c.cr(), f.px(x[i0]), f.py(v));
        else cairo_move_to(c.cr(), f.px(x[i0]), f.py(v));
        open = true;
      }
      cairo_stroke(c.cr());
      for (std::size_t i0 = 0; i0 < x.size(); ++i0) {
        const double v = at(job, i0, i1);
        if (!std::isfinite(v)) continue;
        cairo_new_sub_path(c.cr());
        cairo_arc(c.cr(), f.px(x[i0]), f.py(v), 0.035, 0, 2 * std::numbers::pi);
        cairo_fill(c.cr());
      }
      c.restore();
      if (curves > 1) {
        const double ly = f.y + 0.3 + 0.3 * static_cast<double>(i1);
        fill(c, f.x + f.w + 0.25, ly - 0.04, 0.35, 0.08, col);
        c.pen({0, 0, 0}, 0.01);
        c.text(f.x + f.w + 0.7, ly, format_double("%.6g", job.axis_values[1][i1]), fs, 0, 0.5);
      }
    }
    if (curves > 1) c.text(f.x + f.w + 0.25, f.y + 0.05, job.axis_names[1], fs, 0, 1);
  });
  if (job.axis_values.size() < 2) return 1;

  sink.page("study_critical_speed_map", W, H, [&](Canvas& c) {
    heading(c, W, H, fs, job.title, "CRITICAL SPEED OVER " + job.axis_names[0] + " AND " + job.axis_names[1]);
    const std::vector<double>& y = job.axis_values[1];
    Frame f{1.3, 1.3, W - 3.2, H - 2.5, range_of(x), range_of(y)};
    // Filled bands between the level ticks of the bilinear interpolant of each grid cell.
    std::vector<Tick> levels = linear_ticks(yr.lo, yr.hi, 10);
    const double lo = levels.empty() ? yr.lo : levels.front().value;
    const double hi = levels.empty() ? yr.hi : levels.back().value;
    const double step = levels.size() > 1 ? levels[1].value - levels[0].value : (hi - lo);
    auto band_colour = [&](double v) {
      const double b = step > 0 ? std::floor((v - lo) / step) : 0.0;
      return velocity_colour(lo + (b + 0.5) * step, lo, hi);
    };
    c.save();
    c.clip_to(f.x, f.y, f.w, f.h);
    const int sub = 24;  // samples per grid cell each way
    for (std::size_t i = 0; i + 1 < x.size(); ++i)
      for (std::size_t j = 0; j + 1 < y.size(); ++j) {
        const double z00 = at(job, i, j), z10 = at(job, i + 1, j), z01 = at(job, i, j + 1), z11 = at(job, i + 1, j + 1);
        if (!std::isfinite(z00 + z10 + z01 + z11)) continue;
        for (int a = 0; a < sub; ++a)
          for (int b = 0; b < sub; ++b) {
            const double s = (a + 0.5) / sub, t = (b + 0.5) / sub;
            const double z = (1 - s) * (1 - t) * z00 + s * (1 - t) * z10 + (1 - s) * t * z01 + s * t * z11;
            const double xa = x[i] + (x[i + 1] - x[i]) * a / sub, xb = x[i] + (x[i + 1] - x[i]) * (a + 1) / sub;
            const double ya = y[j] + (y[j + 1] - y[j]) * b / sub, yb = y[j] + (y[j + 1] - y[j]) * (b + 1) / sub;
            const double X0 = f.px(xa), X1 = f.px(xb), Y0 = f.py(yb), Y1 = f.py(ya);
            fill(c, std::min(X0, X1), std::min(Y0, Y1), std::abs(X1 - X0) + 2e-3, std::abs(Y1 - Y0) + 2e-3, band_colour(z));
          }
      }
    for (std::size_t i = 0; i < x.size(); ++i)  // the grid points solved
      for (std::size_t j = 0; j < y.size(); ++j) {
        const bool has = std::isfinite(at(job, i, j));
        cairo_set_source_rgb(c.cr(), 0, 0, 0);
        cairo_new_sub_path(c.cr());
        cairo_arc(c.cr(), f.px(x[i]), f.py(y[j]), has ? 0.025 : 0.05, 0, 2 * std::numbers::pi);
        if (has) cairo_fill(c.cr());
        else cairo_stroke(c.cr());
      }
    c.restore();
    draw_axes(c, f, job.axis_names[0], job.axis_names[1], fs);
    // Colour bar of the bands.
    const double bx = W - 1.5, by = f.y + 0.3, bw = 0.25, bh = f.h - 0.6;
    const int bands = step > 0 ? std::max(1, static_cast<int>(std::lround((hi - lo) / step))) : 1;
    for (int k = 0; k < bands; ++k)
      fill(c, bx, by + bh - bh * (k + 1) / bands, bw, bh / bands + 1e-3, band_colour(lo + (k + 0.5) * step));
    c.pen({0, 0, 0}, 0.01);
    c.rect(bx, by, bw, bh);
    for (const Tick& t : levels) {
      const double Y = by + bh - (t.value - lo) / (hi - lo) * bh;
      c.line(bx + bw, Y, bx + bw + 0.06, Y);
      c.text(bx + bw + 0.1, Y, t.label, fs, 0, 0.5);
    }
    c.text(bx + bw / 2, by - 0.12, "critical speed", fs, 0.5, 0);
  });
  return 2;
}

}  // namespace dynalist::plot
