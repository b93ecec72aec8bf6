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

// A real linear operation on complex columns x: the real and imaginary parts side by side as 2m
// real columns, one call of op (Mat -> Mat of the same column count), split again. What a real E or
// F does to complex vectors, at real-kernel speed.
template <class X, class Op>
CMat through_real_parts(const X& x, Op op) {
  const Eigen::Index m = x.cols();
  Mat parts(x.rows(), 2 * m);
  parts << x.real(), x.imag();
  const Mat done = op(parts);
  CMat out(done.rows(), m);
  out.real() = done.leftCols(m);
  out.imag() = done.rightCols(m);
  return out;
}

// What finish_basis needs of the factored pencil; each backend applies it with its own kernels.
class PencilOps {
 public:
  virtual ~PencilOps() = default;
  virtual void solve_transposed(CMat& x) const = 0;                        // x <- E^-T x
  virtual CMat check_product(const CMat& chi, const CMat& psi) const = 0;  // chi^T F psi
};

// Right vectors psi and left eigenvectors y (y_k^H D = lambda_k y_k^H), any scale and order -> the
// ordered, exactly paired, biorthonormal basis chi^T E psi = I, cond_1(psi), and the exact check
// X = chi^T F psi (= chi^T E D psi).
EigenResult finish_basis(const PencilOps& pencil, CVec values, CMat right, CMat left_y, cplx trace, bool real_system,
                         EigenBackend used);

// Groups of `positions` whose eigenvalues agree within `tolerance` relative to the larger magnitude
// (transitively). The positions must be in order of increasing |lambda| (modes as ordered).
std::vector<std::vector<Eigen::Index>> equal_eigenvalue_clusters(const CVec& values,
                                                                 const std::vector<Eigen::Index>& positions,
                                                                 double tolerance);

// One side's eigenvectors of a real matrix in dgeev's layout (a complex pair, positive imaginary
// part first, as columns v_j +- i v_{j+1}) as complex columns. Eigen's real pseudo-eigenvectors use
// the same layout. Any matrix expression (the Eigen backend passes V^-1 transposed, not a copy).
template <class Derived>
CMat unpack_real_vectors(const Vec& wi, const Eigen::MatrixBase<Derived>& v) {
  const Eigen::Index n = wi.size();
  CMat out(v.rows(), n);
  for (Eigen::Index k = 0; k < n; ++k) {
    if (wi(k) != 0 && k + 1 < n) {
      out.col(k).real() = v.col(k);
      out.col(k).imag() = v.col(k + 1);
      out.col(k + 1) = out.col(k).conjugate();
      ++k;
    } else {
      out.col(k) = v.col(k).template cast<cplx>();
    }
  }
  return out;
}

// The LAPACK backend (eigen_lapack.cpp): dgeev/zgeev with both vector sets.
EigenResult solve_real_lapack(const Mat& E, const Mat& F, const std::string& subject);
EigenResult solve_complex_lapack(const CMat& E, const CMat& F, const std::string& subject);
// The Schur form of E^-1 F as solve_real_lapack keeps it, for a system the Eigen backend solved.
std::shared_ptr<const RealSchurForm> real_schur_form(const Mat& E, const Mat& F, const std::string& subject);
// C = A^T B (plain transpose) by BLAS.
CMat transpose_times(const CMat& a, const CMat& b);

}  // namespace dynalist::solve::detail
