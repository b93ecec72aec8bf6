// Eigenvalue sensitivity (sweep_sensitivity.hpp).
#include "dynalist/solve/sweep_sensitivity.hpp"

#include <cmath>
#include <limits>

#include "dynalist/core/error.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/solve/sparse_direct.hpp"

namespace dynalist::solve {

cplx eigenvalue_derivative(const CMat& E, const CVec& chi, const CVec& psi, cplx lambda, const CMat& dE,
                           const CMat& dF) {
  // Unconjugated transpose: chi is a left eigenvector of the pencil, chi^T F = lambda chi^T E.
  const cplx norm = chi.transpose() * E * psi;
  if (std::abs(norm) == 0.0) throw NumericalError("sensitivity", "left and right eigenvectors are E-orthogonal (defective eigenvalue)");
  const cplx num = chi.transpose() * (dF - lambda * dE) * psi;
  return num / norm;
}

namespace {

// y^T (a M + b C + c K) x without forming the sum.
cplx form(const SpMat& M, const SpMat& C, const SpMat& K, cplx a, cplx b, cplx c, const CVec& y, const CVec& x) {
  cplx s{0, 0};
  if (a != cplx(0, 0)) s += a * cplx(y.transpose() * (M.cast<cplx>() * x));
  if (b != cplx(0, 0)) s += b * cplx(y.transpose() * (C.cast<cplx>() * x));
  if (c != cplx(0, 0)) s += c * cplx(y.transpose() * (K.cast<cplx>() * x));
  return s;
}

}  // namespace

CVec quadratic_left_vector(const SpMat& M, const SpMat& C, const SpMat& K, cplx lambda, const CVec& q,
                           const std::string& subject) {
  const Eigen::Index n = M.rows();
  if (n == 0 || q.size() != n) throw NumericalError(subject, "left vector: the pencil and the right vector do not match");
  const CSpMat m = M.cast<cplx>(), c = C.cast<cplx>(), k = K.cast<cplx>();
  // Inverse iteration on the linearisation A z = s B z, A = [[0, I], [-K, -C]], B = blockdiag(I, M),
  // whose left vectors are w = [(C + lambda M)^T y ; y]: w <- (A - sigma B)^-T B^T w converges to
  // the left vector of the eigenvalue nearest sigma exactly (inverse iteration with P(sigma)^T on
  // the quadratic pencil alone would stop at a vector a distance sigma - lambda from it).
  // Solving (A - sigma B)^T x = b takes one solve with P(sigma)^T:
  //   x2 = -P(sigma)^-T (b1 + sigma b2),   x1 = b2 + (C + sigma M)^T x2.
  // sigma beside lambda by 1e-8 relative: P(sigma) is far enough from singular for the LU's pivot
  // test, and each step multiplies the other eigenvalues' share by ~1e-8 / their distance.
  const double a = std::abs(lambda);
  const cplx sigma = lambda + cplx(1e-8 * std::max(a, 1.0), 0);
  CSpMat pt = ((sigma * sigma) * m + sigma * c + k).transpose();
  pt.makeCompressed();
  ComplexSparseLu lu(subject);
  lu.factor(pt);
  const CSpMat cst = CSpMat(c + sigma * m).transpose(), mt = m.transpose();
  CSpMat p_lambda = ((lambda * lambda) * m + lambda * c + k).transpose();
  const double scale = a * a * M.norm() + a * C.norm() + K.norm();
  CVec w1 = CSpMat(c + lambda * m).transpose() * q, w2 = q;
  CVec y = q;
  double residual = std::numeric_limits<double>::quiet_NaN();
  for (int step = 0; step < 4; ++step) {
    const CVec b1 = w1, b2 = mt * w2;  // B^T w
    CMat rhs(n, 1);
    rhs.col(0) = b1 + sigma * b2;
    w2 = -lu.solve(rhs).col(0);
    w1 = b2 + cst * w2;
    const double norm = std::sqrt(w1.squaredNorm() + w2.squaredNorm());
    if (!(norm > 0) || !std::isfinite(norm)) {  // reported below as a residual that is not finite
      residual = std::numeric_limits<double>::quiet_NaN();
      break;
    }
    w1 /= norm;
    w2 /= norm;
    y = w2 / w2.norm();
    residual = (p_lambda * y).norm() / (scale > 0 ? scale : 1.0);
    if (residual <= 1e-14) break;
  }
  if (!(residual <= 1e-8))
    throw NumericalError(subject, "left vector of eigenvalue " + format_double("%.9g", lambda.real()) +
                                      (lambda.imag() < 0 ? " - " : " + ") + format_double("%.9g", std::abs(lambda.imag())) +
                                      "i: relative residual " + format_double("%.3g", residual) + " after inverse iteration");
  return y;
}

cplx quadratic_eigenvalue_derivative(const SpMat& M, const SpMat& C, const CVec& y, const CVec& q, cplx lambda,
                                     const SpMat& dM, const SpMat& dC, const SpMat& dK) {
  const cplx norm = form(M, C, C, 2.0 * lambda, 1.0, 0.0, y, q);
  if (std::abs(norm) == 0.0)
    throw NumericalError("sensitivity", "y^T P'(lambda) q = 0: the eigenvalue is defective");
  return -form(dM, dC, dK, lambda * lambda, lambda, 1.0, y, q) / norm;
}

}  // namespace dynalist::solve
