// Which pages a Segment 4 case gets, and the axis ranges of each (fixed scales or automatic).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "dynalist/plot/plots.hpp"
#include "plot_data.hpp"

namespace dynalist::plot {
namespace {

std::string stem_for(const PlotJob& job, int u, const char* what) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "case%02d_u%03d_%s", job.case_number, u, what);
  return buf;
}

Scale scale_at(const std::vector<Scale>& scales, std::size_t j) {
  return j < scales.size() ? scales[j] : Scale{};
}

// Frequency axis (log): whole decades around the positive frequencies.
AxisRange frequency_axis(PlotPage& page, const Vec& f) {
  const auto v = values_of(f);
  if (std::none_of(v.begin(), v.end(), [](double x) { return x > 0 && std::isfinite(x); }))
    page.notes.push_back("no positive frequency to plot on the logarithmic axis");
  return auto_log_range(v);
}

bool exceeds(const std::vector<double>& values, const AxisRange& r) {
  for (double v : values) {
    if (!std::isfinite(v) || (r.log && v <= 0)) continue;
    if (v < r.lo || v > r.hi) return true;
  }
  return false;
}

// y range of a log plot: the fixed scale when both bounds are usable, else automatic.
// A note about the scale variable `name`. Appended in place: GCC 12 reports a false array-bounds
// warning on std::string(name) + "..." once this is inlined.
void note_scale(PlotPage& page, const char* name, const char* text) {
  std::string note = name;
  note += text;
  page.notes.push_back(std::move(note));
}

void log_y(PlotPage& page, const std::vector<double>& values, const Scale& s, const char* name) {
  page.y = auto_log_range(values, kHeadroomDecades);
  if (std::none_of(values.begin(), values.end(), [](double v) { return v > 0 && std::isfinite(v); }))
    page.notes.push_back("no positive value to plot on the logarithmic scale");
  if (!s.fixed()) {
    if (exceeds(values, page.y))
      page.notes.push_back("automatic scale limited to " + std::to_string(kMaxDecades) +
                           " decades below the peak: smaller values clipped");
    return;
  }
  if (s.lo > 0 && s.hi > 0 && s.lo != s.hi) {
    page.y = {std::min(s.lo, s.hi), std::max(s.lo, s.hi), true};
    page.y_fixed = true;
    if (exceeds(values, page.y)) note_scale(page, name, " fixed scale: curve clipped");
  } else {
    note_scale(page, name, " ignored (a log scale needs two positive bounds)");
  }
}

void linear_y(PlotPage& page, const std::vector<double>& values, const Scale& s, const char* name) {
  page.y = auto_linear_range(values);
  if (!s.fixed_linear()) return;
  if (s.lo != s.hi) {
    page.y = {std::min(s.lo, s.hi), std::max(s.lo, s.hi), false};
    page.y_fixed = true;
    if (exceeds(values, page.y)) note_scale(page, name, " fixed scale: curve clipped");
  } else {
    note_scale(page, name, " ignored (equal bounds)");
  }
}

}  // namespace

std::vector<double> values_of(const Vec& v) { return {v.data(), v.data() + v.size()}; }

std::vector<double> amplitudes(const CVec& h) {
  std::vector<double> out(static_cast<std::size_t>(h.size()));
  for (Eigen::Index i = 0; i < h.size(); ++i) out[static_cast<std::size_t>(i)] = std::abs(h[i]);
  return out;
}

std::vector<double> phase_lags_deg(const CVec& h) {
  std::vector<double> out(static_cast<std::size_t>(h.size()));
  for (Eigen::Index i = 0; i < h.size(); ++i) {
    double lag = -std::arg(h[i]) * 180.0 / std::numbers::pi;
    if (lag <= -180.0) lag += 360.0;  // (-180, 180], as printed
    out[static_cast<std::size_t>(i)] = lag;
  }
  return out;
}

std::vector<PlotPage> plan_plots(const solve::ResponseResult& result, const PlotJob& job) {
  std::vector<PlotPage> pages;
  for (std::size_t j = 0; j < job.look.size(); ++j) {
    if (j >= job.nplot.size() || job.nplot[j] != 1) continue;
    const int u = job.look[j];
    PlotPage base;
    base.look_index = static_cast<int>(j);
    base.u = u;

    if (const auto* c = find_curve(result.frequency, j, u - 1)) {
      PlotPage p = base;
      p.type = PlotType::frequency;
      p.stem = stem_for(job, u, "freq");
      p.x = frequency_axis(p, c->freq_hz);
      log_y(p, amplitudes(c->response), scale_at(job.freqsc, j), "FREQSC");
      p.phase = phase_range(phase_lags_deg(c->response));
      pages.push_back(std::move(p));
    }
    if (const auto* c = find_curve(result.psd, j, u - 1)) {
      PlotPage p = base;
      p.type = PlotType::psd;
      p.stem = stem_for(job, u, "psd");
      p.x = frequency_axis(p, c->freq_hz);
      std::vector<double> ys = values_of(c->input);
      const auto r = values_of(c->response);
      ys.insert(ys.end(), r.begin(), r.end());
      log_y(p, ys, scale_at(job.psdsc, j), "PSDSC");
      pages.push_back(std::move(p));
    }
    if (const auto* c = find_curve(result.sine, j, u - 1)) {
      PlotPage p = base;
      p.type = PlotType::sine;
      p.stem = stem_for(job, u, "sine");
      p.x = frequency_axis(p, c->freq_hz);
      std::vector<double> ys = values_of(c->input);
      const auto r = values_of(c->response);
      ys.insert(ys.end(), r.begin(), r.end());
      log_y(p, ys, scale_at(job.sinesc, j), "SINESC");
      pages.push_back(std::move(p));
    }
    if (const auto* c = find_curve(result.periodic, j, u - 1)) {
      PlotPage p = base;
      p.type = PlotType::periodic;
      p.stem = stem_for(job, u, "periodic");
      const double t0 = c->time.size() ? c->time.minCoeff() : 0.0;
      const double t1 = c->time.size() ? c->time.maxCoeff() : 1.0;
      p.x = {t0, t1 > t0 ? t1 : t0 + 1.0, false};  // exactly one period
      // Response and input have their own panels: a force and a displacement share no scale.
      linear_y(p, values_of(c->value), scale_at(job.perdsc, j), "PERDSC");
      if (result.input_wave) p.input = auto_linear_range(values_of(result.input_wave->value));
      pages.push_back(std::move(p));
    }
  }
  return pages;
}

}  // namespace dynalist::plot
