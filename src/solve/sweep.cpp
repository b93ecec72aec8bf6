// Speed sweep: parallel evaluation, MAC tracking, critical-speed bisection (sweep.hpp).
#include "dynalist/solve/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <thread>

#include "dynalist/core/error.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/core/parallel.hpp"
#include "dynalist/solve/eigen.hpp"
#include "dynalist/solve/mode_order.hpp"

namespace dynalist::solve {

double mac(const CVec& a, const CVec& b) {
  const double na = a.squaredNorm(), nb = b.squaredNorm();
  if (na == 0.0 || nb == 0.0) return 0.0;
  return std::norm(a.dot(b)) / (na * nb);
}

namespace {
int im_sign(cplx l) {
  const double tiny = 1e-9 * std::abs(l);
  return l.imag() > tiny ? 1 : (l.imag() < -tiny ? -1 : 0);
}
}  // namespace

namespace {
// tracking_cost with the squared norms of ua and ub given (the same arithmetic as mac).
double cost_of(cplx la, const Eigen::Ref<const CVec>& ua, double na, cplx lb, const Eigen::Ref<const CVec>& ub, double nb) {
  double c = 1.0 - (na == 0.0 || nb == 0.0 ? 0.0 : std::norm(ua.dot(ub)) / (na * nb));
  if (im_sign(la) * im_sign(lb) < 0) c += 1.0;
  const double scale = std::max({std::abs(la), std::abs(lb), 1e-300});
  return c + 0.05 * std::abs(la - lb) / scale;
}
}  // namespace

double tracking_cost(cplx la, const CVec& ua, cplx lb, const CVec& ub) {
  return cost_of(la, ua, ua.squaredNorm(), lb, ub, ub.squaredNorm());
}

std::vector<int> hungarian(const Mat& cost) {
  // Shortest augmenting paths with potentials (1-based internally).
  const int n = static_cast<int>(cost.rows());
  if (cost.cols() != n) throw NumericalError("sweep", "mode tracking needs the same number of modes at every speed");
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> result(n, -1);
  for (int j = 1; j <= n; ++j) result[p[j] - 1] = j - 1;
  return result;
}

cplx TrackedSweep::eigenvalue(int point, int mode) const {
  return samples[point].eigenvalues(column[point][mode]);
}

std::vector<double> velocity_grid(double v0, double v1, int steps) {
  if (steps < 1) throw NumericalError("sweep", "the sweep needs at least one step");
  std::vector<double> v(steps + 1);
  for (int k = 0; k <= steps; ++k) v[k] = v0 + (v1 - v0) * static_cast<double>(k) / static_cast<double>(steps);
  v[steps] = v1;
  return v;
}

TrackedSweep run_sweep(const SweepEvaluator& evaluate, const std::vector<double>& velocities, unsigned threads,
                       core::Progress& progress) {
  const std::size_t n = velocities.size();
  TrackedSweep t;
  t.samples.resize(n);
  std::vector<std::exception_ptr> errors(n);
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)));
  std::atomic<long> finished{0};
  // Static interleaved partition: each point is computed by exactly one thread, independently.
  auto work = [&](unsigned first) {
    for (std::size_t k = first; k < n; k += threads) {
      try {
        t.samples[k] = evaluate(velocities[k]);
      } catch (...) {
        errors[k] = std::current_exception();
      }
      progress.step("sweep speed", ++finished, static_cast<long>(n));
    }
  };
  if (threads <= 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < threads; ++w) pool.emplace_back(work, w);
    for (auto& th : pool) th.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  if (n == 0) return t;

  const int m = static_cast<int>(t.samples[0].eigenvalues.size());
  t.column.assign(n, std::vector<int>(m));
  for (int j = 0; j < m; ++j) t.column[0][j] = j;
  // The cost matrices' rows on the same threads (each row its own slot: the same bits for any
  // thread count), the column norms once per speed; the assignment itself is sequential.
  auto norms = [m](const SweepSample& s) {
    Vec out(m);
    for (int j = 0; j < m; ++j) out(j) = s.u_vectors.col(j).squaredNorm();
    return out;
  };
  Vec na = norms(t.samples[0]);
  for (std::size_t k = 1; k < n; ++k) {
    const SweepSample& a = t.samples[k - 1];
    const SweepSample& b = t.samples[k];
    if (b.eigenvalues.size() != m) throw NumericalError("sweep", "the number of system modes changed with speed");
    const Vec nb = norms(b);
    Mat cost(m, m);
    core::parallel_for(static_cast<std::size_t>(m), static_cast<int>(threads), [&](std::size_t row) {
      const int i = static_cast<int>(row), ci = t.column[k - 1][row];
      for (int j = 0; j < m; ++j)
        cost(i, j) = cost_of(a.eigenvalues(ci), a.u_vectors.col(ci), na(ci), b.eigenvalues(j), b.u_vectors.col(j), nb(j));
    });
    t.column[k] = hungarian(cost);
    na = nb;
  }
  return t;
}

