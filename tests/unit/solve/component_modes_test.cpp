// Segment 1 component modes against independent truth: closed forms and the roots of
// det(K + sC + s^2 M) found by Durand-Kerner (no QR, no eigen solver involved).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/component_modes.hpp"
#include "dynalist/solve/mode_order.hpp"

using namespace dynalist;

namespace {

model::ComponentModel make_component(const Mat& m, const Mat& c, const Mat& k, int ncon = 0) {
  model::ComponentModel comp;
  comp.name = 1.0;
  comp.ncon = ncon;
  comp.nfree = static_cast<int>(m.rows()) - ncon;
  comp.nu = static_cast<int>(m.rows());
  comp.mass = m;
  comp.damping = c;
  comp.stiffness = k;
  comp.phi = Mat::Identity(m.rows(), m.rows());
  return comp;
}

// All roots of a monic polynomial of the given degree, known only by its values.
std::vector<cplx> durand_kerner(const std::function<cplx(cplx)>& p, int degree, double radius) {
  std::vector<cplx> z(static_cast<std::size_t>(degree));
  const cplx seed(0.4, 0.9);
  for (int k = 0; k < degree; ++k) z[static_cast<std::size_t>(k)] = radius * std::pow(seed, k);
  for (int iter = 0; iter < 2000; ++iter) {
    double change = 0;
    for (std::size_t k = 0; k < z.size(); ++k) {
      cplx denom(1, 0);
      for (std::size_t j = 0; j < z.size(); ++j)
        if (j != k) denom *= z[k] - z[j];
      cplx step = p(z[k]) / denom;
      z[k] -= step;
      change = std::max(change, std::abs(step) / (1 + std::abs(z[k])));
    }
    if (change < 1e-15) break;
  }
  return z;
}

// det(K + sC + s^2 M) / det(M): monic of degree 2n, evaluated by a complex LU.
std::vector<cplx> characteristic_roots(const Mat& m, const Mat& c, const Mat& k) {
  const double det_m = m.determinant();
  auto p = [&](cplx s) {
    CMat a = k.cast<cplx>() + s * c.cast<cplx>() + s * s * m.cast<cplx>();
    return a.partialPivLu().determinant() / det_m;
  };
  double radius = 1 + std::sqrt((m.inverse() * k).norm()) + (m.inverse() * c).norm();
  return durand_kerner(p, static_cast<int>(2 * m.rows()), radius);
}

// Every computed eigenvalue matches a distinct root (greedy nearest match).
void expect_same_roots(const CVec& computed, std::vector<cplx> roots, double tol) {
  ASSERT_EQ(static_cast<std::size_t>(computed.size()), roots.size());
  for (Eigen::Index i = 0; i < computed.size(); ++i) {
    auto best = std::min_element(roots.begin(), roots.end(), [&](cplx a, cplx b) {
      return std::abs(a - computed(i)) < std::abs(b - computed(i));
    });
    EXPECT_LT(std::abs(*best - computed(i)), tol * (1 + std::abs(computed(i)))) << "eigenvalue " << computed(i);
    roots.erase(best);
  }
}

void expect_invariants(const solve::ComponentModes& r, const model::ComponentModel& comp) {
  const auto& e = r.eigen;
  EXPECT_NEAR(std::abs(e.trace - e.modes.eigenvalues.sum()), 0.0, 1e-9 * (1 + std::abs(e.trace)));
  const Eigen::Index nf = comp.nfree, m = 2 * nf;
  Mat E = Mat::Identity(m, m);
  E.bottomRightCorner(nf, nf) = comp.mass.bottomRightCorner(nf, nf);
  CMat bi = e.modes.left.transpose() * E.cast<cplx>() * e.modes.right;
  EXPECT_LT((bi - CMat::Identity(m, m)).norm(), 1e-9);
  EXPECT_LT((r.u_vectors - comp.phi.cast<cplx>() * r.p_vectors).norm(), 1e-14);
  // Velocity part = lambda * displacement part (state vectors of a second-order system).
  for (Eigen::Index k = 0; k < m; ++k)
    EXPECT_LT((e.modes.right.col(k).tail(nf) - e.modes.eigenvalues(k) * e.modes.right.col(k).head(nf)).norm(), 1e-10);
}

}  // namespace

