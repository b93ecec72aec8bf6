// First-order eigenvalue sensitivity of E x' = F x:  d lambda / d p = chi^T (dF - lambda dE) psi
// / (chi^T E psi)  (the division makes it independent of the chi scaling).
#pragma once
#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

cplx eigenvalue_derivative(const CMat& E, const CVec& chi, const CVec& psi, cplx lambda, const CMat& dE,
                           const CMat& dF);

}  // namespace dynalist::solve
