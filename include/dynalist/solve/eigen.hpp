// Complex modes of a first-order system  E x' = F x  (formulation.md): dynamic matrix
// D = E^-1 F, right vectors psi, left vectors chi scaled so chi^T E psi = I, ordered by
// increasing |lambda| with the negative-imaginary member of a pair first.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

// Which dense eigen solver runs. automatic: Eigen below the crossover state dimension (it is the
// faster one there, and the Appendix C listings were blessed with it), LAPACK (OpenBLAS
// dgeev/zgeev) from the crossover up.
enum class EigenBackend { automatic, eigen, lapack };

// Crossover state dimension n (= 2N): automatic solves of this size and up take the LAPACK path.
// Measured with one OpenBLAS thread (docs/performance.md, min of 9 runs, damped chains, whole
// solve_real/solve_complex calls):
// - real: Eigen path 0.24 / 5.7 / 40 ms, LAPACK path 0.26 / 6.0 / 25 ms at n = 32 / 100 / 200;
// - complex: Eigen 0.82 / 22 ms, LAPACK 0.63 / 12.5 ms at n = 32 / 100 (Eigen's complex QR is
//   slower than zgeev at every size).
// Below the crossover only Eigen's kernels run, and the listings are the same bits on every
// machine (OpenBLAS picks its kernels by CPU at run time). The complex crossover is set just
// above the sample decks' complex systems (n <= 32) rather than at the speed crossover (below 32).
inline constexpr int kLapackCrossoverReal = 128;
inline constexpr int kLapackCrossoverComplex = 48;

struct EigenOptions {
  double orthogonality_tolerance = 1e-8;  // relative off-diagonal size of chi^T E D psi (see off_diagonal)
  double condition_warning = 1e10;        // warn when the eigenvector matrix is worse than this
  EigenBackend backend = EigenBackend::automatic;
  int lapack_crossover_real = kLapackCrossoverReal;        // automatic: LAPACK when n >= this (real D)
  int lapack_crossover_complex = kLapackCrossoverComplex;  // the same for a complex D
  // automatic: an Eigen-path result whose eigenvector matrix is worse conditioned than this, or
  // whose basis fails its check, is redone by LAPACK, whose left vectors do not come from
  // inverting psi (their errors would be cond(psi) * eps in every mode; near-defective blocks need
  // the other modes' to be accurate).
  double lapack_above_condition = 1e6;
  // Eigen path only: total QR iterations allowed (EigenSolver/ComplexEigenSolver::setMaxIterations);
  // 0 = Eigen's default (40 per row for the real, 30 per row for the complex Schur form).
  int max_iterations = 0;
};

struct ModalBasis {
  CVec eigenvalues;  // m
  CMat right;        // state dim x m  (psi)
  CMat left;         // state dim x m  (chi), chi^T E psi = I
};

struct EigenResult {
  ModalBasis modes;
  cplx trace{0, 0};           // trace of D (must equal the sum of eigenvalues)
  bool diagonalizes = false;  // chi^T E D psi is diagonal within tolerance
  // max over i != j of |X_ij| / max(|lambda_i|, |lambda_j|, tolerance * max|lambda|), X = chi^T E D psi
  double off_diagonal = 0;
  CMat diagonalized;                  // chi^T E D psi (printed when it does not diagonalize)
  double condition = 1;               // condition estimate of the right eigenvector matrix
  std::vector<std::string> warnings;  // e.g. an ill-conditioned eigenvector matrix (for Diagnostics)
  std::string backend;                // which solver ran: "eigen" or "lapack"
};

// The backend `automatic` picks for a state dimension n (never returns automatic).
EigenBackend choose_backend(Eigen::Index n, bool real_system, const EigenOptions& options);

// Both throw NumericalError(subject, ...) on a singular E or a solver that does not converge.
EigenResult solve_real(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options = {});
EigenResult solve_complex(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options = {});

// Sort key used everywhere: |lambda| ascending (equal within 1e-10 relative), then imaginary part
// ascending (the negative-imaginary member of a pair first), then real part ascending.
// Permutes right and left columns with the eigenvalues (either may be empty).
void order_modes(ModalBasis& modes);
// The permutation order_modes applies: result[k] = old index of the mode placed k-th.
std::vector<int> mode_order(const CVec& eigenvalues);

// Scale so the largest-magnitude entry is 1 + 0i (returns the factor applied).
cplx scale_to_unit_max(CVec& v);
// Index (0-based) of the largest-magnitude entry (first on ties); -1 for an empty vector.
int largest_index(const CVec& v);
// Indices (0-based) of the `count` largest-magnitude entries, decreasing amplitude; amplitudes
// equal within 1e-9 relative go higher index first (the 1976 printout: "10, 16, 14").
std::vector<int> principal_indices(const CVec& v, int count = 3);

}  // namespace dynalist::solve
