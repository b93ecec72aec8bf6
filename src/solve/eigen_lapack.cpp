// The LAPACK path of solve_real/solve_complex (the large systems): dgeev/zgeev with left and right
// vectors, getrf/getrs/gecon for E (E = blockdiag(I, M) factors only M), BLAS gemm for the
// orthogonality check. Every O(n^3) step runs at BLAS speed; nothing is inverted densely. The
// basis is finished by eigen_basis.cpp.
#include <complex>
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <cblas.h>
#include <lapacke.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "dynalist/core/error.hpp"
#include "eigen_internal.hpp"

namespace dynalist::solve::detail {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

lapack_int to_int(Eigen::Index v) { return static_cast<lapack_int>(v); }

void check_info(lapack_int info, const char* routine, const std::string& subject) {
  if (info < 0)
    throw NumericalError(subject, std::string("LAPACK ") + routine + " rejected argument " + std::to_string(-info));
}

// LU with partial pivoting and the reciprocal 1-norm condition estimate.
template <class Scalar>
struct Lu {
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> lu;
  std::vector<lapack_int> pivots;
  bool exactly_singular = false;  // getrf found a zero pivot
  double rcond = 0;
  // The factored matrix is blockdiag(I, B) with I of this size: only B is in lu, and solves act on
  // the trailing rows.
  Eigen::Index identity_rows = 0;
  Vec diagonal;  // B's diagonal when B is diagonal and real: solves divide by it, lu is empty
};

// The real and complex LAPACK routines behind one name, so factor() is written once.
lapack_int getrf(lapack_int n, double* a, lapack_int* pivots) {
  return LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, a, n, pivots);
}
lapack_int getrf(lapack_int n, cplx* a, lapack_int* pivots) {
  return LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, a, n, pivots);
}
lapack_int gecon(lapack_int n, const double* a, double norm, double* rcond) {
  return LAPACKE_dgecon(LAPACK_COL_MAJOR, '1', n, a, n, norm, rcond);
}
lapack_int gecon(lapack_int n, const cplx* a, double norm, double* rcond) {
  return LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', n, a, n, norm, rcond);
}

template <class Scalar>
Lu<Scalar> factor(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& a, const std::string& subject) {
  Lu<Scalar> f;
  const lapack_int n = to_int(a.rows());
  f.lu = a;
  f.pivots.resize(static_cast<std::size_t>(n));
  lapack_int info = getrf(n, f.lu.data(), f.pivots.data());
  check_info(info, "getrf", subject);
  if (info > 0) {
    f.exactly_singular = true;
    return f;
  }
  info = gecon(n, f.lu.data(), one_norm(a), &f.rcond);
  check_info(info, "gecon", subject);
  return f;
}

// factor() of E, using its identity block: (n/2)^3 work instead of n^3. The condition estimate is
// then that of M alone (E is regular exactly when M is).
template <class Scalar>
Lu<Scalar> factor_pencil_e(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& e, const std::string& subject) {
  const Eigen::Index h = leading_identity(e);
  if (h == 0) return factor(e, subject);
  if (Vec d = real_diagonal_block(e, h); d.size() > 0) {  // rcond_1 of a diagonal is min / max exactly
    Lu<Scalar> f;
    f.identity_rows = h;
    const Vec magnitude = d.cwiseAbs();
    f.exactly_singular = magnitude.minCoeff() == 0;
    f.rcond = f.exactly_singular ? 0.0 : magnitude.minCoeff() / magnitude.maxCoeff();
    f.diagonal = std::move(d);
    return f;
  }
  const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> m = e.bottomRightCorner(e.rows() - h, e.cols() - h);
  Lu<Scalar> f = factor(m, subject);
  f.identity_rows = h;
  return f;
}

// E is singular to working precision when getrf meets a zero pivot or rcond(E) < epsilon.
template <class Scalar>
void require_regular(const Lu<Scalar>& e, const std::string& subject) {
  if (e.exactly_singular || !(e.rcond >= kEpsilon))
    throw NumericalError(subject, "the E matrix of the eigenproblem is singular");
}

// X <- op(A)^-1 X for a factored A; op = 'N' or 'T' (plain transpose; a diagonal is its own).
void lu_solve(const Lu<double>& f, char trans, Mat& x, const std::string& subject) {
  if (f.diagonal.size() > 0) return divide_trailing_rows(x, f.diagonal);
  const lapack_int n = to_int(f.lu.rows());
  lapack_int info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, trans, n, to_int(x.cols()), f.lu.data(), n, f.pivots.data(),
                                   x.data() + f.identity_rows, to_int(x.rows()));
  check_info(info, "dgetrs", subject);
}
void lu_solve(const Lu<cplx>& f, char trans, CMat& x, const std::string& subject) {
  if (f.diagonal.size() > 0) return divide_trailing_rows(x, f.diagonal);
  const lapack_int n = to_int(f.lu.rows());
  lapack_int info = LAPACKE_zgetrs(LAPACK_COL_MAJOR, trans, n, to_int(x.cols()), f.lu.data(), n, f.pivots.data(),
                                   x.data() + f.identity_rows, to_int(x.rows()));
  check_info(info, "zgetrs", subject);
}
// A real LU applied to a complex right-hand side.
void lu_solve(const Lu<double>& f, char trans, CMat& x, const std::string& subject) {
  if (f.diagonal.size() > 0) return divide_trailing_rows(x, f.diagonal);
  x = through_real_parts(x, [&](Mat parts) {
    lu_solve(f, trans, parts, subject);
    return parts;
  });
}

