// SHAKE -> solve::ResponseRequest, with the validation of Section 3.3 at the offending element.
#include "dynalist/core/format.hpp"
#include "dynalist/request/shake_request.hpp"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>

#include "dynalist/core/error.hpp"

namespace dynalist::request {
namespace {
class Reader {
 public:
  explicit Reader(const deck::GroupValues& g) : g_(g) {}
  [[noreturn]] void fail(const std::string& name, long i, const std::string& message) const {
    throw InputError(g_.loc_of(name, i), message);
  }
  long count(const std::string& name) const { return g_.extent(name).first; }
  const deck::GroupValues& g_;
};

// A counted list (NAXLE/LAXLE, NLOOK/LOOK): the count must match the entries given.
void check_count(const Reader& r, const std::string& count_name, long n, const std::string& list_name) {
  if (n < 0) r.fail(count_name, 1, count_name + " must not be negative");
  const long given = r.count(list_name);
  if (given > n)
    r.fail(list_name, given, list_name + "(" + std::to_string(given) + ") given but " + count_name + " = " +
                                 std::to_string(n));
  if (given < n)
    r.fail(count_name, 1, count_name + " = " + std::to_string(n) + " but " + list_name + " has " +
                              std::to_string(given) + (given == 1 ? " entry" : " entries"));
}

// Segment 4 forms (i W)^2 at every circular frequency W it evaluates (the mass term -W^2 M, FORC2,
// KIND = 2): a W whose square overflows makes Inf - Inf and Inf x 0 (NaN) in every response, and
// one whose square is subnormal or zero drops the mass term or keeps it with fewer digits than
// the other terms. So every W = 2 pi f must satisfy DBL_MIN <= W^2 <= DBL_MAX, that is
// sqrt(DBL_MIN) <= W <= sqrt(DBL_MAX) (1.49E-154 .. 1.34E+154 rad/s).
constexpr double kTwoPi = 2 * std::numbers::pi;
bool square_overflows(double w) { return !(w * w <= DBL_MAX); }
bool square_underflows(double w) { return !(w * w >= DBL_MIN); }

// The frequency range in Hz: OMIN and OMAX, with the bounds the squares allow.
void check_frequency_range(const Reader& r, double omin, double omax) {
  if (square_underflows(kTwoPi * omin))
    r.fail("OMIN", 1, "OMIN = " + format_double("%g", omin) + " is too small: (2 pi OMIN)^2 underflows (OMIN must be at least " +
                          format_double("%.3E", std::sqrt(DBL_MIN) / kTwoPi) + " Hz)");
  if (square_overflows(kTwoPi * omax))
    r.fail("OMAX", 1, "OMAX = " + format_double("%g", omax) + " is too large: (2 pi OMAX)^2 overflows (OMAX must be at most " +
                          format_double("%.3E", std::sqrt(DBL_MAX) / kTwoPi) + " Hz)");
}

// PERIOD > 0 with NFOUR harmonics: the fundamental 2 pi / PERIOD and the highest harmonic
// 2 pi NFOUR / PERIOD within the bounds above.
void check_period(const Reader& r, double period, long nfour) {
  const double w0 = kTwoPi / period;
  if (square_overflows(static_cast<double>(nfour) * w0))
    r.fail("PERIOD", 1, "PERIOD = " + format_double("%g", period) + " is too small: the highest harmonic's (2 pi NFOUR / PERIOD)^2 overflows (PERIOD must be at least " +
                            format_double("%.3E", kTwoPi * static_cast<double>(nfour) / std::sqrt(DBL_MAX)) + " for NFOUR = " + std::to_string(nfour) + ")");
  if (square_underflows(w0))
    r.fail("PERIOD", 1, "PERIOD = " + format_double("%g", period) + " is too large: the fundamental's (2 pi / PERIOD)^2 underflows (PERIOD must be at most " +
                            format_double("%.3E", kTwoPi / std::sqrt(DBL_MIN)) + ")");
}

// nu: NUNCOT, when known.
std::vector<int> coordinates(const Reader& r, const std::string& name, long n, std::optional<int> nu) {
  std::vector<int> out;
  for (long i = 1; i <= n; ++i) {
    const long u = r.g_.integer(name, i);
    if (u < 1 || (nu && u > *nu))
      r.fail(name, i, name + "(" + std::to_string(i) + ") = " + std::to_string(u) + " is not a system u-coordinate (1.." +
                          (nu ? std::to_string(*nu) : std::string("NUNCOT")) + ")");
    out.push_back(static_cast<int>(u - 1));
  }
  return out;
}

ShakeRequest read_shake(const deck::GroupValues& shake, const std::vector<deck::WheelsetForceCard>& wheelsets,
                        std::optional<int> nu) {
  const Reader r(shake);
  ShakeRequest out;
  solve::ResponseRequest& rq = out.request;

  // ---- forces ----
  const long naxle = shake.integer("NAXLE");
  check_count(r, "NAXLE", naxle, "LAXLE");
  rq.forces.u = coordinates(r, "LAXLE", naxle, nu);
  for (const char* name : {"FORC0", "FORC1", "FORC2", "PHAS0", "PHAS1"}) {
    const long given = r.count(name);
    if (given > naxle)
      r.fail(name, given, std::string(name) + "(" + std::to_string(given) + ") given but NAXLE = " + std::to_string(naxle));
  }
  rq.forces.forc0 = shake.vector("FORC0", naxle);
  rq.forces.forc1 = shake.vector("FORC1", naxle);
  rq.forces.forc2 = shake.vector("FORC2", naxle);
  rq.forces.phas0 = shake.vector("PHAS0", naxle);
  rq.forces.phas1 = shake.vector("PHAS1", naxle);

  const long nwheel = shake.integer("NWHEEL");
  if (nwheel < 0) r.fail("NWHEEL", 1, "NWHEEL must not be negative");
  if (static_cast<long>(wheelsets.size()) < nwheel)
    r.fail("NWHEEL", 1, "NWHEEL = " + std::to_string(nwheel) + " but only " + std::to_string(wheelsets.size()) +
                            " wheelset cards follow SHAKE");
  for (long k = 0; k < nwheel; ++k) {
    const deck::WheelsetForceCard& w = wheelsets[static_cast<std::size_t>(k)];
    long j = -1;
    for (std::size_t i = 0; i < rq.forces.u.size(); ++i)
      if (rq.forces.u[i] == w.u - 1) j = static_cast<long>(i);
    if (j < 0)
      throw InputError(w.loc, "wheelset card coordinate u" + std::to_string(w.u) + " is not named in LAXLE");
    if (!(w.velocity > 0)) throw InputError(w.loc, "wheelset card needs a positive velocity (PHAS1 = distance / velocity)");
    if (!w.lag_only) {
      if (!(w.radius > 0)) throw InputError(w.loc, "wheelset card needs a positive rolling radius");
      rq.forces.forc0(j) = solve::wheelset_force(w.gauge, w.radius, w.cone_angle, w.creep);
    }
    rq.forces.phas1(j) = w.distance / w.velocity;
    out.wheelsets.push_back(w);
  }

  const long kind = shake.integer("KIND");
  if (kind < 0 || kind > 2) r.fail("KIND", 1, "KIND = " + std::to_string(kind) + " must be 0, 1 or 2");
  rq.kind = static_cast<int>(kind);
  rq.static_correction = shake.integer("KONVS") != 0;

  // ---- response coordinates ----
  const long nlook = shake.integer("NLOOK");
  check_count(r, "NLOOK", nlook, "LOOK");
  rq.look = coordinates(r, "LOOK", nlook, nu);
  if (r.count("NPLOT") > nlook)
    r.fail("NPLOT", r.count("NPLOT"), "NPLOT(" + std::to_string(r.count("NPLOT")) + ") given but NLOOK = " +
                                          std::to_string(nlook));
  for (long i = 1; i <= nlook; ++i) out.plot.push_back(static_cast<int>(shake.integer("NPLOT", i)));

  // ---- frequency response, PSD, sine ----
  const long nfreq = shake.integer("NFREQ");
  if (nfreq < 0) r.fail("NFREQ", 1, "NFREQ must not be negative");
  rq.nfreq = static_cast<int>(nfreq);
  rq.omin = shake.real("OMIN");
  rq.omax = shake.real("OMAX");
  if (nfreq > 0) {
    if (!(rq.omin > 0)) r.fail("OMIN", 1, "OMIN = " + format_double("%g", rq.omin) + " must be greater than zero (logarithmic spectrum)");
    if (!(rq.omax > rq.omin)) r.fail("OMAX", 1, "OMAX = " + format_double("%g", rq.omax) + " must be greater than OMIN = " + format_double("%g", rq.omin));
    check_frequency_range(r, rq.omin, rq.omax);
  }
  const long npsd = shake.integer("NPSD"), nsine = shake.integer("NSINE");
  if (npsd != 0 && nsine != 0) r.fail("NSINE", 1, "NPSD and NSINE must not both be given");
  const long npts = npsd != 0 ? npsd : nsine;
  const std::string npts_name = npsd != 0 ? "NPSD" : "NSINE";
  if (npts != 0) {
    if (npts < 2) r.fail(npts_name, 1, npts_name + " = " + std::to_string(npts) + " must be at least 2");
    if (nfreq <= 0) r.fail(npts_name, 1, npts_name + " needs NFREQ > 0 (the response is built on the frequency grid)");
    rq.cycles = shake.vector("CYCLS", npts);
    rq.amplitude = shake.vector("AMP", npts);
    for (long i = 1; i <= npts; ++i) {
      const double c = rq.cycles(i - 1);
      if (!(c > 0)) r.fail("CYCLS", i, "CYCLS(" + std::to_string(i) + ") = " + format_double("%g", c) + " must be greater than zero");
      if (i > 1 && !(c > rq.cycles(i - 2)))
        r.fail("CYCLS", i, "CYCLS must increase: CYCLS(" + std::to_string(i) + ") = " + format_double("%g", c) + " follows " +
                               format_double("%g", rq.cycles(i - 2)));
    }
    if (rq.cycles(0) > rq.omin)
      r.fail("CYCLS", 1, "CYCLS(1) = " + format_double("%g", rq.cycles(0)) + " must not exceed OMIN = " + format_double("%g", rq.omin));
    if (rq.cycles(npts - 1) < rq.omax)
      r.fail("CYCLS", npts, "CYCLS(" + std::to_string(npts) + ") = " + format_double("%g", rq.cycles(npts - 1)) +
                                " must not be below OMAX = " + format_double("%g", rq.omax));
    rq.psd = npsd != 0;
    rq.sine = nsine != 0;
    rq.flim = shake.real("FLIM");
    if (rq.psd && (rq.flim < 0 || (rq.flim > 0 && rq.flim <= rq.omin)))
      r.fail("FLIM", 1, "FLIM = " + format_double("%g", rq.flim) + " must lie above OMIN = " + format_double("%g", rq.omin));
  }

  // ---- periodic input ----
  const long nfour = shake.integer("NFOUR");
  if (nfour < 0) r.fail("NFOUR", 1, "NFOUR must not be negative");
  rq.nfour = static_cast<int>(nfour);
  if (nfour > 0) {
    rq.period = shake.real("PERIOD");
    if (!(rq.period > 0)) r.fail("PERIOD", 1, "PERIOD = " + format_double("%g", rq.period) + " must be greater than zero");
    check_period(r, rq.period, nfour);
    const long ntime = shake.integer("NTIME");
    out.ntime = static_cast<int>(ntime);
    if (ntime == 1 || ntime < 0) r.fail("NTIME", 1, "NTIME = " + std::to_string(ntime) + " must be 0 or at least 2");
    if (ntime >= 2) {
      rq.wave_time = shake.vector("TIME", ntime);
      rq.wave = shake.vector("WAVE", ntime);
      if (rq.wave_time(0) != 0.0) r.fail("TIME", 1, "TIME(1) = " + format_double("%g", rq.wave_time(0)) + " must be 0");
      // A ramp over a step dt enters the Fourier integrals as slope x (cos(k t1) - cos(k t0)) / k^2,
      // where the rounding of k t (about DBL_EPSILON k PERIOD) leaves a relative error of about
      // DBL_EPSILON PERIOD / dt: a positive step below DBL_EPSILON PERIOD is rounding, not a ramp.
      const double min_step = DBL_EPSILON * rq.period;
      for (long i = 2; i <= ntime; ++i) {
        const double t1 = rq.wave_time(i - 1), t0 = rq.wave_time(i - 2);
        if (t1 < t0)  // equal times make a jump
          r.fail("TIME", i, "TIME must increase: TIME(" + std::to_string(i) + ") = " + format_double("%g", t1) +
                                " follows " + format_double("%g", t0));
        if (t1 > t0 && t1 - t0 < min_step)
          r.fail("TIME", i, "TIME(" + std::to_string(i) + ") - TIME(" + std::to_string(i - 1) + ") = " + format_double("%.3E", t1 - t0) +
                                " is below the rounding of the times (DBL_EPSILON x PERIOD = " + format_double("%.3E", min_step) +
                                "): give equal times for a jump");
      }
      const double tend = rq.wave_time(ntime - 1);
      if (std::abs(tend - rq.period) > 1e-9 * rq.period)
        r.fail("TIME", ntime, "TIME(" + std::to_string(ntime) + ") = " + format_double("%g", tend) + " must equal PERIOD = " +
                                  format_double("%g", rq.period));
    } else {
      rq.a0_over_2 = shake.real("AOVER2");
      rq.a = shake.vector("A", nfour);
      rq.b = shake.vector("B", nfour);
    }
  }
  return out;
}

}  // namespace

ShakeRequest shake_request(const deck::GroupValues& shake, const std::vector<deck::WheelsetForceCard>& wheelsets,
                           int nu) {
  return read_shake(shake, wheelsets, nu);
}

void check_shake(const deck::GroupValues& shake, const std::vector<deck::WheelsetForceCard>& wheelsets,
                 std::optional<int> nu) {
  (void)read_shake(shake, wheelsets, nu);
}

}  // namespace dynalist::request
