// The two dense eigen backends (Eigen below the crossover, LAPACK dgeev/zgeev above) give the
// same modes: eigenvalues, biorthogonality, trace, ordering, exact pairs; dispatch and failures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/eigen.hpp"

using namespace dynalist;
using solve::EigenBackend;
using solve::EigenOptions;
using solve::EigenResult;

namespace {

Mat random_real(Eigen::Index n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat a(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) a(i, j) = u(gen);
  return a;
}

CMat random_complex(Eigen::Index n, unsigned seed) {
  CMat a(n, n);
  a.real() = random_real(n, seed);
  a.imag() = random_real(n, seed + 1000);
  return a;
}

// A well-conditioned E (diagonally dominant) so E^-1 F is an ordinary random matrix.
template <class M>
M regular_e(const M& noise) {
  const Eigen::Index n = noise.rows();
  return M::Identity(n, n) * static_cast<double>(n) + noise;
}

EigenOptions with(EigenBackend b) {
  EigenOptions o;
  o.backend = b;
  return o;
}

// Invariants every result must show, whichever backend ran.
void expect_invariants(const EigenResult& r, const CMat& E, const CMat& F) {
  const Eigen::Index m = r.modes.eigenvalues.size();
  ASSERT_EQ(m, E.rows());
  EXPECT_NEAR(std::abs(r.trace - r.modes.eigenvalues.sum()), 0.0, 1e-10 * (1 + r.modes.eigenvalues.cwiseAbs().sum()));
  const CMat bi = r.modes.left.transpose() * E * r.modes.right;
  EXPECT_LT((bi - CMat::Identity(m, m)).cwiseAbs().maxCoeff(), 1e-9);
  const CMat lam = r.modes.eigenvalues.asDiagonal();
  EXPECT_LT((F * r.modes.right - E * r.modes.right * lam).norm(), 1e-10 * F.norm() * std::sqrt(double(m)));
  for (Eigen::Index k = 0; k < m; ++k) EXPECT_NEAR(r.modes.right.col(k).norm(), 1.0, 1e-12);
  for (Eigen::Index k = 1; k < m; ++k)
    EXPECT_LE(std::abs(r.modes.eigenvalues(k - 1)), std::abs(r.modes.eigenvalues(k)) * (1 + 1e-10));
  EXPECT_TRUE(r.diagonalizes) << "off-diagonal " << r.off_diagonal;
  // chi^T F psi is diagonal Lambda (formed here independently); the result holds it only when it is not.
  const CMat check = r.modes.left.transpose() * F * r.modes.right;
  EXPECT_LT((check.diagonal() - r.modes.eigenvalues).norm(), 1e-9 * (1 + r.modes.eigenvalues.norm()));
  EXPECT_EQ(r.diagonalized.size(), 0);
  EXPECT_LE(r.off_diagonal, solve::kOrthogonalityTolerance);
}

void expect_same_values(const EigenResult& a, const EigenResult& b) {
  ASSERT_EQ(a.modes.eigenvalues.size(), b.modes.eigenvalues.size());
  for (Eigen::Index k = 0; k < a.modes.eigenvalues.size(); ++k) {
    const cplx x = a.modes.eigenvalues(k), y = b.modes.eigenvalues(k);
    EXPECT_LE(std::abs(x - y), 1e-9 * std::abs(x)) << "mode " << k << ": " << x << " vs " << y;
  }
}

class RealBackends : public ::testing::TestWithParam<int> {};
class ComplexBackends : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(RealBackends, LapackAndEigenAgreeOnRandomPencils) {
  const int n = GetParam();
  const Mat E = regular_e(random_real(n, 11u + unsigned(n)));
  const Mat F = random_real(n, 23u + unsigned(n)) * 5.0;
  const EigenResult e = solve::solve_real(E, F, "test", with(EigenBackend::eigen));
  const EigenResult l = solve::solve_real(E, F, "test", with(EigenBackend::lapack));
  EXPECT_EQ(e.used, EigenBackend::eigen);
  EXPECT_EQ(l.used, EigenBackend::lapack);
  expect_invariants(e, E.cast<cplx>(), F.cast<cplx>());
  expect_invariants(l, E.cast<cplx>(), F.cast<cplx>());
  expect_same_values(e, l);
  // A real D: real trace, and every complex eigenvalue an exact conjugate pair, negative first.
  EXPECT_EQ(l.trace.imag(), 0.0);
  for (Eigen::Index k = 0; k < n; ++k) {
    const cplx v = l.modes.eigenvalues(k);
    if (v.imag() == 0) continue;
    ASSERT_LT(v.imag(), 0) << "mode " << k;
    ASSERT_LT(k + 1, n);
    EXPECT_EQ(l.modes.eigenvalues(k + 1), std::conj(v));
    EXPECT_EQ(l.modes.right.col(k + 1), l.modes.right.col(k).conjugate());
    EXPECT_EQ(l.modes.left.col(k + 1), l.modes.left.col(k).conjugate());
    ++k;
  }
  // The two condition estimates measure the same 1-norm quantity of psi (phases differ, and
  // they are estimates): within a factor 10.
  EXPECT_GT(l.condition, e.condition / 10);
  EXPECT_LT(l.condition, e.condition * 10);
}

TEST_P(ComplexBackends, LapackAndEigenAgreeOnRandomPencils) {
  const int n = GetParam();
  const CMat E = regular_e(random_complex(n, 31u + unsigned(n)));
  const CMat F = random_complex(n, 47u + unsigned(n)) * 5.0;
  const EigenResult e = solve::solve_complex(E, F, "test", with(EigenBackend::eigen));
  const EigenResult l = solve::solve_complex(E, F, "test", with(EigenBackend::lapack));
  EXPECT_EQ(e.used, EigenBackend::eigen);
  EXPECT_EQ(l.used, EigenBackend::lapack);
  expect_invariants(e, E, F);
  expect_invariants(l, E, F);
  expect_same_values(e, l);
  EXPECT_GT(l.condition, e.condition / 10);
  EXPECT_LT(l.condition, e.condition * 10);
}

INSTANTIATE_TEST_SUITE_P(Sizes, RealBackends, ::testing::Values(1, 2, 7, 40, 121, 260));
INSTANTIATE_TEST_SUITE_P(Sizes, ComplexBackends, ::testing::Values(1, 3, 8, 40, 130));

TEST(EigenDispatch, AutomaticSwitchesToLapackAtTheCrossoverAndRecordsBoth) {
  const EigenOptions automatic;
  for (int n : {solve::kLapackFromReal - 1, solve::kLapackFromReal}) {
    const Mat E = regular_e(random_real(n, 5));
    const Mat F = random_real(n, 6);
    const EigenResult r = solve::solve_real(E, F, "test", automatic);
    EXPECT_EQ(r.requested, EigenBackend::automatic);
    EXPECT_EQ(r.used, n >= solve::kLapackFromReal ? EigenBackend::lapack : EigenBackend::eigen) << n;
  }
  for (int n : {solve::kLapackFromComplex - 1, solve::kLapackFromComplex}) {
    const CMat E = regular_e(random_complex(n, 7));
    const CMat F = random_complex(n, 8);
    const EigenResult r = solve::solve_complex(E, F, "test", automatic);
    EXPECT_EQ(r.used, n >= solve::kLapackFromComplex ? EigenBackend::lapack : EigenBackend::eigen) << n;
  }
  const EigenResult forced = solve::solve_real(Mat::Identity(4, 4), random_real(4, 9), "test", with(EigenBackend::lapack));
  EXPECT_EQ(forced.requested, EigenBackend::lapack);
  EXPECT_EQ(forced.used, EigenBackend::lapack);
  EXPECT_EQ(solve::choose_backend(10, true, EigenBackend::lapack), EigenBackend::lapack);
  EXPECT_EQ(solve::choose_backend(100000, false, EigenBackend::eigen), EigenBackend::eigen);
  EXPECT_STREQ(solve::backend_name(forced.used), "lapack");
}

TEST(EigenLapack, SingularEIsReported) {
  Mat E = Mat::Identity(6, 6);
  E(3, 3) = 0;
  const Mat F = random_real(6, 9);
  EXPECT_THROW(solve::solve_real(E, F, "x", with(EigenBackend::lapack)), NumericalError);
  EXPECT_THROW(solve::solve_complex(E.cast<cplx>(), F.cast<cplx>(), "x", with(EigenBackend::lapack)), NumericalError);
  Mat rank_deficient = random_real(6, 10);
  rank_deficient.col(5) = rank_deficient.col(0) + rank_deficient.col(1);  // singular up to rounding
  try {
    solve::solve_real(rank_deficient, F, "component 2.00", with(EigenBackend::lapack));
    FAIL() << "no NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.subject(), "component 2.00");
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos);
  }
}

