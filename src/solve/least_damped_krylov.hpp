// Complex Krylov-Schur iteration (Stewart 2001) for the largest-magnitude eigenvalues of an
// operator given only by its action: the engine of least_damped_modes, where the operator is
// the shift-invert (A - sigma B)^-1 B of the linearised quadratic pencil.
#pragma once
#include <functional>
#include <string>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve::detail {

struct KrylovOptions {
  int wanted = 10;          // nev: eigenvalues of largest magnitude wanted
  int basis = 30;           // ncv: Krylov basis size (wanted < basis <= dimension)
  double tolerance = 1e-12; // Ritz residual ||S z - theta z|| <= tolerance |theta| (||z|| = 1)
  int max_restarts = 1000;
};

struct KrylovResult {
  CVec values;   // theta, decreasing |theta|
  CMat vectors;  // unit Ritz vectors, one column per value
  int restarts = 0;
  int operator_applications = 0;
};

// op(x, y): y = S x. start: a nonzero start vector of the operator's dimension.
// Throws NumericalError(subject, ...) when the wanted values do not converge in max_restarts.
KrylovResult krylov_schur(const std::function<void(const CVec&, CVec&)>& op, const CVec& start,
                          const KrylovOptions& options, const std::string& subject);

}  // namespace dynalist::solve::detail
