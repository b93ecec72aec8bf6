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
  // Shift frequencies; empty = the default spread 0.1, 0.3, 0.6, 1, 1.5, 2, 3, 4.5, 6, 8, 10, 13,
  // 16, 20 Hz. Shifts are added between them (and below the lowest) until the least-damped strip
  // is covered (see least_damped.cpp).
  std::vector<double> shifts_hz;
  double tolerance = 1e-10;        // relative residual accepted
  int max_iterations = 1000;       // Krylov restarts per shift
  // Shifts added to close coverage gaps; 0 = only the given shifts (a warning if a gap remains).
  // A long train with its least-damped modes near 0 Hz needs many: the 1600-mass chain takes ~90.
  int max_added_shifts = 200;
};

struct LeastDampedModes {
  // Ordered by decreasing real part (least damped first); a conjugate pair is adjacent with its
  // negative-imaginary member first, and a pair cut by `count` is kept whole (count + 1 values).
  CVec eigenvalues;
  CMat vectors;                    // q-level displacement vectors, one column per eigenvalue: unit norm, largest entry real > 0
  Vec residuals;                   // ||P(lambda) q|| / ((|lambda|^2 ||M|| + |lambda| ||C|| + ||K||) ||q||), Frobenius norms
  std::vector<std::string> warnings;
  int shifts = 0;                  // shifts factorised (the given or default spread plus those added to close gaps)
  int operator_applications = 0;   // sparse solves with P(sigma), all shifts together
};

// Throws NumericalError(subject, ...) when M, C, K do not match, a shifted matrix is singular
// or the iteration does not converge.
LeastDampedModes least_damped_modes(const SpMat& mass, const SpMat& damping, const SpMat& stiffness,
                                    const LeastDampedOptions& options, const std::string& subject = "system");

}  // namespace dynalist::solve
