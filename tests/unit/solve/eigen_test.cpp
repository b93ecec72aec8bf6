// The eigen core: closed-form roots, invariants (trace, biorthogonality), failures.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dynalist/core/error.hpp"
#include "../../../src/solve/eigen_internal.hpp"
#include "dynalist/solve/eigen.hpp"

using namespace dynalist;
using solve::EigenResult;

namespace {

// One-DOF oscillator m p'' + c p' + k p = 0 in the first-order form of docs/theory.md.
EigenResult oscillator(double m, double c, double k) {
  Mat E(2, 2), F(2, 2);
  E << 1, 0, 0, m;
  F << 0, 1, -k, -c;
  return solve::solve_real(E, F, "test");
}

Mat random_matrix(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = u(gen);
  return a;
}

void expect_invariants(const EigenResult& r, const CMat& E, const CMat& F) {
  const auto m = r.modes.eigenvalues.size();
  // trace(D) = sum of eigenvalues (similar matrices).
  EXPECT_NEAR(std::abs(r.trace - r.modes.eigenvalues.sum()), 0.0, 1e-10 * (1 + std::abs(r.trace)));
  // chi^T E psi = I.
  CMat bi = r.modes.left.transpose() * E * r.modes.right;
  EXPECT_LT((bi - CMat::Identity(m, m)).norm(), 1e-10);
  // Right and left eigen-equations: F psi = E psi Lambda, chi^T F = Lambda chi^T E.
  CMat lam = r.modes.eigenvalues.asDiagonal();
  EXPECT_LT((F * r.modes.right - E * r.modes.right * lam).norm(), 1e-10 * (1 + F.norm()));
  EXPECT_LT((r.modes.left.transpose() * F - lam * r.modes.left.transpose() * E).norm(),
            1e-9 * (1 + F.norm()) * r.modes.left.norm());
  // Ordering: |lambda| never decreases.
  for (Eigen::Index k = 1; k < m; ++k)
    EXPECT_LE(std::abs(r.modes.eigenvalues(k - 1)), std::abs(r.modes.eigenvalues(k)) * (1 + 1e-10));
}

}  // namespace

TEST(SolveReal, UndampedOscillatorHasRootsPlusMinusIOmega) {
  EigenResult r = oscillator(2.0, 0.0, 8.0);  // omega = 2
  ASSERT_EQ(r.modes.eigenvalues.size(), 2);
  EXPECT_NEAR(r.modes.eigenvalues(0).real(), 0.0, 1e-14);
  EXPECT_NEAR(r.modes.eigenvalues(0).imag(), -2.0, 1e-14);  // negative-imaginary member first
  EXPECT_EQ(r.modes.eigenvalues(1), std::conj(r.modes.eigenvalues(0)));
  EXPECT_TRUE(r.diagonalizes);
}

