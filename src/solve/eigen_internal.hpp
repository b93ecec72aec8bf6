// Pieces shared by the Eigen (small) and LAPACK (large) paths of solve_real/solve_complex, so
// both give the same ordering, exact conjugate pairs, orthogonality measure and warnings.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/eigen.hpp"

namespace dynalist::solve::detail {

template <class M>
void check_pencil(const M& E, const M& F, const std::string& subject) {
  if (E.rows() == 0 || E.rows() != E.cols() || F.rows() != E.rows() || F.cols() != E.cols())
    throw NumericalError(subject, "the E and F matrices of the eigenproblem are not square of one size");
  if (!E.allFinite() || !F.allFinite())
    throw NumericalError(subject, "the eigenproblem matrices contain a non-finite value");
}

// order_modes for the raw output of a real solver (Eigen's EigenSolver, dgeev), whose conjugate
// pairs come adjacent and exactly conjugate: each pair is ordered as one unit by its
// negative-imaginary member, which goes first. Sorting members one by one instead can put a
// member beside the partner of another pair of equal |lambda| (identical trucks, a train's
// repeated wheelset modes, equal to 1e-14), and pairing by value then joins the wrong members.
void order_real_modes(ModalBasis& modes);

// Reorders eigenvalues and the right and left columns (either may be empty): entry k of the
// result is entry order[k] of the input.
void apply_order(ModalBasis& modes, const std::vector<int>& order);

// C = A^T B (plain transpose) through OpenBLAS zgemm (eigen_lapack.cpp).
CMat transpose_times(const CMat& a, const CMat& b);

// Makes the members of each conjugate pair of a real D exact conjugates (eigenvalue, right
// vector and, when present, the left column), after order_modes. Returns, per position, whether
// it is the second member of a pair (its left vector is then the conjugate of the first's).
std::vector<bool> make_exact_pairs(ModalBasis& modes);

// Groups of `positions` whose eigenvalues agree within `tolerance` relative to the larger magnitude
// (transitively). The positions must be in order of increasing |lambda| (modes as ordered).
std::vector<std::vector<Eigen::Index>> equal_eigenvalue_clusters(const CVec& values,
                                                                 const std::vector<Eigen::Index>& positions,
                                                                 double tolerance);
// max over i != j of |X_ij| / max(|lambda_i|, |lambda_j|, tolerance * max|lambda|).
double off_diagonal_measure(const CMat& X, const CVec& eigenvalues, double tolerance);

// "the eigenvector matrix is ill-conditioned ..." when condition > options.condition_warning.
void add_condition_warning(EigenResult& r, const EigenOptions& options);

// The LAPACK path (eigen_lapack.cpp): dgeev/zgeev with left and right vectors.
EigenResult solve_real_lapack(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options);
EigenResult solve_complex_lapack(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options);

}  // namespace dynalist::solve::detail