TEST(EigenLapack, DefectiveMatrixDoesNotDiagonalizeOnEitherPath) {
  // Free-free rigid body: p'' = 0 twice (a Jordan block at 0) beside an oscillator.
  Mat E = Mat::Identity(4, 4), F = Mat::Zero(4, 4);
  F(0, 2) = 1;   // p1' = v1
  F(1, 3) = 1;   // p2' = v2
  F(3, 1) = -4;  // v2' = -4 p2
  for (EigenBackend b : {EigenBackend::eigen, EigenBackend::lapack}) {
    const EigenResult r = solve::solve_real(E, F, "t", with(b));
    EXPECT_FALSE(r.diagonalizes) << solve::backend_name(r.used);
    EXPECT_FALSE(r.warnings.empty()) << solve::backend_name(r.used);  // ill-conditioned eigenvector matrix
  }
}

// The check X = chi^T F psi is kept only for a basis that does not diagonalize (and only when asked);
// it is formed by blocks of columns. Kept, it is the product formed here, and its measure is the one
// reported. A Jordan block at 0 beside 70 damped oscillators, interleaved, and in the first-order
// form E = blockdiag(I, M), F = [0 I; -K -C] (whose F psi the LAPACK backend forms from psi's rows
// and F's last rows; the Eigen backend multiplies). Both F are sparse enough for the LAPACK backend's
// sparse F psi. X is formed in the check's first pass when psi is singular to working precision
// (known before the check) and in a second pass when only the check's measure finds the basis
// not diagonal: the Eigen backend's real psi here, invertible at cond_1 about 5e12.
TEST(EigenResult, CheckMatrixIsKeptWhenTheBasisDoesNotDiagonalize) {
  const int oscillators = 70, n = 4 + 2 * oscillators, h = n / 2;
  Mat interleaved = Mat::Zero(n, n);
  interleaved(0, 2) = 1;
  interleaved(1, 3) = 1;
  interleaved(3, 1) = -4;
  for (int k = 0; k < oscillators; ++k) {
    const int p = 4 + 2 * k;
    interleaved(p, p + 1) = 1;
    interleaved(p + 1, p) = -(1.0 + k);
    interleaved(p + 1, p + 1) = -0.1;
  }
  Mat mass = Mat::Identity(n, n), first_order = Mat::Zero(n, n);
  first_order.topRightCorner(h, h) = Mat::Identity(h, h);
  for (int k = 1; k < h; ++k) {  // coordinate 0 free: the Jordan block
    mass(h + k, h + k) = 1.0 + 0.01 * k;
    first_order(h + k, k) = -(1.0 + k);
    first_order(h + k, h + k) = -0.1;
  }
  const auto measure = [](const EigenResult& r) {
    const Vec magnitude = r.modes.eigenvalues.cwiseAbs();
    const double floor = solve::kOrthogonalityTolerance * magnitude.maxCoeff();
    double worst = 0;
    for (Eigen::Index j = 0; j < r.diagonalized.cols(); ++j)
      for (Eigen::Index i = 0; i < r.diagonalized.rows(); ++i)
        if (i != j && r.diagonalized(i, j) != cplx(0, 0))
          worst = std::max(worst, std::abs(r.diagonalized(i, j)) / std::max({magnitude(i), magnitude(j), floor}));
    return worst;
  };
  const auto expect_kept = [&](const Mat& E, const Mat& F, EigenBackend b) {
    const EigenResult real = solve::solve_real(E, F, "t", with(b));
    const EigenResult complex = solve::solve_complex(E.cast<cplx>(), F.cast<cplx>(), "t", with(b));
    if (b == EigenBackend::eigen && E.isIdentity(0.0)) {
      EXPECT_LT(real.condition, 1.0 / (n * std::numeric_limits<double>::epsilon()));  // the second pass
    }
    for (const EigenResult* r : {&real, &complex}) {
      ASSERT_FALSE(r->diagonalizes) << solve::backend_name(b);
      ASSERT_EQ(r->diagonalized.rows(), n);
      ASSERT_EQ(r->diagonalized.cols(), n);
      const CMat check = r->modes.left.transpose() * F.cast<cplx>() * r->modes.right;
      EXPECT_LT((r->diagonalized - check).norm(), 1e-9 * (1 + check.norm())) << solve::backend_name(b);
      EXPECT_EQ(r->off_diagonal, measure(*r)) << solve::backend_name(b);
    }
    // Not kept when asked not to: the same measure without the matrix.
    EigenOptions measure_only = with(b);
    measure_only.keep_check = false;
    const EigenResult bare = solve::solve_real(E, F, "t", measure_only);
    EXPECT_FALSE(bare.diagonalizes);
    EXPECT_EQ(bare.diagonalized.size(), 0);
    EXPECT_EQ(bare.off_diagonal, real.off_diagonal) << solve::backend_name(b);
  };
  for (EigenBackend b : {EigenBackend::eigen, EigenBackend::lapack}) expect_kept(Mat::Identity(n, n), interleaved, b);
  expect_kept(mass, first_order, EigenBackend::lapack);
}

