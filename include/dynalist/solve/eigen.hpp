// Complex modes of a first-order system  E x' = F x  (docs/theory.md "The dense eigen solve"):
// dynamic matrix D = E^-1 F, right vectors psi, left vectors chi scaled so chi^T E psi = I, ordered
// by increasing |lambda| with the negative-imaginary member of a pair first (mode_order.hpp), and
// the 1976 program's orthogonality check chi^T E D psi.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"
#include "dynalist/solve/modal_basis.hpp"
#include "dynalist/solve/real_schur_form.hpp"

namespace dynalist::solve {

// Which dense eigen solver runs: Eigen's Hessenberg-QR (only Eigen's own kernels, the same bits on
// every machine) or LAPACK dgeev/zgeev through OpenBLAS. automatic: choose_backend decides.
enum class EigenBackend { automatic, eigen, lapack };
const char* backend_name(EigenBackend backend);  // "automatic", "eigen", "lapack"

struct EigenOptions {
  EigenBackend backend = EigenBackend::automatic;
  // Keep the check X = chi^T E D psi of a basis that does not diagonalize (EigenResult::diagonalized,
  // which the listing prints with the eigenvectors); false: its measure alone, no n x n matrix.
  bool keep_check = true;
  // Keep the LAPACK backend's real Schur form of a real system (EigenResult::schur) for the
  // near-defective blocks (system_modes asks for it); without it the solve forms its right vectors
  // in place of Q and frees T before the vectors are finished, as dgeev does.
  bool keep_schur = false;
  // Leave a real system's vectors packed (ModalBasis::packed_right, packed_left), as the solver
  // forms them, for a caller whose products with them are then real; complex columns otherwise.
  bool keep_packed = false;
};

struct EigenResult {
  ModalBasis modes;
  // kappa_k = ||E^T chi_k|| ||psi_k|| / |chi_k^T E psi_k|, each mode's eigenvalue condition number
  // (1 for a normal D): how much of the modal sum a mode's term can cancel.
  Vec conditions;
  std::shared_ptr<RealSchurForm> schur;  // the LAPACK backend's for a real system if keep_schur; else empty
  cplx trace{0, 0};           // trace of D (must equal the sum of eigenvalues)
  bool diagonalizes = false;  // chi^T E D psi is diagonal within kOrthogonalityTolerance
  // max over i != j of |X_ij| / max(|lambda_i|, |lambda_j|, tolerance * max|lambda|), X = chi^T E D psi.
  double off_diagonal = 0;
  CMat diagonalized;                  // X when the basis does not diagonalize and keep_check; else empty
  double condition = 1;               // cond_1 of the right eigenvector matrix psi
  std::vector<std::string> warnings;  // an ill-conditioned eigenvector matrix (for Diagnostics)
  EigenBackend requested = EigenBackend::automatic;  // the backend the options asked for
  EigenBackend used = EigenBackend::eigen;           // the backend whose result this is
};

inline constexpr double kOrthogonalityTolerance = 1e-8;  // the off_diagonal limit of diagonalizes
inline constexpr double kConditionWarning = 1e10;        // cond(psi) above this: a warning

// The backend an automatic solve starts on for a state dimension n: Eigen below kLapackFrom
// (real or complex D), LAPACK from there (never returns automatic). A requested backend is kept.
// solve_real / solve_complex also redo an automatic Eigen result by LAPACK when its basis is
// near-defective (see there).
inline constexpr int kLapackFromReal = 128;
inline constexpr int kLapackFromComplex = 16;
EigenBackend choose_backend(Eigen::Index n, bool real_system, EigenBackend requested);

// Both throw NumericalError(subject, ...) on a singular E or a solver that does not converge.
EigenResult solve_real(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options = {});
EigenResult solve_complex(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options = {});
// The Schur form solve_real's LAPACK backend keeps (keep_schur), for a system the Eigen backend solved.
std::shared_ptr<RealSchurForm> real_schur_form(const Mat& E, const Mat& F, const std::string& subject);

}  // namespace dynalist::solve
