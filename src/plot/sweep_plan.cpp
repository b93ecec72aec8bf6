// What the speed-sweep pages show (root_locus.hpp): the highlighted modes and every axis range.
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>

#include "dynalist/core/format.hpp"
#include "dynalist/plot/root_locus.hpp"

namespace dynalist::plot {
namespace {

// Distinct on white and from one another; the first is the critical mode's.
constexpr std::array<Colour, kHighlightedModes> kPalette{{{0.84, 0.10, 0.11},
                                                          {0.12, 0.40, 0.75},
                                                          {0.10, 0.60, 0.20},
                                                          {0.95, 0.55, 0.05},
                                                          {0.55, 0.30, 0.70}}};

using Track = std::vector<const LocusPoint*>;  // one mode's points in sweep order

// b is the complex conjugate of a at every speed (its damping and frequency curves are a's).
bool conjugates(const Track& a, const Track& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::complex<double> la(a[k]->re, a[k]->im), lb(b[k]->re, -b[k]->im);
    if (std::abs(la - lb) > 1e-9 * std::max(std::abs(la), 1e-300)) return false;
  }
  return true;
}

std::string g3(double v) { return format_double("%.3g", v); }

}  // namespace

std::vector<std::string> SweepPlotPlan::legend() const {
  std::vector<std::string> out;
  for (const SweepCurve& c : curves)
    if (c.highlighted) out.push_back(c.label);
  return out;
}

SweepPlotPlan plan_sweep_plots(const LocusJob& job) {
  std::map<int, Track> tracks;
  for (const LocusPoint& p : job.points) tracks[p.mode].push_back(&p);

  // The candidates in order: the critical mode, then by increasing minimum damping ratio.
  std::vector<SweepCurve> all;
  for (const auto& [mode, pts] : tracks) {
    SweepCurve c;
    c.mode = mode;
    c.min_damping = pts.front()->damping_ratio;
    for (const LocusPoint* p : pts) c.min_damping = std::min(c.min_damping, p->damping_ratio);
    all.push_back(c);
  }
  const auto critical_first = [&](const SweepCurve& a, const SweepCurve& b) {
    const bool ca = job.critical_mode && a.mode == *job.critical_mode, cb = job.critical_mode && b.mode == *job.critical_mode;
    if (ca != cb) return ca;
    return a.min_damping < b.min_damping;
  };
  std::stable_sort(all.begin(), all.end(), critical_first);
  std::vector<SweepCurve> chosen, muted;
  for (SweepCurve& c : all) {
    const bool twin = std::any_of(chosen.begin(), chosen.end(),
                                  [&](const SweepCurve& h) { return conjugates(tracks[h.mode], tracks[c.mode]); });
    if (chosen.size() < kHighlightedModes && !twin) {
      c.highlighted = true;
      c.colour = kPalette[chosen.size()];
      const bool critical = job.critical_mode && c.mode == *job.critical_mode;
      c.label = "mode " + std::to_string(c.mode + 1) +
                (critical ? (job.critical_velocity ? " (critical)" : " (unstable)") : "") + ", min damping " +
                g3(c.min_damping);
      chosen.push_back(c);
    } else {
      muted.push_back(c);
    }
  }
  std::sort(muted.begin(), muted.end(), [](const SweepCurve& a, const SweepCurve& b) { return a.mode < b.mode; });

  SweepPlotPlan plan;
  plan.curves = muted;
  plan.curves.insert(plan.curves.end(), chosen.begin(), chosen.end());
  if (job.critical_velocity) plan.critical_label = "critical speed " + format_double("%.6g", *job.critical_velocity) + " " + job.velocity_unit;

  std::vector<double> vel, re_all{0.0}, im_all, freq{0.0}, re_zoom{0.0}, im_zoom, zeta_zoom{0.0};
  for (const LocusPoint& p : job.points) {
    vel.push_back(p.velocity);
    re_all.push_back(p.re);
    im_all.push_back(p.im);
    freq.push_back(std::abs(p.im) / (2 * std::numbers::pi));
  }
  for (const SweepCurve& c : chosen)
    for (const LocusPoint* p : tracks[c.mode]) {
      re_zoom.push_back(p->re);
      im_zoom.push_back(std::abs(p->im));
      zeta_zoom.push_back(p->damping_ratio);
    }
  if (job.critical_point) {
    re_zoom.push_back(job.critical_point->re);
    im_zoom.push_back(std::abs(job.critical_point->im));
  }
  AxisRange v{0, 1, false};
  if (!vel.empty()) {  // the sweep's own range, exactly
    v.lo = *std::min_element(vel.begin(), vel.end());
    v.hi = *std::max_element(vel.begin(), vel.end());
    if (!(v.hi > v.lo)) v.hi = v.lo + 1;
  }
  const std::string velocity = "velocity (" + job.velocity_unit + ")";
  plan.pages.push_back({"sweep_root_locus",
                        "ROOT LOCUS ZOOMED ON THE LEAST-DAMPED MODES (UPPER HALF-PLANE)", job.method,
                        {{auto_linear_range(re_zoom), auto_linear_range(im_zoom), "real part (1/s)", "|imaginary part| (rad/s)"}}});
  plan.pages.push_back({"sweep_root_locus_full",
                        "ROOT LOCUS OF THE SYSTEM MODES OVER THE SPEED SWEEP (FULL EXTENT)", job.method,
                        {{auto_linear_range(re_all), auto_linear_range(im_all), "real part (1/s)", "imaginary part (rad/s)"}}});
  plan.pages.push_back({"sweep_damping",
                        "DAMPING RATIO AND FREQUENCY (CAMPBELL DIAGRAM) OF EACH TRACKED MODE VS SPEED", job.method,
                        {{v, auto_linear_range(zeta_zoom), velocity, "damping ratio"}, {v, auto_linear_range(freq), velocity, "frequency (Hz)"}}});
  return plan;
}

}  // namespace dynalist::plot
