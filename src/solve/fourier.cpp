// Periodic input: exact Fourier coefficients of a piecewise-linear waveform, series sampling,
// and the response series through a harmonic transfer function (manual Section 3.3, NFOUR).
#include <cmath>
#include <numbers>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::solve {

FourierSeries fourier_of_waveform(const Vec& time, const Vec& wave, double period, int nfour) {
  FourierSeries s;
  s.a = Vec::Zero(nfour);
  s.b = Vec::Zero(nfour);
  if (time.size() != wave.size() || time.size() < 2 || !(period > 0))
    throw NumericalError("periodic input", "waveform needs at least two (TIME, WAVE) points and PERIOD > 0");
  const double w0 = 2 * std::numbers::pi / period;
  for (Eigen::Index i = 0; i + 1 < time.size(); ++i) {
    const double t0 = time(i), t1 = time(i + 1), g0 = wave(i), g1 = wave(i + 1);
    const double dt = t1 - t0;
    if (dt <= 0) continue;  // a jump contributes nothing to the integrals
    const double slope = (g1 - g0) / dt;
    s.a0_over_2 += 0.5 * (g0 + g1) * dt / period;
    for (int n = 1; n <= nfour; ++n) {
      const double k = n * w0;
      // Integrals of (g0 + slope (t - t0)) cos(kt) and sin(kt), by parts, evaluated exactly.
      const double ic = (g1 * std::sin(k * t1) - g0 * std::sin(k * t0)) / k +
                        slope * (std::cos(k * t1) - std::cos(k * t0)) / (k * k);
      const double is = -(g1 * std::cos(k * t1) - g0 * std::cos(k * t0)) / k +
                        slope * (std::sin(k * t1) - std::sin(k * t0)) / (k * k);
      s.a(n - 1) += 2 * ic / period;
      s.b(n - 1) += 2 * is / period;
    }
  }
  return s;
}

double evaluate_series(const FourierSeries& series, double period, double t) {
  const double w0 = 2 * std::numbers::pi / period;
  double g = series.a0_over_2;
  for (Eigen::Index n = 1; n <= series.a.size(); ++n) {
    const double th = static_cast<double>(n) * w0 * t;
    g += series.a(n - 1) * std::cos(th) + series.b(n - 1) * std::sin(th);
  }
  return g;
}

PeriodicCurve sample_series(const FourierSeries& series, double period, int u) {
  PeriodicCurve c;
  c.u = u;
  c.series = series;
  constexpr int kSteps = 100;
  c.time.resize(kSteps + 1);
  c.value.resize(kSteps + 1);
  for (int j = 0; j <= kSteps; ++j) {
    c.time(j) = period * j / kSteps;
    c.value(j) = evaluate_series(series, period, c.time(j));
  }
  Eigen::Index imax = 0, imin = 0;
  for (Eigen::Index j = 1; j <= kSteps; ++j) {  // first occurrence wins
    if (c.value(j) > c.value(imax)) imax = j;
    if (c.value(j) < c.value(imin)) imin = j;
  }
  c.max = c.value(imax);
  c.t_max = c.time(imax);
  c.min = c.value(imin);
  c.t_min = c.time(imin);
  c.rms = std::sqrt(0.5 * (series.a.squaredNorm() + series.b.squaredNorm()));
  return c;
}

FourierSeries respond(const FourierSeries& input, const CVec& transfer) {
  const Eigen::Index n = input.a.size();
  if (transfer.size() != n + 1) throw NumericalError("periodic input", "transfer function has the wrong length");
  FourierSeries out;
  out.a0_over_2 = (transfer(0) * input.a0_over_2).real();
  out.a.resize(n);
  out.b.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    // a cos + b sin = Re((a - i b) e^{i n w0 t}); the response is Re(H (a - i b) e^{i n w0 t}).
    const cplx c = transfer(k + 1) * cplx(input.a(k), -input.b(k));
    out.a(k) = c.real();
    out.b(k) = -c.imag();
  }
  return out;
}

}  // namespace dynalist::solve
