// Speed-sweep numerics: Hungarian assignment vs brute force, MAC, tracking through a crossing,
// critical speed of closed-form oscillators (also when only the rightmost modes are solved),
// thread independence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/core/progress.hpp"
#include "dynalist/solve/eigen.hpp"
#include "dynalist/solve/sweep.hpp"

namespace dynalist::solve {
namespace {

// Modes of M q'' + C q' + K q = 0 (diagonal M, C, K given per DOF), u = q.
SweepSample oscillators(double v, const std::vector<double>& m, const std::vector<double>& c, const std::vector<double>& k,
                        double coupling = 0) {
  const int n = static_cast<int>(m.size());
  Mat E = Mat::Zero(2 * n, 2 * n), F = Mat::Zero(2 * n, 2 * n);
  E.topLeftCorner(n, n).setIdentity();
  F.topRightCorner(n, n).setIdentity();
  for (int i = 0; i < n; ++i) {
    E(n + i, n + i) = m[i];
    F(n + i, i) = -k[i];
    F(n + i, n + i) = -c[i];
  }
  if (n > 1) {
    F(n, 1) -= coupling;
    F(n + 1, 0) -= coupling;
  }
  EigenResult r = solve_real(E, F, "test");
  SweepSample s;
  s.velocity = v;
  s.eigenvalues = r.modes.eigenvalues;
  s.right = r.modes.right;
  s.left = r.modes.left;
  s.u_vectors = r.modes.right.topRows(n);
  return s;
}

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 1 + trial % 6;
    Mat c(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) c(i, j) = u(gen);
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e300;
    do {
      double s = 0;
      for (int i = 0; i < n; ++i) s += c(i, perm[i]);
      best = std::min(best, s);
    } while (std::next_permutation(perm.begin(), perm.end()));
    const auto a = hungarian(c);
    std::vector<int> sorted = a;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i);  // a permutation
    double s = 0;
    for (int i = 0; i < n; ++i) s += c(i, a[i]);
    EXPECT_NEAR(s, best, 1e-12);
  }
}

TEST(Mac, InvariantsHold) {
  CVec a(3), b(3);
  a << cplx(1, 2), cplx(-0.5, 0), cplx(0, 3);
  b << cplx(0, 0), cplx(1, 0), cplx(0, 0);
  EXPECT_NEAR(mac(a, a), 1.0, 1e-15);
  EXPECT_NEAR(mac(a, cplx(-2, 5) * a), 1.0, 1e-14);  // any complex scale
  CVec e1 = CVec::Zero(3), e3 = CVec::Zero(3);
  e1(0) = 1;
  e3(2) = 1;
  EXPECT_EQ(mac(e1, e3), 0.0);
  EXPECT_EQ(mac(a, CVec::Zero(3)), 0.0);
  const double m = mac(a, b);
  EXPECT_GE(m, 0.0);
  EXPECT_LE(m, 1.0);
  EXPECT_NEAR(m, mac(b, a), 1e-15);
}

// Oscillator 2's frequency sweeps through oscillator 1's: the sort order swaps, the ids do not.
TEST(SweepTracking, CrossingModesKeepTheirIdentity) {
  SweepEvaluator eval = [](double v) { return oscillators(v, {1, 1}, {0.02, 0.03}, {100, v * v}); };
  const auto t = run_sweep(eval, velocity_grid(5, 15, 20), 2);
  ASSERT_EQ(t.modes(), 4);
  for (int j = 0; j < 4; ++j) {
    const CVec u0 = t.samples[0].u_vectors.col(t.column[0][j]);
    const int dof = std::abs(u0(0)) > std::abs(u0(1)) ? 0 : 1;
    const int sign = t.eigenvalue(0, j).imag() > 0 ? 1 : -1;
    for (std::size_t k = 0; k < t.samples.size(); ++k) {
      const CVec u = t.samples[k].u_vectors.col(t.column[k][j]);
      EXPECT_GT(std::abs(u(dof)), 1e3 * std::abs(u(1 - dof))) << "point " << k << " mode " << j;
      EXPECT_EQ(t.eigenvalue(static_cast<int>(k), j).imag() > 0 ? 1 : -1, sign);
      if (dof == 0) {
        EXPECT_NEAR(std::abs(t.eigenvalue(static_cast<int>(k), j)), 10.0, 1e-9);
      }
    }
  }
  // The sort order really did swap: at the start oscillator 2 is first, at the end oscillator 1.
  EXPECT_LT(std::abs(t.samples.front().eigenvalues(0)), 9.0);
  EXPECT_NEAR(std::abs(t.samples.back().eigenvalues(0)), 10.0, 1e-9);
}