bool is_unstable(cplx lambda) { return lambda.real() > 1e-10 * std::abs(lambda); }

double damping_ratio(cplx lambda) {
  const double a = std::abs(lambda);
  return a == 0.0 ? 1.0 : -lambda.real() / a;
}
double frequency_hz(cplx lambda) { return std::abs(lambda.imag()) / (2.0 * std::numbers::pi); }

namespace {

// The column of `s` that continues mode (lambda, u) best.
int best_match(const SweepSample& s, cplx lambda, const CVec& u) {
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int j = 0; j < s.eigenvalues.size(); ++j) {
    const double c = tracking_cost(lambda, u, s.eigenvalues(j), s.u_vectors.col(j));
    if (c < best_cost) {
      best_cost = c;
      best = j;
    }
  }
  return best;
}

struct Refined {
  double velocity, lo, hi;
  int iterations;
  SweepSample sample;
  int column;
  SweepSample stable;  // the system at lo, the bracket's stable end
};

// The bisection steps that halve [lo, hi] below tol * min(|lo|, |hi|): at least as many as refine
// takes, which stops below tol times the larger end of the bracket (at least 1, at most 200).
long bisection_steps(double lo, double hi, double tol) {
  const double width = std::abs(hi - lo), target = tol * std::min(std::abs(hi), std::abs(lo));
  if (!(width > target) || !(target > 0)) return 1;
  return std::clamp(static_cast<long>(std::ceil(std::log2(width / target))), 1L, 200L);
}

// Bisection on Re(lambda) of one tracked mode between a stable and an unstable grid point.
Refined refine(const SweepEvaluator& evaluate, SweepSample lo, int col_lo, SweepSample hi, int col_hi, double tol,
               core::Progress& progress) {
  Refined r{hi.velocity, lo.velocity, hi.velocity, 0, hi, col_hi, {}};
  const double atol = std::max(tol, 1e-15);
  const long steps = bisection_steps(r.lo, r.hi, atol);
  while (std::abs(r.hi - r.lo) > atol * std::max(std::abs(r.hi), std::abs(r.lo)) && r.iterations < 200) {
    const double mid = 0.5 * (r.lo + r.hi);
    if (mid == r.lo || mid == r.hi) break;
    SweepSample s = evaluate(mid);
    // Continue the mode from both accepted ends. They are on the same branch when every mode is
    // solved; when only the rightmost are (the sparse path), the mode that turns unstable may
    // not be among the stable end's, while the unstable end's is the rightmost and is followed.
    // A mode unstable at mid means the system is unstable there, whichever end it came from.
    const int j = best_match(s, lo.eigenvalues(col_lo), lo.u_vectors.col(col_lo));
    const int jh = best_match(s, hi.eigenvalues(col_hi), hi.u_vectors.col(col_hi));
    ++r.iterations;
    // Inside the bracket the plain sign decides: the root itself, not the 1e-10 guard band.
    if (s.eigenvalues(j).real() > 0.0 || s.eigenvalues(jh).real() > 0.0) {
      r.hi = mid;
      hi = std::move(s);
      col_hi = hi.eigenvalues(j).real() > 0.0 ? j : jh;
    } else {
      r.lo = mid;
      lo = std::move(s);
      col_lo = j;
    }
    progress.step("bisection", std::min<long>(r.iterations, steps), steps,
                  "bracket " + format_double("%.9g", r.lo) + " - " + format_double("%.9g", r.hi));
  }
  // Report the neutral point as the bracket midpoint, with the modes solved there.
  r.velocity = 0.5 * (r.lo + r.hi);
  r.sample = evaluate(r.velocity);
  r.column = best_match(r.sample, hi.eigenvalues(col_hi), hi.u_vectors.col(col_hi));
  r.stable = std::move(lo);
  return r;
}

}  // namespace

