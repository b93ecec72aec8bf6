// Eigenvalue sensitivity chi^T (dF - lambda dE) psi against central differences of the
// eigenvalues of E(p) x' = F(p) x; the quadratic pencil's (sparse path) against central
// differences of its linearisation's eigenvalues.
#include <gtest/gtest.h>

#include <random>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/eigen.hpp"
#include "dynalist/solve/sweep_sensitivity.hpp"

namespace dynalist::solve {
namespace {

cplx nearest(const CVec& values, cplx target) {
  Eigen::Index best = 0;
  for (Eigen::Index k = 1; k < values.size(); ++k)
    if (std::abs(values(k) - target) < std::abs(values(best) - target)) best = k;
  return values(best);
}

Mat random_matrix(std::mt19937& gen, int n, double diag) {
  std::normal_distribution<double> d(0, 1);
  Mat m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m(i, j) = d(gen);
  m.diagonal().array() += diag;
  return m;
}

TEST(EigenvalueDerivative, RealPencilMatchesCentralDifferences) {
  std::mt19937 gen(11);
  const int n = 6;
  const Mat E0 = random_matrix(gen, n, 8), E1 = random_matrix(gen, n, 0), F0 = random_matrix(gen, n, 0),
            F1 = random_matrix(gen, n, 0);
  const double p = 0.7, h = 1e-6;
  const EigenResult r = solve_real(E0 + p * E1, F0 + p * F1, "test");
  const CMat E = (E0 + p * E1).cast<cplx>();
  const EigenResult rp = solve_real(E0 + (p + h) * E1, F0 + (p + h) * F1, "test");
  const EigenResult rm = solve_real(E0 + (p - h) * E1, F0 + (p - h) * F1, "test");
  for (int k = 0; k < n; ++k) {
    const cplx l = r.modes.eigenvalues(k);
    const cplx d = eigenvalue_derivative(E, r.modes.left.col(k), r.modes.right.col(k), l, E1.cast<cplx>(), F1.cast<cplx>());
    const cplx fd = (nearest(rp.modes.eigenvalues, l) - nearest(rm.modes.eigenvalues, l)) / (2 * h);
    EXPECT_LT(std::abs(d - fd), 1e-5 * std::abs(fd)) << k << ": " << d << " vs " << fd;
  }
}

TEST(EigenvalueDerivative, IndependentOfTheLeftVectorScaleAndComplexPencil) {
  std::mt19937 gen(5);
  const int n = 5;
  const CMat E0 = random_matrix(gen, n, 6).cast<cplx>() + cplx(0, 1) * random_matrix(gen, n, 0).cast<cplx>() * 0.1;
  const CMat F0 = random_matrix(gen, n, 0).cast<cplx>() + cplx(0, 1) * random_matrix(gen, n, 0).cast<cplx>();
  const CMat F1 = random_matrix(gen, n, 0).cast<cplx>();
  const CMat E1 = cplx(0, 1) * random_matrix(gen, n, 0).cast<cplx>();
  const double h = 1e-6;
  const EigenResult r = solve_complex(E0, F0, "test");
  const EigenResult rp = solve_complex(E0 + h * E1, F0 + h * F1, "test");
  const EigenResult rm = solve_complex(E0 - h * E1, F0 - h * F1, "test");
  for (int k = 0; k < n; ++k) {
    const cplx l = r.modes.eigenvalues(k);
    const CVec chi = r.modes.left.col(k), psi = r.modes.right.col(k);
    const cplx d = eigenvalue_derivative(E0, chi, psi, l, E1, F1);
    const cplx d2 = eigenvalue_derivative(E0, cplx(3, -2) * chi, cplx(0, 0.5) * psi, l, E1, F1);
    EXPECT_LT(std::abs(d - d2), 1e-12 * std::abs(d));
    const cplx fd = (nearest(rp.modes.eigenvalues, l) - nearest(rm.modes.eigenvalues, l)) / (2 * h);
    EXPECT_LT(std::abs(d - fd), 1e-5 * std::abs(fd)) << k;
  }
}

TEST(EigenvalueDerivative, ScalarOscillatorClosedForm) {
  // m s^2 + c s + k: d lambda / d k = -1 / (2 m lambda + c).
  const double m = 2, c = 0.3, k = 50;
  Mat E = Mat::Identity(2, 2), F = Mat::Zero(2, 2), dF = Mat::Zero(2, 2);
  E(1, 1) = m;
  F(0, 1) = 1;
  F(1, 0) = -k;
  F(1, 1) = -c;
  dF(1, 0) = -1;
  const EigenResult r = solve_real(E, F, "test");
  for (int j = 0; j < 2; ++j) {
    const cplx l = r.modes.eigenvalues(j);
    const cplx d = eigenvalue_derivative(E.cast<cplx>(), r.modes.left.col(j), r.modes.right.col(j), l,
                                         CMat::Zero(2, 2), dF.cast<cplx>());
    EXPECT_LT(std::abs(d + 1.0 / (2 * m * l + c)), 1e-12);
  }
}

// The eigenvalues and q-vectors of s^2 M + s C + K by the dense solve of its linearisation
// E = blockdiag(I, M), F = [[0, I], [-K, -C]].
EigenResult quadratic_modes(const Mat& M, const Mat& C, const Mat& K) {
  const Eigen::Index n = M.rows();
  Mat E = Mat::Identity(2 * n, 2 * n), F = Mat::Zero(2 * n, 2 * n);
  E.bottomRightCorner(n, n) = M;
  F.topRightCorner(n, n) = Mat::Identity(n, n);
  F.bottomLeftCorner(n, n) = -K;
  F.bottomRightCorner(n, n) = -C;
  return solve_real(E, F, "test");
}

TEST(QuadraticEigenvalueDerivative, NonsymmetricPencilMatchesCentralDifferences) {
  std::mt19937 gen(23);
  const int n = 5;
  const Mat M = random_matrix(gen, n, 6), C = random_matrix(gen, n, 3), K = random_matrix(gen, n, 10);
  const Mat dM = random_matrix(gen, n, 0), dC = random_matrix(gen, n, 0), dK = random_matrix(gen, n, 0);
  const double h = 1e-6;
  const EigenResult r = quadratic_modes(M, C, K);
  const EigenResult rp = quadratic_modes(M + h * dM, C + h * dC, K + h * dK);
  const EigenResult rm = quadratic_modes(M - h * dM, C - h * dC, K - h * dK);
  const SpMat sm = M.sparseView(), sc = C.sparseView(), sk = K.sparseView();
  for (Eigen::Index k = 0; k < r.modes.eigenvalues.size(); ++k) {
    const cplx l = r.modes.eigenvalues(k);
    const CVec q = r.modes.right.col(k).head(n);
    const CVec y = quadratic_left_vector(sm, sc, sk, l, q, "test");
    // A left vector: y^T P(lambda) = 0, and not the right vector (the pencil is not symmetric).
    const CMat P = (l * l) * M.cast<cplx>() + l * C.cast<cplx>() + K.cast<cplx>();
    EXPECT_LT((P.transpose() * y).norm(), 1e-10 * P.norm()) << k;
    EXPECT_LT(std::norm(cplx(y.adjoint() * q)) / q.squaredNorm(), 0.999) << k;
    const cplx d = quadratic_eigenvalue_derivative(sm, sc, y, q, l, dM.sparseView(), dC.sparseView(), dK.sparseView());
    const cplx d2 = quadratic_eigenvalue_derivative(sm, sc, cplx(0, 2) * y, cplx(-1, 1) * q, l, dM.sparseView(),
                                                    dC.sparseView(), dK.sparseView());
    EXPECT_LT(std::abs(d - d2), 1e-12 * std::abs(d)) << k;
    const cplx fd = (nearest(rp.modes.eigenvalues, l) - nearest(rm.modes.eigenvalues, l)) / (2 * h);
    EXPECT_LT(std::abs(d - fd), 1e-5 * std::abs(fd)) << k << ": " << d << " vs " << fd;
  }
}

TEST(QuadraticEigenvalueDerivative, RefusesAValueThatIsNoEigenvalue) {
  const Mat M = Mat::Identity(2, 2), C = 0.1 * Mat::Identity(2, 2);
  Mat K(2, 2);
  K << 4, 1, 0, 9;
  EXPECT_THROW(quadratic_left_vector(M.sparseView(), C.sparseView(), K.sparseView(), cplx(-0.05, 2.5),
                                     CVec::Ones(2), "test"),
               NumericalError);
}

}  // namespace
}  // namespace dynalist::solve
