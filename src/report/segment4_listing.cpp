// Segment 4 listing (Appendix C layout, manual lines ~2280-2420).
#include "dynalist/report/segment4_listing.hpp"

#include <cmath>
#include <numbers>

#include "dynalist/report/comgen_listing.hpp"
#include "dynalist/report/fortran_format.hpp"

namespace dynalist::report {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a);
}

// Fd.d as the printout shows it: no leading zero below 1 (".20000"), widened when it does not fit.
std::string f_number(double v, int d) { return fmt_f_fraction(v, d); }

std::string coordinate_list(const std::vector<int>& zero_based) {
  std::string s;
  for (int u : zero_based) s += fmt_i(u + 1, 5);
  return s;
}

// Rows of `groups` (frequency, a, b) triples read across: consecutive entries left to right.
template <typename Cell>
void across(Listing& out, Eigen::Index n, int per_line, const std::string& header, Cell cell) {
  std::string h;
  for (int g = 0; g < per_line && g < n; ++g) h += header;
  out.line(h);
  std::string row;
  for (Eigen::Index k = 0; k < n; ++k) {
    row += cell(k);
    if ((k + 1) % per_line == 0 || k + 1 == n) {
      out.line(row);
      row.clear();
    }
  }
}

void print_forces(Listing& out, const Segment4Listing& w) {
  const solve::ForceDistribution& f = w.request->forces;
  out.line(" THE NUMBER OF PHYSICAL COORDINATES HAVING APPLIED FORCES = " + std::to_string(f.u.size()));
  if (w.wheelsets && !w.wheelsets->empty()) {
    out.blank();
    out.line(" FORCES FOR LATERAL WHEELSETS AND PHASE LAGS ARE BEING GENERATED");
    out.blank();
    out.line(" COORDINATE" + pad_left("GAUGE", 15) + pad_left("RADIUS", 15) + pad_left("CONE ANGLE", 15) +
             pad_left("CREEP", 15) + pad_left("VELOCITY", 15) + pad_left("LAG DISTANCE", 15));
    for (const deck::WheelsetForceCard& c : *w.wheelsets)
      out.line(fmt_i(c.u, 11) + comgen_number(c.gauge, 15) + comgen_number(c.radius, 15) +
               comgen_number(c.cone_angle, 15) + comgen_number(c.creep, 15) + comgen_number(c.velocity, 15) +
               comgen_number(c.distance, 15));
  }
  out.blank();
  out.line(" COORDINATE  ZERO-ORDER FORCE  FIRST-ORDER FORCE  SECOND-ORDER FORCE  ZERO-ORDER PHASE  FIRST-ORDER PHASE");
  auto v = [](const Vec& x, std::size_t j) { return x.size() > static_cast<Eigen::Index>(j) ? x(static_cast<Eigen::Index>(j)) : 0.0; };
  for (std::size_t j = 0; j < f.u.size(); ++j)
    out.line(fmt_i(f.u[j] + 1, 11) + pad_left(s4_number(v(f.forc0, j), 10, 3), 18) +
             pad_left(s4_number(v(f.forc1, j), 10, 3), 19) + pad_left(s4_number(v(f.forc2, j), 10, 3), 20) +
             pad_left(s4_number(v(f.phas0, j), 10, 3), 18) + pad_left(s4_number(v(f.phas1, j), 10, 3), 19));
}

