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
// Measured with one OpenBLAS thread on damped chains, whole solve_real/solve_complex calls
// (docs/performance.md, session 5):
// - real (dynalist_bench, min of 5): Eigen path 0.19 / 4.6 / 29 ms, LAPACK path 0.20 / 4.8 / 21 ms
//   at n = 32 / 100 / 200;
// - complex (a timing loop, min of 1000 or more): Eigen 7 / 25 / 120 / 340 / 730 us, LAPACK
//   12 / 30 / 119 / 306 / 582 us at n = 4 / 8 / 16 / 24 / 32 (Eigen's complex QR is the slower
//   from n = 16 on).
// Below the crossover only Eigen's kernels run, and the results are the same bits on every
// machine; above it OpenBLAS picks its kernels by the CPU at run time. The five sample listings
// are the same bytes under six OpenBLAS kernels (Prescott to SkylakeX, Zen) with the complex
// systems (SP3, n = 24) on either path. The real ones stay on Eigen: SP1's truck modes (n = 32)
// are equal to 6 digits, and OpenBLAS kernels moved small entries of their eigenvectors by 2%.
inline constexpr int kLapackCrossoverReal = 128;
inline constexpr int kLapackCrossoverComplex = 16;

// How finish_basis judges chi^T E D psi. probe: three random probes bound the off-diagonal measure
// in O(n^2) (eigen_basis.cpp, docs/theory.md); only a basis they cannot pass gets the exact
// O(n^3) product, which is then the verdict and the printed matrix. exact: always the product.
enum class OrthogonalityCheck { probe, exact };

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
  OrthogonalityCheck orthogonality_check = OrthogonalityCheck::probe;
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
  // max over i != j of |X_ij| / max(|lambda_i|, |lambda_j|, tolerance * max|lambda|), X = chi^T E D psi;
  // when off_diagonal_exact is false, the probes' estimate of a bound on it (||A||_F, eigen_probe.cpp),
  // at most a tenth of the tolerance.
  double off_diagonal = 0;
  bool off_diagonal_exact = true;
  CMat diagonalized;                  // chi^T E D psi when computed exactly (always when it does not diagonalize)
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
