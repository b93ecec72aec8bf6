// least_damped_modes against the dense first-order solve of the same system: random damped
// chains and a chain with nonsymmetric (creep-like circulatory) stiffness.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/eigen.hpp"
#include "dynalist/solve/least_damped.hpp"

using namespace dynalist;

namespace {

struct System {
  SpMat m, c, k;
};

// n masses in [1, 2], springs 1000 (1 + u) and dampers 0.3 + u in a chain fixed at one end
// (frequencies about 0.03-15 Hz). `circulatory` adds the skew coupling of creep forces between
// neighbouring coordinates: K_{i,i+1} += kappa, K_{i+1,i} -= kappa.
System random_chain(int n, unsigned seed, double circulatory = 0) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Triplet<double>> tm, tc, tk;
  for (int i = 0; i < n; ++i) {
    tm.emplace_back(i, i, 1 + u(gen));
    const double k = 1000 * (1 + u(gen)), c = 0.3 + u(gen);
    for (auto* t : {&tk, &tc}) {
      const double v = t == &tk ? k : c;
      t->emplace_back(i, i, v);
      if (i > 0) {
        t->emplace_back(i - 1, i - 1, v);
        t->emplace_back(i, i - 1, -v);
        t->emplace_back(i - 1, i, -v);
      }
    }
    if (circulatory != 0 && i + 1 < n && i % 2 == 0) {
      tk.emplace_back(i, i + 1, circulatory);
      tk.emplace_back(i + 1, i, -circulatory);
    }
  }
  System s{SpMat(n, n), SpMat(n, n), SpMat(n, n)};
  s.m.setFromTriplets(tm.begin(), tm.end());
  s.c.setFromTriplets(tc.begin(), tc.end());
  s.k.setFromTriplets(tk.begin(), tk.end());
  return s;
}

// Dense truth: all 2n eigenvalues of E x' = F x, ordered by decreasing real part.
std::vector<cplx> dense_by_real_part(const System& s) {
  const Eigen::Index n = s.m.rows();
  Mat E = Mat::Zero(2 * n, 2 * n), F = Mat::Zero(2 * n, 2 * n);
  E.topLeftCorner(n, n).setIdentity();
  E.bottomRightCorner(n, n) = Mat(s.m);
  F.topRightCorner(n, n).setIdentity();
  F.bottomLeftCorner(n, n) = -Mat(s.k);
  F.bottomRightCorner(n, n) = -Mat(s.c);
  const solve::EigenResult r = solve::solve_real(E, F, "dense");
  std::vector<cplx> v(r.modes.eigenvalues.data(), r.modes.eigenvalues.data() + r.modes.eigenvalues.size());
  std::sort(v.begin(), v.end(), [](cplx a, cplx b) { return a.real() > b.real(); });
  return v;
}

void expect_matches_dense(const System& s, int count) {
  solve::LeastDampedOptions o;
  o.count = count;
  const solve::LeastDampedModes got = solve::least_damped_modes(s.m, s.c, s.k, o, "chain");
  const std::vector<cplx> truth = dense_by_real_part(s);
  ASSERT_GE(got.eigenvalues.size(), count);
  EXPECT_LE(got.eigenvalues.size(), count + 1);  // a pair cut by count is kept whole
  EXPECT_TRUE(got.warnings.empty()) << got.warnings.front();
  // The count least-damped dense eigenvalues are all found (a pair at the cut: its first member).
  for (int j = 0; j < count; ++j) {
    double best = 1e300;
    for (Eigen::Index i = 0; i < got.eigenvalues.size(); ++i)
      best = std::min(best, std::abs(got.eigenvalues(i) - truth[static_cast<std::size_t>(j)]));
    EXPECT_LE(best, 1e-8 * std::abs(truth[static_cast<std::size_t>(j)])) << "dense mode " << j << " "
                                                                          << truth[static_cast<std::size_t>(j)];
  }
  // Order, pairs and residuals, the residual recomputed here from the matrices.
  const Mat M(s.m), C(s.c), K(s.k);
  const double nm = M.norm(), nc = C.norm(), nk = K.norm();
  for (Eigen::Index i = 0; i < got.eigenvalues.size(); ++i) {
    const cplx l = got.eigenvalues(i);
    const CVec q = got.vectors.col(i);
    const CVec r = (l * l) * (M * q) + l * (C * q) + K * q;
    const double rel = r.norm() / ((std::norm(l) * nm + std::abs(l) * nc + nk) * q.norm());
    EXPECT_LT(rel, 1e-10) << "mode " << i;
    EXPECT_NEAR(got.residuals(i), rel, 1e-12);
    if (i > 0) {
      EXPECT_GE(got.eigenvalues(i - 1).real(), l.real());
    }
    if (l.imag() < 0) {
      ASSERT_LT(i + 1, got.eigenvalues.size());
      EXPECT_EQ(got.eigenvalues(i + 1), std::conj(l));
      EXPECT_EQ(got.vectors.col(i + 1), q.conjugate());
    }
  }
}

}  // namespace

