// Axis ranges and ticks: log decades with 2..9 minors, linear 1/2/5 x 10^k steps.
#include "dynalist/plot/axes.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace dynalist::plot {
namespace {

constexpr double kEps = 1e-9;  // slack for log10 of exact decades and tick-on-bound tests

// Fixed-point text, C locale, never "-0".
std::string fixed_text(double v, int decimals) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s(buf, res.ptr);
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);
  return s;
}

std::string decade_label(int k) { return "10^" + std::to_string(k); }

int decimals_for(double step) {
  return std::max(0, -static_cast<int>(std::floor(std::log10(step) + kEps)));
}

std::vector<Tick> ticks_with_step(double lo, double hi, double step) {
  std::vector<Tick> out;
  if (!(step > 0) || !(hi >= lo)) return out;
  const double span = std::max(std::abs(lo), std::abs(hi));
  // Very large or very small numbers get a common power of ten on every label.
  const bool sci = span >= 1e5 || (span > 0 && span < 1e-3);
  const int e = sci ? static_cast<int>(std::floor(std::log10(span) + kEps)) : 0;
  const double scale = std::pow(10.0, e);
  const int decimals = decimals_for(step / scale);
  const auto first = static_cast<long long>(std::ceil(lo / step - kEps));
  const auto last = static_cast<long long>(std::floor(hi / step + kEps));
  for (long long i = first; i <= last; ++i) {
    const double v = static_cast<double>(i) * step;
    std::string label;
    if (i == 0) label = "0";
    else if (sci) label = fixed_text(v / scale, decimals) + "×10^" + std::to_string(e);
    else label = fixed_text(v, decimals);
    out.push_back({i == 0 ? 0.0 : v, true, label});
  }
  return out;
}

}  // namespace

std::vector<Tick> log_ticks(double lo, double hi) {
  std::vector<Tick> out;
  if (!(lo > 0) || !(hi >= lo) || !std::isfinite(hi)) return out;
  const int kmin = static_cast<int>(std::floor(std::log10(lo) + kEps));
  const int kmax = static_cast<int>(std::floor(std::log10(hi) + kEps));
  int majors = 0;
  for (int k = kmin; k <= kmax; ++k) {
    const double decade = std::pow(10.0, k);
    for (int m = 1; m <= 9; ++m) {
      const double v = m * decade;
      if (v < lo * (1 - kEps) || v > hi * (1 + kEps)) continue;
      out.push_back({v, m == 1, m == 1 ? decade_label(k) : std::string()});
      if (m == 1) ++majors;
    }
  }
  if (majors <= 2) {
    // One decade or less to read the axis by: label the minor ticks too.
    for (auto& t : out) {
      if (t.major) continue;
      const int k = static_cast<int>(std::floor(std::log10(t.value) + kEps));
      const int m = static_cast<int>(std::lround(t.value / std::pow(10.0, k)));
      t.label = (k >= -3 && k <= 4) ? fixed_text(t.value, std::max(0, -k))
                                    : std::to_string(m) + "×10^" + std::to_string(k);
    }
  }
  return out;
}

double nice_step(double lo, double hi, int target) {
  const double range = hi - lo;
  if (!(range > 0) || !std::isfinite(range)) return 1.0;
  const double raw = range / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nice = f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10;
  return nice * mag;
}

std::vector<Tick> linear_ticks(double lo, double hi, int target) {
  return ticks_with_step(lo, hi, nice_step(lo, hi, target));
}

AxisRange auto_log_range(const std::vector<double>& values, double headroom_decades) {
  double vmin = std::numeric_limits<double>::infinity(), vmax = 0;
  for (double v : values) {
    if (v > 0 && std::isfinite(v)) { vmin = std::min(vmin, v); vmax = std::max(vmax, v); }
  }
  if (!(vmax > 0)) return {1.0, 10.0, true};
  int kmax = static_cast<int>(std::ceil(std::log10(vmax) - kEps));
  int kmin = static_cast<int>(std::floor(std::log10(vmin) + kEps));
  // A curve lying on the frame is hard to see: give it the next decade.
  if (kmax - std::log10(vmax) < headroom_decades) ++kmax;
  if (std::log10(vmin) - kmin < headroom_decades) --kmin;
  kmin = std::max(kmin, kmax - kMaxDecades);
  if (kmin >= kmax) kmin = kmax - 1;
  return {std::pow(10.0, kmin), std::pow(10.0, kmax), true};
}

AxisRange auto_linear_range(const std::vector<double>& values, int target) {
  double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
  for (double v : values) {
    if (std::isfinite(v)) { vmin = std::min(vmin, v); vmax = std::max(vmax, v); }
  }
  if (!(vmax >= vmin)) return {0.0, 1.0, false};
  if (vmax == vmin) {
    const double d = vmin == 0 ? 1.0 : 0.1 * std::abs(vmin);
    vmin -= d;
    vmax += d;
  }
  // 2% headroom so an extreme does not lie on the frame.
  const double pad = 0.02 * (vmax - vmin);
  vmin -= pad;
  vmax += pad;
  const double step = nice_step(vmin, vmax, target);
  return {std::floor(vmin / step + kEps) * step, std::ceil(vmax / step - kEps) * step, false};
}

AxisRange phase_range(const std::vector<double>& degrees) {
  AxisRange r{0, 0, false};
  bool any = false;
  double vmin = 0, vmax = 0;
  for (double v : degrees) {
    if (!std::isfinite(v)) continue;
    vmin = any ? std::min(vmin, v) : v;
    vmax = any ? std::max(vmax, v) : v;
    any = true;
  }
  if (!any) return {-180, 180, false};
  r.lo = std::floor(vmin / 90 + kEps) * 90;
  r.hi = std::ceil(vmax / 90 - kEps) * 90;
  if (r.hi <= r.lo) { r.lo -= 90; r.hi += 90; }
  return r;
}

std::vector<Tick> phase_ticks(double lo, double hi) {
  return ticks_with_step(lo, hi, hi - lo <= 180 + kEps ? 45.0 : 90.0);
}

}  // namespace dynalist::plot
