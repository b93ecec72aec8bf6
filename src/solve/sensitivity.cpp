// Eigenvalue sensitivity (sweep_sensitivity.hpp).
#include "dynalist/core/error.hpp"
#include "dynalist/solve/sweep_sensitivity.hpp"

namespace dynalist::solve {

cplx eigenvalue_derivative(const CMat& E, const CVec& chi, const CVec& psi, cplx lambda, const CMat& dE,
                           const CMat& dF) {
  // Unconjugated transpose: chi is a left eigenvector of the pencil, chi^T F = lambda chi^T E.
  const cplx norm = chi.transpose() * E * psi;
  if (std::abs(norm) == 0.0) throw NumericalError("sensitivity", "left and right eigenvectors are E-orthogonal (defective eigenvalue)");
  const cplx num = chi.transpose() * (dF - lambda * dE) * psi;
  return num / norm;
}

}  // namespace dynalist::solve
