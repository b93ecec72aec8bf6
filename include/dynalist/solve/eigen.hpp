// Complex modes of a first-order system  E x' = F x  (formulation.md): dynamic matrix
// D = E^-1 F, right vectors psi, left vectors chi scaled so chi^T E psi = I, ordered by
// increasing |lambda| with the negative-imaginary member of a pair first.
#pragma once
#include <string>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

struct EigenOptions {
  double orthogonality_tolerance = 1e-8;  // relative off-diagonal size of chi^T E D psi
  double condition_warning = 1e10;        // warn when the eigenvector matrix is worse than this
};

struct ModalBasis {
  CVec eigenvalues;  // m
  CMat right;        // state dim x m  (psi)
  CMat left;         // state dim x m  (chi), chi^T E psi = I
};

struct EigenResult {
  ModalBasis modes;
  cplx trace{0, 0};            // trace of D (must equal the sum of eigenvalues)
  bool diagonalizes = false;   // chi^T E D psi is diagonal within tolerance
  double off_diagonal = 0;     // max |offdiag| / max |diag| of that matrix
  CMat diagonalized;           // chi^T E D psi (printed when it does not diagonalize)
  double condition = 1;        // condition estimate of the right eigenvector matrix
};

// Both throw NumericalError(subject, ...) on a singular E or a solver that does not converge.
EigenResult solve_real(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options = {});
EigenResult solve_complex(const CMat& E, const CMat& F, const std::string& subject,
                          const EigenOptions& options = {});

// Sort key used everywhere: |lambda| ascending, then imaginary part ascending.
void order_modes(ModalBasis& modes);

// Scale so the largest-magnitude entry is 1 + 0i (returns the factor applied).
cplx scale_to_unit_max(CVec& v);
// Indices (0-based) of the `count` largest-magnitude entries, decreasing amplitude; ties by index.
std::vector<int> principal_indices(const CVec& v, int count = 3);

}  // namespace dynalist::solve
