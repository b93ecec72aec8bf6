// Complex modes of a first-order system  E x' = F x  (docs/theory.md "The dense eigen solve"):
// dynamic matrix D = E^-1 F, right vectors psi, left vectors chi scaled so chi^T E psi = I, ordered
// by increasing |lambda| with the negative-imaginary member of a pair first (mode_order.hpp), and
// the 1976 program's orthogonality check chi^T E D psi.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"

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

struct ModalBasis {
  CVec eigenvalues;  // m
  CMat right;        // state dim x m  (psi)
  CMat left;         // state dim x m  (chi), chi^T E psi = I
  // A real system's psi and chi packed (EigenOptions::keep_packed; right and left are then empty):
  // a real mode's vector is its column k; a conjugate pair, adjacent with lambda_{k+1} =
  // conj(lambda_k) exactly, is column k + i column k+1 for mode k and its conjugate for mode k+1.
  Mat packed_right{}, packed_left{};
  bool packed() const { return packed_right.cols() > 0 || packed_left.cols() > 0; }
};
// Packed vectors to complex columns (right and left filled, the packed ones released); a no-op
// for a basis that is not packed.
void unpack_basis(ModalBasis& basis);

// The real Schur form of the balanced dynamic matrix, as the LAPACK backend computes it for a real
// system on its way to the eigenvectors, kept for the near-defective blocks (modal_blocks.hpp) so
// that they need neither a second Schur form nor a second factorisation of E:
//   D = B Q T Q^T B^-1,  B = dgebal's permutation and diagonal scaling,
//   E = blockdiag(I_h, M) with M's LU factors (h = 0: M is all of E).
struct RealSchurForm {
  Mat t, q;            // T upper quasi-triangular (2 x 2 blocks for conjugate pairs), Q orthogonal
  CVec eigenvalues;    // T's eigenvalues in its diagonal order
  Vec balance;         // dgebal's SCALE, with ilo and ihi (1-based) as dgebal returns them
  int ilo = 1, ihi = 0;
  Mat m_lu;            // getrf of M, with its pivots
  std::vector<int> m_pivots;
  Eigen::Index identity_rows = 0;

  void balance_right(Mat& x) const;       // columns x <- B x: right vectors of B^-1 D B to D's
  void balance_left(Mat& x) const;        // columns x <- B^-T x: left vectors likewise
  void solve_e_transposed(Mat& x) const;  // x <- E^-T x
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

}  // namespace dynalist::solve