// Damping c = 2 - V/50 on oscillator 2: Re lambda = -c/2m crosses zero at V = 100 exactly.
TEST(SweepCritical, NegativeDampingCrossingIsFoundToTolerance) {
  SweepEvaluator eval = [](double v) { return oscillators(v, {1, 2}, {0.5, 2 - v / 50}, {4, 50}); };
  const auto t = run_sweep(eval, velocity_grid(10, 400, 13), 1);
  const auto c = find_critical_speed(eval, t, 1e-10);
  ASSERT_EQ(c.kind, CriticalSpeed::Kind::critical);
  EXPECT_NEAR(c.velocity, 100.0, 1e-7);
  EXPECT_LE(c.bracket_lo, 100.0 + 1e-9);
  EXPECT_GE(c.bracket_hi, 100.0 - 1e-9);
  EXPECT_LE(c.bracket_hi - c.bracket_lo, 1e-10 * c.bracket_hi);
  EXPECT_NEAR(c.frequency_hz, 5.0 / (2 * 3.14159265358979323846), 1e-6);  // sqrt(50/2) rad/s
  ASSERT_FALSE(c.principal_u.empty());
  EXPECT_EQ(c.principal_u.front(), 2);
}

TEST(SweepCritical, StableAndUnstableEverywhere) {
  SweepEvaluator stable = [](double v) { return oscillators(v, {1, 1}, {0.1 + v, 0.2}, {1, 3}); };
  EXPECT_EQ(find_critical_speed(stable, run_sweep(stable, velocity_grid(1, 10, 5))).kind, CriticalSpeed::Kind::stable);
  SweepEvaluator unstable = [](double v) { return oscillators(v, {1, 1}, {0.1 + v, -0.2}, {1, 3}); };
  const auto c = find_critical_speed(unstable, run_sweep(unstable, velocity_grid(1, 10, 5)));
  EXPECT_EQ(c.kind, CriticalSpeed::Kind::unstable_everywhere);
  EXPECT_GT(c.eigenvalue.real(), 0);
}