void print_frequency(Listing& out, const Segment4Listing& w) {
  const solve::ResponseRequest& rq = *w.request;
  const solve::ResponseResult& r = *w.result;
  out.blank();
  out.line(" THE FREQUENCY RANGES FROM " + trim(fmt_1pe(rq.omin, 10, 3)) + " HERTZ TO " + trim(fmt_1pe(rq.omax, 10, 3)) +
           " HERTZ CUT INTO " + std::to_string(rq.nfreq) + " DIVISIONS.");
  out.blank();
  out.line(" THE COORDINATES BEING OBSERVED ARE");
  out.line(coordinate_list(rq.look));
  const std::string word = response_kind_word(rq.kind);
  for (const solve::FrequencyCurve& c : r.frequency) {
    out.blank();
    out.line(" " + word + " FREQUENCY RESPONSE AT COORDINATE " + std::to_string(c.u + 1) +
             " (FREQUENCY IN HERTZ, PHASE IN DEGREES)");
    out.blank();
    across(out, c.freq_hz.size(), 4, "   FREQUENCY AMPLITUDE PHASE", [&](Eigen::Index k) {
      const long lag = std::lround(solve::phase_lag_degrees(c.response(k)));
      return "  " + fmt_1pe(c.freq_hz(k), 10, 3) + fmt_1pe(std::abs(c.response(k)), 10, 3) + fmt_i(lag, 6);
    });
  }
  for (const solve::PsdCurve& c : r.psd) {
    out.blank();
    out.line(" " + word + " POWER SPECTRAL DENSITY RESPONSE AT COORDINATE " + std::to_string(c.u + 1) +
             " (FREQUENCY IN HERTZ)");
    out.blank();
    across(out, c.freq_hz.size(), 3, "   FREQUENCY  INPUT PSD  RESP. PSD", [&](Eigen::Index k) {
      return "  " + fmt_1pe(c.freq_hz(k), 10, 3) + fmt_1pe(c.input(k), 11, 3) + fmt_1pe(c.response(k), 11, 3);
    });
    const double flim = rq.flim > 0 && rq.flim < rq.omax ? rq.flim : rq.omax;
    out.blank();
    out.line(" THE RMS INPUT FROM " + trim(fmt_1pe(rq.omin, 10, 3)) + " TO " + trim(fmt_1pe(flim, 10, 3)) +
             " HERTZ = " + trim(fmt_1pe(c.input_rms, 12, 5)) + ", ITS MEDIAN POWER FREQUENCY = " +
             trim(fmt_1pe(c.input_median_hz, 12, 5)) + " HERTZ");
    out.line(" THE RMS RESPONSE FROM " + trim(fmt_1pe(rq.omin, 10, 3)) + " TO " + trim(fmt_1pe(flim, 10, 3)) +
             " HERTZ = " + trim(fmt_1pe(c.rms, 12, 5)));
    out.line(" THE MEDIAN POWER FREQUENCY OF THE RESPONSE = " + trim(fmt_1pe(c.median_hz, 12, 5)) + " HERTZ");
  }
  for (const solve::SineCurve& c : r.sine) {
    out.blank();
    out.line(" " + word + " RESPONSE TO A SINUSOIDAL INPUT AT COORDINATE " + std::to_string(c.u + 1) +
             " (FREQUENCY IN HERTZ)");
    out.blank();
    across(out, c.freq_hz.size(), 3, "   FREQUENCY  INPUT AMP   RESP. AMP", [&](Eigen::Index k) {
      return "  " + fmt_1pe(c.freq_hz(k), 10, 3) + fmt_1pe(c.input(k), 11, 3) + fmt_1pe(c.response(k), 11, 3);
    });
  }
}

// Coefficients, time history, RMS, extremes of one periodic curve.
void print_coefficients(Listing& out, const solve::PeriodicCurve& c) {
  out.blank();
  out.line(" MODE      A (COS)       B (SIN)     MODE      A (COS)       B (SIN)");
  const Eigen::Index n = c.series.a.size();
  std::string row;
  for (Eigen::Index k = 0; k <= n; ++k) {
    const double a = k == 0 ? c.series.a0_over_2 : c.series.a(k - 1), b = k == 0 ? 0.0 : c.series.b(k - 1);
    row += fmt_i(static_cast<long>(k), 5) + s4_number(a, 14, 5) + s4_number(b, 14, 5);
    if (k % 2 == 1 || k == n) {
      out.line(row);
      row.clear();
    }
  }
}

// The series summed over one period: its table, RMS and extremes.
void print_over_period(Listing& out, const solve::PeriodicCurve& c, const std::string& what) {
  across(out, c.time.size(), 3, "         TIME    " + pad_left(what, 12) + "  ", [&](Eigen::Index k) {
    return "  " + s4_number(c.time(k), 13, 5) + s4_number(c.value(k), 14, 5) + "  ";
  });
  out.blank();
  out.line(" THE RMS AMPLITUDE ABOUT EQUILIBRIUM = " + trim(fmt_1pe(c.rms, 12, 5)));
  out.line(" THE MINIMUM AMPLITUDE IS " + trim(s4_number(c.min, 12, 5)) + " OCCURRING AT " +
           trim(s4_number(c.t_min, 12, 5)) + " SECONDS.");
  out.line(" THE MAXIMUM AMPLITUDE IS " + trim(s4_number(c.max, 12, 5)) + " OCCURRING AT " +
           trim(s4_number(c.t_max, 12, 5)) + " SECONDS.");
}