CriticalSpeed find_critical_speed(const SweepEvaluator& evaluate, const TrackedSweep& sweep, double rel_tolerance,
                                  core::Progress& progress) {
  CriticalSpeed out;
  const int npts = static_cast<int>(sweep.samples.size());
  const int m = sweep.modes();
  if (npts == 0 || m == 0) return out;
  for (int j = 0; j < m; ++j) {
    bool all = true;
    for (int k = 0; k < npts && all; ++k) all = is_unstable(sweep.eigenvalue(k, j));
    if (all) {
      out.kind = CriticalSpeed::Kind::unstable_everywhere;
      out.mode = j;
      out.sample = sweep.samples[0];
      out.column = sweep.column[0][j];
      out.velocity = out.sample.velocity;
      out.eigenvalue = out.sample.eigenvalues(out.column);
      out.frequency_hz = frequency_hz(out.eigenvalue);
      const CVec u = out.sample.u_vectors.col(out.column);
      for (int i : principal_indices(u, std::min(3, static_cast<int>(u.size())))) out.principal_u.push_back(i + 1);
      return out;
    }
  }
  // The first grid interval (over all modes) where a mode turns unstable; refine each mode that
  // turns unstable in that interval and keep the lowest (a lower interval cannot hold a lower root).
  // Once one is refined, a later mode can only hold a lower root if it is already unstable at
  // that bracket's stable end: it is refined below that end, or not at all (a conjugate partner,
  // whose real part is its partner's, never is).
  for (int k = 0; k + 1 < npts; ++k) {
    bool found = false;
    Refined best{};
    int best_mode = -1;
    for (int j = 0; j < m; ++j) {
      if (is_unstable(sweep.eigenvalue(k, j)) || !is_unstable(sweep.eigenvalue(k + 1, j))) continue;
      const SweepSample* hi = &sweep.samples[k + 1];
      int col_hi = sweep.column[k + 1][j];
      if (found) {
        const int at_lo = best_match(best.stable, hi->eigenvalues(col_hi), hi->u_vectors.col(col_hi));
        if (!(best.stable.eigenvalues(at_lo).real() > 0.0)) continue;
        hi = &best.stable;
        col_hi = at_lo;
      }
      Refined r = refine(evaluate, sweep.samples[k], sweep.column[k][j], *hi, col_hi, rel_tolerance, progress);
      if (!found || r.velocity < best.velocity) {
        best = std::move(r);
        best_mode = j;
        found = true;
      }
    }
    if (!found) continue;
    out.kind = CriticalSpeed::Kind::critical;
    out.mode = best_mode;
    out.velocity = best.velocity;
    out.bracket_lo = best.lo;
    out.bracket_hi = best.hi;
    out.iterations = best.iterations;
    out.sample = std::move(best.sample);
    out.column = best.column;
    out.eigenvalue = out.sample.eigenvalues(out.column);
    out.frequency_hz = frequency_hz(out.eigenvalue);
    const CVec u = out.sample.u_vectors.col(out.column);
    for (int i : principal_indices(u, std::min(3, static_cast<int>(u.size())))) out.principal_u.push_back(i + 1);
    return out;
  }
  return out;
}

}  // namespace dynalist::solve