// Without the Schur form kept, the LAPACK solve forms its right vectors in place of Q: the same bits.
TEST(EigenLapack, KeepingTheSchurFormChangesNoResult) {
  const int n = 40;
  Mat E = Mat::Identity(n, n), F(n, n);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) F(r, c) = u(gen);
  EigenOptions bare = with(EigenBackend::lapack), kept = bare;
  kept.keep_schur = true;
  const EigenResult a = solve::solve_real(E, F, "t", bare), b = solve::solve_real(E, F, "t", kept);
  EXPECT_FALSE(a.schur);
  ASSERT_TRUE(b.schur);
  EXPECT_EQ(b.schur->t.rows(), n);
  EXPECT_EQ(a.modes.eigenvalues, b.modes.eigenvalues);
  EXPECT_EQ(a.modes.right, b.modes.right);
  EXPECT_EQ(a.modes.left, b.modes.left);
  EXPECT_EQ(a.conditions, b.conditions);
  EXPECT_EQ(a.off_diagonal, b.off_diagonal);
}

// Two free masses joined by a 1e-12 spring (tests/bad/numerical/ill_conditioned_modes.dat): the
// rigid-body Jordan block at 0 splits by rounding, and the Eigen path's psi^-1 can look modestly
// conditioned (7e5 here) while the basis fails its check. The automatic solve redoes it by LAPACK,
// whose left vectors do not come from psi^-1, and the warning names the condition.
TEST(EigenDispatch, AutomaticRedoesAFailedEigenBasisByLapack) {
  Mat E = Mat::Identity(4, 4), F = Mat::Zero(4, 4);
  F.topRightCorner(2, 2).setIdentity();
  F.bottomLeftCorner(2, 2) << -1e-12, 1e-12, 1e-12, -1e-12;
  const EigenResult forced = solve::solve_real(E, F, "t", with(EigenBackend::eigen));
  EXPECT_EQ(forced.used, EigenBackend::eigen);
  EXPECT_FALSE(forced.diagonalizes);
  const EigenResult automatic = solve::solve_real(E, F, "t", EigenOptions{});
  EXPECT_EQ(automatic.used, EigenBackend::lapack);
  EXPECT_EQ(automatic.requested, EigenBackend::automatic);
  EXPECT_FALSE(automatic.diagonalizes);
  EXPECT_GT(automatic.condition, 1e10);
  ASSERT_FALSE(automatic.warnings.empty());
  EXPECT_NE(automatic.warnings[0].find("ill-conditioned"), std::string::npos);
}