void print_periodic(Listing& out, const Segment4Listing& w) {
  const solve::ResponseRequest& rq = *w.request;
  const solve::ResponseResult& r = *w.result;
  out.blank();
  out.line(" SYSTEM RESPONSE TO A PERIODIC INPUT IS BEING COMPUTED.");
  out.blank();
  out.line(" THE PERIOD IS " + f_number(rq.period, 5) + " SECONDS AND THE FUNDAMENTAL FREQUENCY IS " +
           f_number(1.0 / rq.period, 4) + " HERTZ.");
  out.blank();
  out.line(" " + response_kind_word(rq.kind) + ". RESPONSE IS BEING OBSERVED AT THESE COORDINATES");
  out.line(coordinate_list(rq.look));
  out.blank();
  if (w.ntime >= 2) {
    out.line(" THE PERIODIC EXCITATION HAS BEEN GIVEN AS A FUNCTION OF TIME OVER ONE PERIOD AT " +
             std::to_string(w.ntime) + " POINTS.");
    out.blank();
    across(out, rq.wave_time.size(), 3, "       TIME  EXCITATION  ", [&](Eigen::Index k) {
      // Times in F as Appendix C prints them (".10000"); an exact zero as ".0".
      const double t = rq.wave_time(k);
      return "  " + zero_as_dot0(t, 10, pad_left(f_number(t, 5), 10)) + s4_number(rq.wave(k), 12, 4) + "  ";
    });
    out.blank();
  } else {
    out.line(" THE FOURIER COEFFICIENTS OF THE PERIODIC EXCITATION HAVE BEEN GIVEN.");
    out.blank();
  }
  out.line(" THE PERIODIC EXCITATION IS BEING APPROXIMATED AS A FOURIER SERIES HAVING " + std::to_string(rq.nfour) +
           " TERMS.");
  if (r.input_wave) {
    print_coefficients(out, *r.input_wave);
    out.blank();
    out.line(" THE APPROXIMATED EXCITATION OVER ONE PERIOD");
    out.blank();
    print_over_period(out, *r.input_wave, "EXCITATION");
  }
  // Appendix C's order: the heading, the response over one period, then (as the manual's text
  // promises) the response's Fourier coefficients.
  for (const solve::PeriodicCurve& c : r.periodic) {
    out.blank();
    out.line(" " + response_kind_word(rq.kind) + " RESPONSE AT COORDINATE " + std::to_string(c.u + 1) + " OVER ONE PERIOD");
    out.blank();
    print_over_period(out, c, "RESPONSE");
    out.blank();
    out.line(" THE FOURIER COEFFICIENTS OF THE RESPONSE AT COORDINATE " + std::to_string(c.u + 1));
    print_coefficients(out, c);
  }
}

}  // namespace

std::string response_kind_word(int kind) {
  switch (kind) {
    case 1: return "VELOC";
    case 2: return "ACCEL";
    default: return "DISPL";
  }
}

std::string s4_number(double value, int w, int d) {
  return zero_as_dot0(value, static_cast<std::size_t>(w), fmt_1pe(value, w, d));
}

void print_segment4(Listing& out, const Segment4Listing& w) {
  if (!w.request || !w.result) return;
  out.heading("*** SYSTEM RESPONSE ***");
  out.blank();
  print_forces(out, w);
  out.blank();
  out.line(" WE ARE LOOKING FOR " + std::to_string(w.request->kind) + " -ORDER RESPONSE AT " +
           std::to_string(w.request->look.size()) + " COORDINATES.");
  if (w.result->static_correction_applied) {
    out.blank();
    out.line(" MODAL TRUNCATION HAS OCCURRED: THE STATIC CORRECTION IS BEING APPLIED (KONVS=1).");
  }
  for (const std::string& warning : w.result->warnings) out.line(" WARNING: " + warning);
  if (w.request->nfreq > 0) print_frequency(out, w);
  if (w.request->nfour > 0) print_periodic(out, w);
}

}  // namespace dynalist::report