TEST(ComponentModes, OneDofDampedMatchesClosedForm) {
  Mat m(1, 1), c(1, 1), k(1, 1);
  m << 2;
  c << 0.4;
  k << 50;  // omega 5, zeta 0.02
  auto comp = make_component(m, c, k);
  auto r = solve::solve_component(comp);
  cplx expected(-0.1, -std::sqrt(25 - 0.01));
  EXPECT_NEAR(std::abs(r.eigen.modes.eigenvalues(0) - expected), 0.0, 1e-13);
  EXPECT_NEAR(std::abs(r.eigen.modes.eigenvalues(1) - std::conj(expected)), 0.0, 1e-13);
  EXPECT_TRUE(r.eigen.diagonalizes);
  expect_invariants(r, comp);
}

TEST(ComponentModes, TwoDofSymmetricMatchesCharacteristicRoots) {
  Mat m(2, 2), c(2, 2), k(2, 2);
  m << 2, 0.3, 0.3, 1;
  c << 0.5, -0.2, -0.2, 0.3;
  k << 30, -10, -10, 10;
  auto comp = make_component(m, c, k);
  auto r = solve::solve_component(comp);
  expect_same_roots(r.eigen.modes.eigenvalues, characteristic_roots(m, c, k), 1e-10);
  EXPECT_TRUE(r.eigen.diagonalizes);
  expect_invariants(r, comp);
}

TEST(ComponentModes, NonSymmetricWheelsetLikeMatchesExplicitQuartic) {
  // Lateral y and yaw psi of a wheelset on a spring: creep damping, asymmetric creep stiffness
  // (docs/theory.md): C = diag(2f/V, 2 f L0^2/V), K = [[ky, -2f], [2 f lam L0/r0, kpsi]].
  const double f = 3e6, V = 450, L0 = 2.5, lam = 0.025, r0 = 4.0 / 3.0;
  Mat m(2, 2), c(2, 2), k(2, 2);
  m << 60, 0, 0, 290;
  c << 2 * f / V, 0, 0, 2 * f * L0 * L0 / V;
  k << 5e5, -2 * f, 2 * f * lam * L0 / r0, 3e7;
  auto comp = make_component(m, c, k);
  auto r = solve::solve_component(comp);
  // det = (k11 + c11 s + m11 s^2)(k22 + c22 s + m22 s^2) - k12 k21, coefficients by hand.
  const double a4 = m(0, 0) * m(1, 1), a3 = c(0, 0) * m(1, 1) + m(0, 0) * c(1, 1);
  const double a2 = k(0, 0) * m(1, 1) + c(0, 0) * c(1, 1) + m(0, 0) * k(1, 1);
  const double a1 = k(0, 0) * c(1, 1) + c(0, 0) * k(1, 1), a0 = k(0, 0) * k(1, 1) - k(0, 1) * k(1, 0);
  auto quartic = [&](cplx s) { return (((a4 * s + a3) * s + a2) * s + a1) * s / a4 + a0 / a4; };
  expect_same_roots(r.eigen.modes.eigenvalues, durand_kerner(quartic, 4, 400), 1e-9);
  EXPECT_TRUE(r.eigen.diagonalizes);
  expect_invariants(r, comp);
}

TEST(ComponentModes, DiagonalThreeDofIsSolved) {
  // The 1976 program refused diagonal equations; each mode is an independent oscillator here.
  Vec mv(3), cv(3), kv(3);
  mv << 1, 2, 4;
  cv << 0.1, 0.4, 0.0;
  kv << 4, 50, 400;
  auto comp = make_component(mv.asDiagonal(), cv.asDiagonal(), kv.asDiagonal());
  auto r = solve::solve_component(comp);
  std::vector<cplx> roots;
  for (int i = 0; i < 3; ++i) {
    cplx disc = std::sqrt(cplx(cv(i) * cv(i) - 4 * mv(i) * kv(i), 0));
    roots.push_back((-cv(i) + disc) / (2 * mv(i)));
    roots.push_back((-cv(i) - disc) / (2 * mv(i)));
  }
  expect_same_roots(r.eigen.modes.eigenvalues, roots, 1e-12);
  EXPECT_TRUE(r.eigen.diagonalizes);
  // Each mode moves one coordinate only.
  for (int k = 0; k < 6; ++k) EXPECT_EQ(solve::principal_indices(r.u_vectors.col(k), 1)[0], k / 2);
  expect_invariants(r, comp);
}

