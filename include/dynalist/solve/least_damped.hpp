// The few least-damped modes of a large sparse second-order system
//   (lambda^2 M + lambda C + K) q = 0   (M, C, K: the assembled system reduced by beta)
// by shift-invert Krylov iteration on sparse factorisations of lambda^2 M + lambda C + K at
// shifts sigma on the imaginary axis: the eigenvalues nearest i*omega are the least damped near
// that frequency. No dense n x n matrix is formed. Used for stability studies of long trains.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

struct LeastDampedOptions {
  int count = 10;                  // modes wanted (each conjugate pair counts as two)
  std::vector<double> shifts_hz;   // shift frequencies; empty = a default spread (documented)
  double tolerance = 1e-10;        // relative residual accepted
  int max_iterations = 1000;       // Krylov restarts per shift
};

struct LeastDampedModes {
  CVec eigenvalues;                // ordered by decreasing real part (least damped first)
  CMat vectors;                    // q-level displacement vectors, one column per eigenvalue
  Vec residuals;                   // ||P(lambda) q|| / ((|lambda|^2 ||M|| + |lambda| ||C|| + ||K||) ||q||)
  std::vector<std::string> warnings;
};

// Throws NumericalError(subject, ...) when M, C, K do not match, a shifted matrix is singular
// or the iteration does not converge.
LeastDampedModes least_damped_modes(const SpMat& mass, const SpMat& damping, const SpMat& stiffness,
                                    const LeastDampedOptions& options, const std::string& subject = "system");

}  // namespace dynalist::solve