TEST(EigenLapack, DampedOscillatorMatchesClosedForm) {
  // m p'' + c p' + k p = 0: lambda = -c/2m -+ i sqrt(k/m - (c/2m)^2), negative-imaginary first.
  Mat E(2, 2), F(2, 2);
  E << 1, 0, 0, 2.0;
  F << 0, 1, -8.0, -0.4;
  const EigenResult r = solve::solve_real(E, F, "t", with(EigenBackend::lapack));
  const double sigma = -0.1, omega = std::sqrt(4.0 - 0.01);
  EXPECT_NEAR(r.modes.eigenvalues(0).real(), sigma, 1e-14);
  EXPECT_NEAR(r.modes.eigenvalues(0).imag(), -omega, 1e-14);
  EXPECT_EQ(r.modes.eigenvalues(1), std::conj(r.modes.eigenvalues(0)));
}

namespace {

// The first-order form E = blockdiag(I, M), F = [[0, I], [-K, -C]] of a random damped system.
void first_order(Eigen::Index n, unsigned seed, Mat& e, Mat& f) {
  const Mat m = regular_e(Mat(0.1 * random_real(n, seed))), k = random_real(n, seed + 1) * 10.0,
            c = random_real(n, seed + 2);
  e = Mat::Zero(2 * n, 2 * n);
  f = Mat::Zero(2 * n, 2 * n);
  e.topLeftCorner(n, n).setIdentity();
  e.bottomRightCorner(n, n) = m;
  f.topRightCorner(n, n).setIdentity();
  f.bottomLeftCorner(n, n) = -k;
  f.bottomRightCorner(n, n) = -c;
}

}  // namespace

// The LAPACK path factors only M when E = blockdiag(I, M); perturbing E's identity block by one ulp
// forces the full factorisation, and both give the same modes and a condition number that is
// cond_1(psi) = ||psi||_1 ||psi^-1||_1 exactly (here checked against an explicit inverse).
TEST(EigenLapack, BlockIdentityEAndExactConditionNumber) {
  Mat e, f;
  first_order(70, 11, e, f);
  const EigenResult block = solve_real(e, f, "test", with(EigenBackend::lapack));
  Mat e_full = e;
  e_full(0, 0) = std::nextafter(1.0, 2.0);
  const EigenResult full = solve_real(e_full, f, "test", with(EigenBackend::lapack));
  expect_invariants(block, e.cast<cplx>(), f.cast<cplx>());
  expect_same_values(block, full);
  const CMat& psi = block.modes.right;
  const double exact = psi.cwiseAbs().colwise().sum().maxCoeff() * psi.inverse().cwiseAbs().colwise().sum().maxCoeff();
  EXPECT_NEAR(block.condition, exact, 1e-8 * exact);
  EXPECT_GT(block.condition, 1.0);
}

