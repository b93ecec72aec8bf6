// The real Schur form of a real system's balanced dynamic matrix, as the eigen solve's LAPACK
// backend computes it on its way to the eigenvectors (eigen.hpp), kept for the near-defective
// blocks (modal_blocks.hpp) so that they need neither a second Schur form nor a second
// factorisation of E:
//   D = E^-1 F = B Q T Q^T B^-1,  B = dgebal's permutation and diagonal scaling,
//   E = blockdiag(I_h, M) with M's LU factors (h = 0: M is all of E).
#pragma once
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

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

}  // namespace dynalist::solve