TEST(LeastDamped, FindsTheLeastDampedModesOfRandomChains) {
  for (int n : {20, 60, 200}) {
    SCOPED_TRACE(n);
    expect_matches_dense(random_chain(n, 100u + unsigned(n)), 10);
  }
}

// Systems of a few degrees of freedom: at 2n < 14 the Krylov driver cannot hold a shift's
// values and two more vectors, so the shift-invert operator is solved whole; from 7 on by ARPACK.
TEST(LeastDamped, SystemsTooSmallForTheKrylovDriver) {
  for (int n : {1, 2, 3, 6, 7, 8}) {
    SCOPED_TRACE(n);
    expect_matches_dense(random_chain(n, 300u + unsigned(n)), std::min(4, 2 * n));
  }
}

TEST(LeastDamped, FindsManyModesOfAShortChain) {
  expect_matches_dense(random_chain(30, 7), 24);
}

TEST(LeastDamped, NonsymmetricCreepLikeStiffness) {
  // Circulatory coupling strong enough to push some modes towards (or past) instability.
  const System s = random_chain(80, 42, 300.0);
  const std::vector<cplx> truth = dense_by_real_part(s);
  EXPECT_GT(truth.front().real(), -0.05);  // the coupling moved the least-damped mode close to the axis
  expect_matches_dense(s, 12);
}

TEST(LeastDamped, ExplicitShiftsAreUsed) {
  const System s = random_chain(40, 3);
  solve::LeastDampedOptions o;
  o.count = 6;
  o.shifts_hz = {0.5, 5.0};
  const solve::LeastDampedModes got = solve::least_damped_modes(s.m, s.c, s.k, o);
  const std::vector<cplx> truth = dense_by_real_part(s);
  for (int j = 0; j < 6; ++j) {
    double best = 1e300;
    for (Eigen::Index i = 0; i < got.eigenvalues.size(); ++i)
      best = std::min(best, std::abs(got.eigenvalues(i) - truth[static_cast<std::size_t>(j)]));
    EXPECT_LE(best, 1e-8 * std::abs(truth[static_cast<std::size_t>(j)]));
  }
}

TEST(LeastDamped, MismatchedMatricesThrow) {
  const System s = random_chain(5, 1);
  const SpMat wrong(4, 4);
  EXPECT_THROW(solve::least_damped_modes(s.m, wrong, s.k, {}, "x"), NumericalError);
  solve::LeastDampedOptions bad;
  bad.count = 0;
  EXPECT_THROW(solve::least_damped_modes(s.m, s.c, s.k, bad, "x"), NumericalError);
}

TEST(LeastDamped, UncoveredStripIsReported) {
  // One shift at 20 Hz and no added shifts cannot reach the lightly damped low modes.
  const System s = random_chain(40, 5);
  solve::LeastDampedOptions o;
  o.count = 4;
  o.shifts_hz = {20.0};
  o.max_added_shifts = 0;
  const solve::LeastDampedModes got = solve::least_damped_modes(s.m, s.c, s.k, o);
  ASSERT_FALSE(got.warnings.empty());
  EXPECT_NE(got.warnings.front().find("do not cover"), std::string::npos) << got.warnings.front();
  EXPECT_EQ(got.shifts, 1);
  // With gap closing allowed the same call finds the dense answer's least-damped mode.
  o.max_added_shifts = 200;
  const solve::LeastDampedModes full = solve::least_damped_modes(s.m, s.c, s.k, o);
  EXPECT_TRUE(full.warnings.empty());
  EXPECT_GT(full.shifts, 1);
  const cplx best = dense_by_real_part(s).front();
  EXPECT_LE(std::min(std::abs(full.eigenvalues(0) - best), std::abs(full.eigenvalues(0) - std::conj(best))),
            1e-8 * std::abs(best));
}

TEST(LeastDamped, LooseResidualsNameTheTolerance) {
  // Residuals of converged values are 1e-19 to 1e-15: above a tolerance of 1e-25 every one is
  // loose, and the warning names that tolerance as a number (not as std::to_string's 0.000000).
  const System s = random_chain(20, 3);
  solve::LeastDampedOptions o;
  o.count = 4;
  o.tolerance = 1e-25;
  const solve::LeastDampedModes got = solve::least_damped_modes(s.m, s.c, s.k, o);
  ASSERT_EQ(got.warnings.size(), 1u);
  EXPECT_EQ(got.warnings.front(), std::to_string(got.eigenvalues.size()) +
                                      " least-damped mode(s) have a relative residual above 1e-25");
}