// op(A) B by zgemm, op = transpose or not.
CMat zgemm(CBLAS_TRANSPOSE op_a, const CMat& a, const CMat& b) {
  const Eigen::Index rows = op_a == CblasNoTrans ? a.rows() : a.cols(),
                     inner = op_a == CblasNoTrans ? a.cols() : a.rows();
  CMat c(rows, b.cols());
  const cplx one(1, 0), zero(0, 0);
  cblas_zgemm(CblasColMajor, op_a, CblasNoTrans, to_int(rows), to_int(b.cols()), to_int(inner), &one, a.data(),
              to_int(a.rows()), b.data(), to_int(b.rows()), &zero, c.data(), to_int(c.rows()));
  return c;
}

// F x by dgemm; F psi: a real F multiplies the real and imaginary parts in one dgemm, a complex F
// by zgemm.
Mat times(const Mat& f, const Mat& x) {
  Mat out(f.rows(), x.cols());
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, to_int(f.rows()), to_int(x.cols()), to_int(f.cols()), 1.0,
              f.data(), to_int(f.rows()), x.data(), to_int(x.rows()), 0.0, out.data(), to_int(out.rows()));
  return out;
}
CMat times(const Mat& f, const CMat& psi) {
  return through_real_parts(psi, [&](const Mat& parts) { return times(f, parts); });
}
CMat times(const CMat& f, const CMat& psi) { return zgemm(CblasNoTrans, f, psi); }

// E^-T and F for finish_basis, by LAPACK getrs and BLAS gemm.
template <class Scalar>
class LapackPencil final : public PencilOps {
 public:
  using MatS = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  LapackPencil(const MatS& f, const Lu<Scalar>& e, const std::string& subject) : f_(f), e_(e), subject_(subject) {}
  void solve_transposed(CMat& x) const override { lu_solve(e_, 'T', x, subject_); }
  CMat f_times(const CMat& psi) const override { return times(f_, psi); }
  Mat f_times_real(const Mat& x) const override {
    if constexpr (std::is_same_v<Scalar, double>)
      return times(f_, x);
    else
      return PencilOps::f_times_real(x);
  }
  CMat transpose_times(const CMat& a, const CMat& b) const override { return detail::transpose_times(a, b); }

 private:
  const MatS& f_;
  const Lu<Scalar>& e_;
  const std::string& subject_;
};

// D = E^-1 F, checked, with E's factorisation (the left vectors need it again).
template <typename MatT>
std::pair<Lu<typename MatT::Scalar>, MatT> dynamic_matrix(const MatT& E, const MatT& F, const std::string& subject) {
  check_pencil(E, F, subject);
  Lu<typename MatT::Scalar> e_lu = factor_pencil_e(E, subject);
  require_regular(e_lu, subject);
  MatT D = F;
  lu_solve(e_lu, 'N', D, subject);
  if (!all_finite(D)) throw NumericalError(subject, "the dynamic matrix E^-1 F is not finite");
  return {std::move(e_lu), std::move(D)};
}

}  // namespace

CMat transpose_times(const CMat& a, const CMat& b) { return zgemm(CblasTrans, a, b); }

EigenResult solve_real_lapack(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options) {
  const lapack_int n = to_int(E.rows());
  auto [e_lu, D] = dynamic_matrix(E, F, subject);
  const cplx trace(D.trace(), 0);

  Vec wr(n), wi(n);
  Mat vl(n, n), vr(n, n);
  lapack_int info =
      LAPACKE_dgeev(LAPACK_COL_MAJOR, 'V', 'V', n, D.data(), n, wr.data(), wi.data(), vl.data(), n, vr.data(), n);
  check_info(info, "dgeev", subject);
  if (info > 0) throw NumericalError(subject, "the QR algorithm did not converge for the dynamic matrix");
  D.resize(0, 0);
  CVec values(n);
  for (lapack_int k = 0; k < n; ++k) values(k) = cplx(wr(k), wi(k));
  return finish_basis(LapackPencil<double>(F, e_lu, subject), std::move(values), unpack_real_vectors(wi, vr),
                      unpack_real_vectors(wi, vl), trace, true, "lapack", options);
}

EigenResult solve_complex_lapack(const CMat& E, const CMat& F, const std::string& subject,
                                 const EigenOptions& options) {
  const lapack_int n = to_int(E.rows());
  auto [e_lu, D] = dynamic_matrix(E, F, subject);
  const cplx trace = D.trace();

  CVec values(n);
  CMat right(n, n), left(n, n);
  lapack_int info =
      LAPACKE_zgeev(LAPACK_COL_MAJOR, 'V', 'V', n, D.data(), n, values.data(), left.data(), n, right.data(), n);
  check_info(info, "zgeev", subject);
  if (info > 0) throw NumericalError(subject, "the QR algorithm did not converge for the dynamic matrix");
  D.resize(0, 0);
  return finish_basis(LapackPencil<cplx>(F, e_lu, subject), std::move(values), std::move(right), std::move(left), trace,
                      false, "lapack", options);
}

}  // namespace dynalist::solve::detail