TEST(ComponentModes, ConstrainedCoordinatesAreHeldFixed) {
  Mat m(3, 3), c(3, 3), k(3, 3);
  m << 5, 1, 0.5, 1, 2, 0.2, 0.5, 0.2, 1;
  c << 1, 0.1, 0, 0.1, 0.2, -0.05, 0, -0.05, 0.1;
  k << 100, -20, -5, -20, 40, -10, -5, -10, 30;
  auto comp = make_component(m, c, k, 1);
  comp.nu = 4;
  comp.phi = Mat::Zero(4, 3);
  comp.phi << 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 1;
  auto r = solve::solve_component(comp);
  // Eigenvalues are those of the free 2x2 partition alone.
  expect_same_roots(r.eigen.modes.eigenvalues,
                    characteristic_roots(m.bottomRightCorner(2, 2), c.bottomRightCorner(2, 2),
                                         k.bottomRightCorner(2, 2)),
                    1e-10);
  EXPECT_EQ(r.p_vectors.rows(), 3);
  EXPECT_EQ(r.p_vectors.row(0).norm(), 0.0);
  EXPECT_EQ(r.u_vectors.rows(), 4);
  expect_invariants(r, comp);
}

TEST(ComponentModes, SampleProblem4ChainMatchesCharacteristicRoots) {
  Vec mv(4);
  mv << 1, 1, .5, .3;
  Mat m = mv.asDiagonal();
  Mat k(4, 4), c(4, 4);
  k << 2, -1, 0, 0, -1, 2, -1, 0, 0, -1, 2, -1, 0, 0, -1, 1;
  c << .03, -.01, 0, 0, -.01, .02, -.01, 0, 0, -.01, .02, -.01, 0, 0, -.01, .01;
  auto comp = make_component(m, c, k);
  auto r = solve::solve_component(comp);
  expect_same_roots(r.eigen.modes.eigenvalues, characteristic_roots(m, c, k), 1e-10);
  EXPECT_TRUE(r.eigen.diagonalizes);
  EXPECT_LT(r.eigen.off_diagonal, 1e-12);
  // Lightly damped: four conjugate pairs, negative imaginary member first, exact conjugates.
  for (int p = 0; p < 4; ++p) {
    EXPECT_LT(r.eigen.modes.eigenvalues(2 * p).imag(), 0.0);
    EXPECT_EQ(r.eigen.modes.eigenvalues(2 * p + 1), std::conj(r.eigen.modes.eigenvalues(2 * p)));
  }
  // trace(D) = -trace(M^-1 C) for this first-order form.
  EXPECT_NEAR(r.eigen.trace.real(), -(m.inverse() * c).trace(), 1e-14);
  expect_invariants(r, comp);
}

TEST(ComponentModes, FreeFreeUndampedPairIsReportedNotDiagonalizing) {
  // Two unit masses joined by a spring, nothing to ground: a double zero eigenvalue (rigid body).
  Mat m = Mat::Identity(2, 2), c = Mat::Zero(2, 2), k(2, 2);
  k << 1, -1, -1, 1;
  auto comp = make_component(m, c, k);
  auto r = solve::solve_component(comp);
  EXPECT_FALSE(r.eigen.diagonalizes);
  // The elastic pair is still found: +-i sqrt(2).
  EXPECT_NEAR(std::abs(r.eigen.modes.eigenvalues(3)), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::abs(r.eigen.trace), 0.0, 1e-14);
}

TEST(ComponentModes, SingularFreeMassIsANumericalError) {
  Mat m = Mat::Zero(2, 2), c = Mat::Zero(2, 2), k = Mat::Identity(2, 2);
  m(0, 0) = 1;
  auto comp = make_component(m, c, k);
  try {
    solve::solve_component(comp);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.subject(), "component 1.00");
    EXPECT_EQ(std::string(e.what()), "singular mass matrix of the free partition");
  }
}

TEST(ComponentModes, NoFreeCoordinatesIsRejected) {
  Mat m = Mat::Identity(2, 2);
  auto comp = make_component(m, m, m, 2);
  EXPECT_THROW(solve::solve_component(comp), NumericalError);
}
