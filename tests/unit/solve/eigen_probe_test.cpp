// The orthogonality check by random probes (src/solve/eigen_probe.cpp): it reaches the exact
// product's verdict, its estimate bounds the exact measure, and it never passes a basis the exact
// check fails, down to the probes' worst case, a single wrong off-diagonal entry. White-box: the
// corrupted bases go through detail::finish_basis with a plain dense pencil.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "../../../src/solve/eigen_internal.hpp"
#include "dynalist/solve/eigen.hpp"

using namespace dynalist;
using solve::EigenBackend;
using solve::EigenOptions;
using solve::EigenResult;
using solve::OrthogonalityCheck;

namespace {

EigenOptions options(EigenBackend backend, OrthogonalityCheck check) {
  EigenOptions o;
  o.backend = backend;
  o.orthogonality_check = check;
  return o;
}

Mat random_real(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Mat::NullaryExpr(rows, cols, [&] { return u(gen); });  // filled in storage order
}

// A chain of n masses in first-order form; DOF 0 is damped hard enough for two real roots.
struct Pencil {
  Mat e, f;
};
Pencil chain(Eigen::Index n, unsigned seed) {
  const Mat noise = random_real(n, 1, seed);
  Mat m = Mat::Zero(n, n), k = Mat::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    m(i, i) = 1.5 + noise(i, 0);
    k(i, i) = 2 + 0.5 * noise(i, 0);
    if (i + 1 < n) k(i, i + 1) = k(i + 1, i) = -1;
  }
  Mat c = 0.02 * k;
  c(0, 0) += 40;
  Pencil p{Mat::Zero(2 * n, 2 * n), Mat::Zero(2 * n, 2 * n)};
  p.e.topLeftCorner(n, n).setIdentity();
  p.e.bottomRightCorner(n, n) = m;
  p.f.topRightCorner(n, n).setIdentity();
  p.f.bottomLeftCorner(n, n) = -k;
  p.f.bottomRightCorner(n, n) = -c;
  return p;
}

// E^-T and F by plain Eigen products, for finish_basis.
class DensePencil final : public solve::detail::PencilOps {
 public:
  DensePencil(CMat e, CMat f) : e_t_(e.transpose()), f_(std::move(f)) {}
  void solve_transposed(CMat& x) const override { x = e_t_.solve(x).eval(); }
  CMat f_times(const CMat& psi) const override { return f_ * psi; }
  CMat transpose_times(const CMat& a, const CMat& b) const override { return a.transpose() * b; }

 private:
  Eigen::FullPivLU<CMat> e_t_;
  CMat f_;
};

// Left eigenvectors y (y^H D = lambda y^H) back from a finished basis: chi = E^-T conj(y) / s.
CMat left_eigenvectors(const CMat& e, const CMat& chi) { return (e.transpose() * chi).conjugate(); }

struct Verdicts {
  bool probe_diagonalizes, exact_diagonalizes, probe_was_exact;
};

Verdicts check_both(const DensePencil& pencil, const EigenResult& good, const CMat& y, bool real_system) {
  Verdicts v{};
  for (OrthogonalityCheck check : {OrthogonalityCheck::probe, OrthogonalityCheck::exact}) {
    const EigenResult r = solve::detail::finish_basis(pencil, good.modes.eigenvalues, good.modes.right, y, good.trace,
                                                      real_system, "test", options(EigenBackend::eigen, check));
    if (check == OrthogonalityCheck::probe) {
      v.probe_diagonalizes = r.diagonalizes;
      v.probe_was_exact = r.off_diagonal_exact;
    } else {
      v.exact_diagonalizes = r.diagonalizes;
    }
  }
  return v;
}

// Every single wrong entry X_jk: chi_j picks up eps chi_k (y_j += eps y_k), so
// X_jk = eps lambda_k, sized to a measure of about 1e-6 (a hundred times the tolerance). A real
// mode j of a real system takes eps (y_k + conj y_k), X_jk* too: its chi must stay real.
void expect_every_wrong_entry_caught(const CMat& e, const CMat& f, const EigenResult& good, bool real_system) {
  const DensePencil pencil(e, f);
  const CMat y = left_eigenvectors(e, good.modes.left);
  const Verdicts healthy = check_both(pencil, good, y, real_system);
  EXPECT_TRUE(healthy.probe_diagonalizes && healthy.exact_diagonalizes);
  EXPECT_FALSE(healthy.probe_was_exact) << "the probes should pass a healthy basis on their own";
  const CVec& lambda = good.modes.eigenvalues;
  const Eigen::Index m = lambda.size();
  int cases = 0;
  for (Eigen::Index j = 0; j < m; ++j) {
    const bool second = real_system && j > 0 && lambda(j) == std::conj(lambda(j - 1)) && lambda(j).imag() != 0;
    if (second) continue;  // a pair's second member is rebuilt from the first
    for (Eigen::Index k = 0; k < m; ++k) {
      if (k == j) continue;
      const double size = 1e-6 * std::max(std::abs(lambda(j)), std::abs(lambda(k))) / std::abs(lambda(k));
      CMat bad = y;
      // A real system's real mode keeps a real left vector (the check relies on chi_i* = conj(chi_i)).
      const bool keep_real = real_system && lambda(j).imag() == 0 && lambda(k).imag() != 0;
      bad.col(j) += size * (keep_real ? CVec(y.col(k) + y.col(k).conjugate()) : CVec(y.col(k)));
      const Verdicts v = check_both(pencil, good, bad, real_system);
      EXPECT_FALSE(v.exact_diagonalizes) << "entry " << j << ", " << k;
      EXPECT_FALSE(v.probe_diagonalizes) << "the probes passed a wrong entry " << j << ", " << k;
      EXPECT_TRUE(v.probe_was_exact) << "entry " << j << ", " << k;
      ++cases;
    }
  }
  EXPECT_GT(cases, m);
}

}  // namespace