TEST(SweepCritical, LowestOfTwoCrossingsIsReported) {
  // Oscillator 1 crosses at V = 300, oscillator 2 at V = 120 (both inside one grid interval too).
  SweepEvaluator eval = [](double v) { return oscillators(v, {1, 1}, {3 - v / 100, 1.2 - v / 100}, {9, 30}, 0.5); };
  const auto t = run_sweep(eval, velocity_grid(0, 400, 4), 2);
  const auto c = find_critical_speed(eval, t, 1e-9);
  ASSERT_EQ(c.kind, CriticalSpeed::Kind::critical);
  // Coupled: compare with an independent bisection on the largest real part.
  auto max_re = [&](double v) {
    const auto s = eval(v);
    double m = -1e300;
    for (int j = 0; j < s.eigenvalues.size(); ++j) m = std::max(m, s.eigenvalues(j).real());
    return m;
  };
  double lo = 0, hi = 200;
  ASSERT_LT(max_re(lo), 0);
  ASSERT_GT(max_re(hi), 0);
  for (int k = 0; k < 100; ++k) (max_re(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  EXPECT_NEAR(c.velocity / lo, 1.0, 1e-8);
}

// The rightmost `count` modes of a sample only, as the sparse path solves them.
SweepSample rightmost(SweepSample s, int count) {
  std::vector<int> order(static_cast<std::size_t>(s.eigenvalues.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return s.eigenvalues(a).real() > s.eigenvalues(b).real(); });
  SweepSample out;
  out.velocity = s.velocity;
  out.eigenvalues.resize(count);
  out.u_vectors.resize(s.u_vectors.rows(), count);
  for (int j = 0; j < count; ++j) {
    out.eigenvalues(j) = s.eigenvalues(order[static_cast<std::size_t>(j)]);
    out.u_vectors.col(j) = s.u_vectors.col(order[static_cast<std::size_t>(j)]);
  }
  return out;
}

// Only the rightmost pair is solved: below the grid interval it is oscillator 1's (lightly damped
// throughout), above it oscillator 2's, which crosses at V = 150 from far to the left. The
// bisection follows the unstable end's mode and finds the crossing; following the stable end's
// alone it would find none inside the bracket.
TEST(SweepCritical, ACrossingModeFromOutsideTheSolvedSetIsFound) {
  SweepEvaluator eval = [](double v) { return rightmost(oscillators(v, {1, 1}, {0.2, 3 - v / 50}, {9, 30}), 2); };
  const auto t = run_sweep(eval, velocity_grid(100, 200, 1), 1);
  ASSERT_LT(std::abs(t.eigenvalue(0, 0).imag()), 3.5);  // oscillator 1 (|Im| ~ 3) at 100
  ASSERT_GT(std::abs(t.eigenvalue(1, 0).imag()), 4.0);  // oscillator 2 (|Im| ~ 5.5) at 200
  const auto c = find_critical_speed(eval, t, 1e-9);
  ASSERT_EQ(c.kind, CriticalSpeed::Kind::critical);
  EXPECT_NEAR(c.velocity / 150.0, 1.0, 1e-8);
  EXPECT_GT(std::abs(c.eigenvalue.imag()), 4.0);
}

TEST(SweepThreads, ResultsIdenticalForAnyThreadCount) {
  SweepEvaluator eval = [](double v) { return oscillators(v, {1, 2, 3}, {0.1, 0.2 + v / 10, 0.3}, {4, v, 7}); };
  const auto grid = velocity_grid(1, 20, 37);
  const auto a = run_sweep(eval, grid, 1), b = run_sweep(eval, grid, 2), c = run_sweep(eval, grid, 5);
  EXPECT_EQ(a.column, b.column);
  EXPECT_EQ(a.column, c.column);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    EXPECT_EQ(a.samples[k].eigenvalues, b.samples[k].eigenvalues);
    EXPECT_EQ(a.samples[k].eigenvalues, c.samples[k].eigenvalues);
  }
}

TEST(SweepThreads, EvaluatorErrorsPropagate) {
  SweepEvaluator eval = [](double v) -> SweepSample {
    if (v > 5) throw std::runtime_error("boom");
    return oscillators(v, {1}, {0.1}, {1});
  };
  EXPECT_THROW(run_sweep(eval, velocity_grid(1, 10, 9), 2), std::runtime_error);
}

// Progress of a sweep: every velocity once (counted as they finish, on any number of threads),
// then the bisection steps up to the number the tolerance needs, each naming a bracket that holds
// the critical speed.
class RecordedProgress final : public core::Progress {
 public:
  void stage(std::string_view) override {}
  void step(std::string_view what, long done, long total, std::string_view detail) override {
    const std::lock_guard<std::mutex> lock(mutex);
    steps.push_back({std::string(what), done, total, std::string(detail)});
  }
  struct Step {
    std::string what;
    long done, total;
    std::string detail;
  };
  std::mutex mutex;
  std::vector<Step> steps;
};

TEST(SweepProgress, EveryVelocityAndBisectionStepIsReported) {
  SweepEvaluator eval = [](double v) { return oscillators(v, {1, 2}, {0.5, 2 - v / 50}, {4, 50}); };
  for (unsigned threads : {1u, 3u}) {
    RecordedProgress progress;
    const auto t = run_sweep(eval, velocity_grid(10, 400, 13), threads, progress);
    ASSERT_EQ(progress.steps.size(), 14u);
    std::vector<long> done;
    for (const auto& s : progress.steps) {
      EXPECT_EQ(s.what, "sweep speed");
      EXPECT_EQ(s.total, 14);
      done.push_back(s.done);
    }
    std::sort(done.begin(), done.end());
    for (long k = 0; k < 14; ++k) EXPECT_EQ(done[static_cast<std::size_t>(k)], k + 1);
    progress.steps.clear();
    const auto c = find_critical_speed(eval, t, 1e-6, progress);
    // Re = 0 at the grid point 100 counts as stable, so the bracket is 100 - 130, and 30 / 2^k
    // falls below 1e-6 * 100 at k = 19. Both eigenvalues of the oscillator's conjugate pair cross
    // there: the first is refined, and its partner, stable at that bracket's stable end, is not.
    ASSERT_EQ(c.iterations, 19);
    ASSERT_EQ(progress.steps.size(), 19u);
    for (std::size_t k = 0; k < progress.steps.size(); ++k) {
      const auto& s = progress.steps[k];
      EXPECT_EQ(s.what, "bisection");
      EXPECT_EQ(s.total, 19);
      EXPECT_EQ(s.done, static_cast<long>(k) + 1);
      double lo = 0, hi = 0;
      ASSERT_EQ(std::sscanf(s.detail.c_str(), "bracket %lf - %lf", &lo, &hi), 2) << s.detail;
      EXPECT_LE(lo, 100.0 + 1e-6);
      EXPECT_GE(hi, 100.0 - 1e-6);
    }
    EXPECT_EQ(progress.steps.back().detail,
              "bracket " + format_double("%.9g", c.bracket_lo) + " - " + format_double("%.9g", c.bracket_hi));
  }
}

TEST(SweepGrid, EndpointsAndSpacing) {
  const auto g = velocity_grid(50, 600, 11);
  ASSERT_EQ(g.size(), 12u);
  EXPECT_EQ(g.front(), 50);
  EXPECT_EQ(g.back(), 600);
  EXPECT_NEAR(g[5], 300, 1e-12);
  EXPECT_THROW(velocity_grid(1, 2, 0), NumericalError);
}

}  // namespace
}  // namespace dynalist::solve
