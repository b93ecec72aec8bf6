// The two backends of solve_real/solve_complex (Eigen in eigen.cpp, LAPACK in eigen_lapack.cpp)
// and the tail both finish with (eigen_basis.cpp), so both give the same ordering, exact conjugate
// pairs, left vectors, orthogonality check and warnings.
#pragma once
#include <memory>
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

// The size h of a leading identity block when a = blockdiag(I_h, M) exactly, h = n/2 (the
// first-order form E = blockdiag(I, M) of x = [q ; q']): only M is factored. 0 otherwise.
template <class MatS>
Eigen::Index leading_identity(const MatS& a) {
  const Eigen::Index n = a.rows(), h = n / 2;
  if (n < 2 || n % 2 != 0) return 0;
  if (a.topLeftCorner(h, h) != MatS::Identity(h, h) || !a.topRightCorner(h, h).isZero(0.0) ||
      !a.bottomLeftCorner(h, h).isZero(0.0))
    return 0;
  return h;
}

// What finish_basis needs of the factored pencil; each backend applies it with its own kernels.
// MatS is Mat for a real system, whose vectors are packed (finish_basis), CMat for a complex one.
template <class MatS>
class PencilOps {
 public:
  virtual ~PencilOps() = default;
  virtual void solve_transposed(MatS& x) const = 0;                        // x <- E^-T x
  // x <- chi^T F psi; x (and the pencil's own F psi) keep their storage from call to call.
  virtual void check_product(const MatS& chi, Eigen::Ref<const MatS> psi, MatS& x) const = 0;
};

// Right vectors psi and left eigenvectors y (y_k^H D = lambda_k y_k^H), any scale and order -> the
// ordered, exactly paired, biorthonormal basis chi^T E psi = I, cond_1(psi), and the exact check
// X = chi^T F psi (= chi^T E D psi), kept when the basis does not diagonalize and keep_check. A complex
// system gives one column per mode; a real one gives both sets packed as dgeev and Eigen's
// pseudo-eigenvectors do: a conjugate pair lambda_j, lambda_{j+1} = conj(lambda_j) as the real
// columns v_j +- i v_{j+1}. finish_basis keeps them packed (the left vectors, their solve and the
// check in real arithmetic) and returns them so (ModalBasis::packed_right, packed_left).
template <class MatS>
EigenResult finish_basis(const PencilOps<MatS>& pencil, CVec values, MatS right, MatS left_y, cplx trace,
                         EigenBackend used, bool keep_check);

// Packed vectors with their eigenvalues (a pair adjacent and exactly conjugate, modal_basis.hpp).
// normalize_packed scales each mode's column(s) to a unit complex vector, and unpack_check writes columns j0, j0 + 1, ... of the complex chi^T F psi into x (those columns
// alone) from h = chi^T F psi_J, the real product with the packed columns J = j0, j0 + 1, ... (a
// pair's two together).
void normalize_packed(Mat& right, const CVec& values);
void unpack_check(const Mat& h, const CVec& values, Eigen::Index j0, Eigen::Ref<CMat> x);

// The LAPACK backend (eigen_lapack.cpp): dgeev/zgeev with both vector sets.
EigenResult solve_real_lapack(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options);
EigenResult solve_complex_lapack(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options);

}  // namespace dynalist::solve::detail
