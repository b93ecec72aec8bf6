// The largest-magnitude eigenvalues of an operator given only by its action, by ARPACK-NG's
// implicitly restarted Arnoldi iteration: the engine of least_damped_modes, where the operator
// is the shift-invert (A - sigma B)^-1 B of the linearised quadratic pencil.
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
  int converged = 0;  // values that met the tolerance (arnoldi_largest returns only those)
};

// op(x, y): y = S x. start: a nonzero start vector of the operator's dimension.
// znaupd / zneupd (least_damped_arpack.cpp). Does not throw when the restarts run out: returns
// the values that converged (converged < wanted then); throws NumericalError(subject, ...) on
// an ARPACK error or a non-finite operator result.
KrylovResult arnoldi_largest(const std::function<void(const CVec&, CVec&)>& op, const CVec& start,
                             const KrylovOptions& options, const std::string& subject);

}  // namespace dynalist::solve::detail