TEST(SolveReal, DampedOscillatorMatchesClosedForm) {
  const double m = 3.0, k = 27.0, zeta = 0.05;
  const double w = std::sqrt(k / m), c = 2 * zeta * w * m;
  EigenResult r = oscillator(m, c, k);
  cplx expected(-zeta * w, -w * std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(std::abs(r.modes.eigenvalues(0) - expected), 0.0, 1e-13);
  EXPECT_NEAR(std::abs(r.modes.eigenvalues(1) - std::conj(expected)), 0.0, 1e-13);
  EXPECT_NEAR(r.trace.real(), -c / m, 1e-14);
  EXPECT_EQ(r.trace.imag(), 0.0);
  // The pair's vectors are exact conjugates.
  EXPECT_EQ(r.modes.right.col(1), r.modes.right.col(0).conjugate());
  EXPECT_EQ(r.modes.left.col(1), r.modes.left.col(0).conjugate());
}

// Two unit masses in a chain (ground - k - m1 - k - m2) with stiffness-proportional damping
// C = a K: omega^2 = k (3 -+ sqrt 5) / 2 and lambda^2 + a omega^2 lambda + omega^2 = 0 per mode,
// on both backends, real and complex, with chi^T E psi = I and the exact check diagonal.
TEST(SolveReal, TwoDofChainMatchesClosedFormOnBothBackends) {
  const double k = 5.0, a = 0.02;
  Mat K(2, 2);
  K << 2 * k, -k, -k, k;
  Mat E = Mat::Identity(4, 4), F = Mat::Zero(4, 4);
  F.topRightCorner(2, 2).setIdentity();
  F.bottomLeftCorner(2, 2) = -K;
  F.bottomRightCorner(2, 2) = -a * K;
  std::vector<cplx> expected;
  for (double w2 : {k * (3 - std::sqrt(5.0)) / 2, k * (3 + std::sqrt(5.0)) / 2}) {
    const double re = -a * w2 / 2, im = std::sqrt(w2 - re * re);
    expected.push_back({re, -im});  // negative-imaginary member first, the slower mode first
    expected.push_back({re, im});
  }
  for (solve::EigenBackend b : {solve::EigenBackend::eigen, solve::EigenBackend::lapack}) {
    SCOPED_TRACE(solve::backend_name(b));
    solve::EigenOptions o;
    o.backend = b;
    const EigenResult real = solve::solve_real(E, F, "test", o);
    const EigenResult complex = solve::solve_complex(E.cast<cplx>(), F.cast<cplx>(), "test", o);
    for (const EigenResult* r : {&real, &complex}) {
      EXPECT_EQ(r->used, b);
      ASSERT_EQ(r->modes.eigenvalues.size(), 4);
      for (Eigen::Index j = 0; j < 4; ++j)
        EXPECT_NEAR(std::abs(r->modes.eigenvalues(j) - expected[static_cast<std::size_t>(j)]), 0.0, 1e-13) << j;
      EXPECT_NEAR(r->trace.real(), -a * K.trace(), 1e-14);
      expect_invariants(*r, E.cast<cplx>(), F.cast<cplx>());
      EXPECT_TRUE(r->diagonalizes);
      EXPECT_LT(r->off_diagonal, 1e-13);
      EXPECT_EQ(r->diagonalized.size(), 0);  // formed only for a basis that does not diagonalize
    }
  }
}

TEST(SolveReal, OverdampedOscillatorHasTwoRealRootsBySize) {
  const double m = 1.0, c = 5.0, k = 4.0;  // roots -1 and -4
  EigenResult r = oscillator(m, c, k);
  EXPECT_NEAR(r.modes.eigenvalues(0).real(), -1.0, 1e-13);
  EXPECT_NEAR(r.modes.eigenvalues(1).real(), -4.0, 1e-13);
  EXPECT_EQ(r.modes.eigenvalues(0).imag(), 0.0);
  EXPECT_TRUE(r.diagonalizes);
}

TEST(SolveReal, RandomNonSymmetricPencilSatisfiesInvariants) {
  const int n = 8;
  Mat E = random_matrix(n, 1) + 4 * Mat::Identity(n, n);
  Mat F = random_matrix(n, 2) * 10;
  EigenResult r = solve::solve_real(E, F, "test");
  expect_invariants(r, E.cast<cplx>(), F.cast<cplx>());
  EXPECT_TRUE(r.diagonalizes);
  EXPECT_LT(r.off_diagonal, 1e-12);
  EXPECT_NEAR(std::abs(r.trace - cplx((E.inverse() * F).trace(), 0)), 0.0, 1e-10);
  EXPECT_EQ(r.trace.imag(), 0.0);
  EXPECT_GE(r.condition, 1.0);
}

// A real system's packed vectors (a pair's v_j +- i v_{j+1} in two real columns): their complex
// columns, and chi^T F psi from the real product of the packed columns against the complex product
// of the complex columns, entry by entry, for real modes and pairs in either order of their members.
TEST(PackedVectors, CheckFromTheRealProductEqualsTheComplexProduct) {
  CVec values(7);
  values << cplx(-1, 0), cplx(-0.5, -2), cplx(-0.5, 2), cplx(3, 0), cplx(0.25, 4), cplx(0.25, -4), cplx(-2, 0);
  const Mat chi = random_matrix(9, 7).leftCols(7), psi = random_matrix(9, 8).leftCols(7), F = random_matrix(9, 9);
  const auto complex_columns = [](const Mat& p) {
    const cplx i(0, 1);
    CMat c(p.rows(), p.cols());
    c.col(0) = p.col(0).cast<cplx>();
    c.col(1) = p.col(1).cast<cplx>() + i * p.col(2).cast<cplx>();
    c.col(2) = c.col(1).conjugate();
    c.col(3) = p.col(3).cast<cplx>();
    c.col(4) = p.col(4).cast<cplx>() + i * p.col(5).cast<cplx>();
    c.col(5) = c.col(4).conjugate();
    c.col(6) = p.col(6).cast<cplx>();
    return c;
  };
  EXPECT_EQ(solve::unpack_vectors(chi, values), complex_columns(chi));
  const CMat expected = complex_columns(chi).transpose() * F.cast<cplx>() * complex_columns(psi);
  CMat x(7, 7);  // two blocks of columns, as the solve forms it for a large system
  solve::detail::unpack_check(chi.transpose() * F * psi.leftCols(3), values, 0, x.leftCols(3));
  solve::detail::unpack_check(chi.transpose() * F * psi.rightCols(4), values, 3, x.rightCols(4));
  EXPECT_LT((x - expected).cwiseAbs().maxCoeff(), 1e-13 * expected.cwiseAbs().maxCoeff());
}

TEST(SolveComplex, RandomComplexPencilSatisfiesInvariants) {
  const int n = 7;
  CMat E = (random_matrix(n, 3) + 5 * Mat::Identity(n, n)).cast<cplx>() + cplx(0, 1) * random_matrix(n, 4);
  CMat F = random_matrix(n, 5).cast<cplx>() * cplx(2, -1) + cplx(0, 3) * random_matrix(n, 6);
  EigenResult r = solve::solve_complex(E, F, "test");
  expect_invariants(r, E, F);
  EXPECT_TRUE(r.diagonalizes);
  // Ties in |lambda| aside, the diagonal of chi^T F psi is the eigenvalues.
  const CMat check = r.modes.left.transpose() * F * r.modes.right;
  EXPECT_LT((check.diagonal() - r.modes.eigenvalues).norm(), 1e-10);
}

TEST(SolveReal, SingularEIsANumericalError) {
  Mat E = Mat::Identity(2, 2);
  E(1, 1) = 0;
  Mat F = Mat::Identity(2, 2);
  EXPECT_THROW(solve::solve_real(E, F, "component 1.00"), NumericalError);
  try {
    solve::solve_real(E, F, "component 1.00");
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.subject(), "component 1.00");
  }
}

TEST(SolveReal, DefectiveMatrixDoesNotDiagonalize) {
  // Jordan block: D = [[0, 1], [0, 0]] (a free mass without springs).
  EigenResult r = oscillator(1.0, 0.0, 0.0);
  EXPECT_FALSE(r.diagonalizes);
  EXPECT_GT(r.condition, 1e10);
  EXPECT_FALSE(r.warnings.empty());
  EXPECT_EQ(r.diagonalized.rows(), 2);
}

TEST(SolveReal, NonFiniteInputIsANumericalError) {
  Mat E = Mat::Identity(2, 2), F = Mat::Identity(2, 2);
  F(0, 1) = std::nan("");
  EXPECT_THROW(solve::solve_real(E, F, "x"), NumericalError);
}
