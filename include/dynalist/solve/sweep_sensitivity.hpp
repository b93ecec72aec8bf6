// First-order eigenvalue sensitivity of E x' = F x:  d lambda / d p = chi^T (dF - lambda dE) psi
// / (chi^T E psi)  (the division makes it independent of the chi scaling); and the same for the
// quadratic pencil P(s) = s^2 M + s C + K of the sparse system path, whose left vector y
// (y^T P(lambda) = 0) comes from inverse iteration with P(sigma)^T.
#pragma once
#include <string>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

cplx eigenvalue_derivative(const CMat& E, const CVec& chi, const CVec& psi, cplx lambda, const CMat& dE,
                           const CMat& dF);

// Left eigenvector of the simple eigenvalue lambda of P (unit norm): inverse iteration with the
// transposed sparse LU of P(sigma), sigma = lambda (1 + 1e-8) beside it, started from the right
// vector q. Throws NumericalError(subject, ...) when P(sigma) is singular or the vector's
// relative residual ||P(lambda)^T y|| / ((|lambda|^2 ||M|| + |lambda| ||C|| + ||K||) ||y||)
// stays above 1e-8 (lambda is not an eigenvalue to that accuracy).
CVec quadratic_left_vector(const SpMat& M, const SpMat& C, const SpMat& K, cplx lambda, const CVec& q,
                           const std::string& subject = "sensitivity");
// d lambda / d p = -y^T (lambda^2 dM + lambda dC + dK) q / (y^T (2 lambda M + C) q), from
// d(P(lambda) q) = 0 (independent of the scaling of y and q).
cplx quadratic_eigenvalue_derivative(const SpMat& M, const SpMat& C, const CVec& y, const CVec& q, cplx lambda,
                                     const SpMat& dM, const SpMat& dC, const SpMat& dK);

}  // namespace dynalist::solve