TEST(OrthogonalityProbe, ReachesTheExactVerdictAndBoundsTheMeasure) {
  int probed = 0;
  for (Eigen::Index n : {2, 6, 15, 40}) {
    for (EigenBackend backend : {EigenBackend::eigen, EigenBackend::lapack}) {
      const Pencil p = chain(n, static_cast<unsigned>(n));
      const EigenResult fast = solve::solve_real(p.e, p.f, "t", options(backend, OrthogonalityCheck::probe));
      const EigenResult exact = solve::solve_real(p.e, p.f, "t", options(backend, OrthogonalityCheck::exact));
      CMat ce = (random_real(n, n, 7) + 3.0 * Mat::Identity(n, n)).cast<cplx>();
      ce.imag() = random_real(n, n, 8);
      const CMat cf = random_real(n, n, 9).cast<cplx>() * cplx(1, -2);
      const EigenResult cfast = solve::solve_complex(ce, cf, "t", options(backend, OrthogonalityCheck::probe));
      const EigenResult cexact = solve::solve_complex(ce, cf, "t", options(backend, OrthogonalityCheck::exact));
      for (const auto& [a, b] : {std::pair{&fast, &exact}, std::pair{&cfast, &cexact}}) {
        EXPECT_EQ(a->diagonalizes, b->diagonalizes) << "n = " << n;
        EXPECT_TRUE(b->off_diagonal_exact);
        EXPECT_EQ(a->modes.left, b->modes.left);  // the check decides nothing else
        if (a->off_diagonal_exact) {
          EXPECT_EQ(a->off_diagonal, b->off_diagonal);
          continue;
        }
        ++probed;
        EXPECT_EQ(a->diagonalized.size(), 0);
        EXPECT_LE(a->off_diagonal, solve::detail::kProbeLimit * EigenOptions{}.orthogonality_tolerance);
        // The estimate is of ||A||_F, which bounds the measure; a factor 10 below it is a
        // (3e-4)^3-probability event for six real probes.
        EXPECT_LE(b->off_diagonal, 10 * a->off_diagonal) << "n = " << n;
      }
    }
  }
  EXPECT_GE(probed, 12);
}

TEST(OrthogonalityProbe, NeverPassesAWrongEntryOfARealBasis) {
  const Pencil p = chain(6, 3);
  const EigenResult good = solve::solve_real(p.e, p.f, "t", options(EigenBackend::eigen, OrthogonalityCheck::exact));
  ASSERT_TRUE(good.diagonalizes);
  int real_modes = 0;
  for (Eigen::Index k = 0; k < good.modes.eigenvalues.size(); ++k) real_modes += good.modes.eigenvalues(k).imag() == 0;
  EXPECT_EQ(real_modes, 2);  // both branches of the real form: pairs and real modes
  expect_every_wrong_entry_caught(p.e.cast<cplx>(), p.f.cast<cplx>(), good, true);
}

TEST(OrthogonalityProbe, NeverPassesAWrongEntryOfAComplexBasis) {
  const Eigen::Index n = 9;
  CMat e = (random_real(n, n, 11) + 3.0 * Mat::Identity(n, n)).cast<cplx>();
  e.imag() = random_real(n, n, 12);
  const CMat f = random_real(n, n, 13).cast<cplx>() + cplx(0, 1) * random_real(n, n, 14).cast<cplx>();
  const EigenResult good = solve::solve_complex(e, f, "t", options(EigenBackend::eigen, OrthogonalityCheck::exact));
  ASSERT_TRUE(good.diagonalizes);
  expect_every_wrong_entry_caught(e, f, good, false);
}

// A zero eigenvalue with a zero largest one leaves no scale: the exact product judges.
TEST(OrthogonalityProbe, AllZeroEigenvaluesGoToTheExactCheck) {
  const Mat e = Mat::Identity(2, 2), f = Mat::Zero(2, 2);
  const EigenResult r = solve::solve_real(e, f, "t", options(EigenBackend::eigen, OrthogonalityCheck::probe));
  EXPECT_TRUE(r.off_diagonal_exact);
  EXPECT_EQ(r.diagonalized.rows(), 2);
}
