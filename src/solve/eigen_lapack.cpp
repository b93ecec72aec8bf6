// The large-system path of solve_real/solve_complex: LAPACK (OpenBLAS) dgeev/zgeev with left
// and right eigenvectors, getrf/getrs/gecon for E and for the condition of psi, BLAS gemm for the
// orthogonality check. Every O(n^3) step runs at BLAS speed; nothing is inverted densely.
//
// Left vectors. LAPACK gives y_k with y_k^H D = lambda_k y_k^H. For lambda_j != lambda_k,
// y_j^H D psi_k = lambda_j y_j^H psi_k = lambda_k y_j^H psi_k, so y_j^H psi_k = 0. With
//   chi_k = E^-T conj(y_k) / (y_k^H psi_k)
// chi_j^T E psi_k = (conj(y_j)^T E^-1) E psi_k / (y_j^H psi_j) = y_j^H psi_k / (y_j^H psi_j) = delta_jk,
// the biorthogonality chi^T E psi = I that the Eigen path gets from psi^-1.
#include <complex>
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <cblas.h>
#include <lapacke.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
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

template <class M>
double one_norm(const M& a) {
  return a.cwiseAbs().colwise().sum().maxCoeff();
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

// The size h of a leading identity block when a = blockdiag(I_h, B) exactly, h = n/2 (the
// first-order form E = blockdiag(I, M) of x = [q ; q']); 0 otherwise.
template <class Scalar>
Eigen::Index leading_identity(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& a) {
  const Eigen::Index n = a.rows(), h = n / 2;
  if (n < 2 || n % 2 != 0) return 0;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      const bool in_identity = i < h && j < h, off_block = (i < h) != (j < h);
      if ((in_identity && a(i, j) != Scalar(i == j ? 1.0 : 0.0)) || (off_block && a(i, j) != Scalar(0.0))) return 0;
    }
  return h;
}

// factor() of E, using its identity block: (n/2)^3 work instead of n^3. The condition estimate is
// then that of M alone (E is regular exactly when M is).
template <class Scalar>
Lu<Scalar> factor_pencil_e(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& e, const std::string& subject) {
  const Eigen::Index h = leading_identity(e);
  if (h == 0) return factor(e, subject);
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

// X <- op(A)^-1 X for a factored A; op = 'N' or 'T' (plain transpose).
void lu_solve(const Lu<double>& f, char trans, Mat& x, const std::string& subject) {
  const lapack_int n = to_int(f.lu.rows());
  lapack_int info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, trans, n, to_int(x.cols()), f.lu.data(), n, f.pivots.data(),
                                   x.data() + f.identity_rows, to_int(x.rows()));
  check_info(info, "dgetrs", subject);
}
void lu_solve(const Lu<cplx>& f, char trans, CMat& x, const std::string& subject) {
  const lapack_int n = to_int(f.lu.rows());
  lapack_int info = LAPACKE_zgetrs(LAPACK_COL_MAJOR, trans, n, to_int(x.cols()), f.lu.data(), n, f.pivots.data(),
                                   x.data() + f.identity_rows, to_int(x.rows()));
  check_info(info, "zgetrs", subject);
}
// A real LU applied to a complex right-hand side: real and imaginary parts as 2m real columns.
void lu_solve(const Lu<double>& f, char trans, CMat& x, const std::string& subject) {
  const Eigen::Index m = x.cols();
  Mat parts(x.rows(), 2 * m);
  parts.leftCols(m) = x.real();
  parts.rightCols(m) = x.imag();
  lu_solve(f, trans, parts, subject);
  x.real() = parts.leftCols(m);
  x.imag() = parts.rightCols(m);
}

// F psi: a real F multiplies the real and imaginary parts in one dgemm; a complex F by zgemm.
CMat times(const Mat& f, const CMat& psi) {
  const Eigen::Index m = psi.cols();
  Mat parts(psi.rows(), 2 * m), out(f.rows(), 2 * m);
  parts.leftCols(m) = psi.real();
  parts.rightCols(m) = psi.imag();
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, to_int(f.rows()), to_int(2 * m), to_int(f.cols()), 1.0,
              f.data(), to_int(f.rows()), parts.data(), to_int(parts.rows()), 0.0, out.data(), to_int(out.rows()));
  CMat c(f.rows(), m);
  c.real() = out.leftCols(m);
  c.imag() = out.rightCols(m);
  return c;
}
CMat times(const CMat& f, const CMat& psi) {
  CMat c(f.rows(), psi.cols());
  const cplx one(1, 0), zero(0, 0);
  cblas_zgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, to_int(f.rows()), to_int(psi.cols()), to_int(f.cols()), &one,
              f.data(), to_int(f.rows()), psi.data(), to_int(psi.rows()), &zero, c.data(), to_int(c.rows()));
  return c;
}

// Columns that are not the second member of a conjugate pair.
std::vector<Eigen::Index> first_members(const std::vector<bool>& pair_second) {
  std::vector<Eigen::Index> out;
  for (std::size_t k = 0; k < pair_second.size(); ++k)
    if (!pair_second[k]) out.push_back(static_cast<Eigen::Index>(k));
  return out;
}

// chi^T F psi (= chi^T E D psi, the orthogonality check). For a real F with exact conjugate
// pairs only the first members' columns are multiplied: with i* the partner of row i (itself for
// a real mode), X(i, j+1) = chi_i^T F conj(psi_j) = conj(X(i*, j)). Halves the 12 n^3 flops.
template <class MatF>
CMat check_matrix(const MatF& F, const CMat& chi, const CMat& psi, const std::vector<bool>& pair_second) {
  const Eigen::Index m = psi.cols();
  const std::vector<Eigen::Index> firsts = first_members(pair_second);
  CMat psi_first(psi.rows(), static_cast<Eigen::Index>(firsts.size()));
  for (Eigen::Index c = 0; c < psi_first.cols(); ++c) psi_first.col(c) = psi.col(firsts[static_cast<std::size_t>(c)]);
  const CMat x_first = transpose_times(chi, times(F, psi_first));
  std::vector<Eigen::Index> partner(static_cast<std::size_t>(m));
  for (Eigen::Index k = 0; k < m; ++k) partner[static_cast<std::size_t>(k)] = k;
  for (Eigen::Index k = 1; k < m; ++k)
    if (pair_second[static_cast<std::size_t>(k)])
      std::swap(partner[static_cast<std::size_t>(k)], partner[static_cast<std::size_t>(k - 1)]);
  CMat x(m, m);
  for (Eigen::Index c = 0; c < x_first.cols(); ++c) {
    const Eigen::Index j = firsts[static_cast<std::size_t>(c)];
    x.col(j) = x_first.col(c);
    if (j + 1 < m && pair_second[static_cast<std::size_t>(j + 1)])
      for (Eigen::Index i = 0; i < m; ++i) x(i, j + 1) = std::conj(x_first(partner[static_cast<std::size_t>(i)], c));
  }
  return x;
}

// Shared tail: right vectors psi and LAPACK left vectors y -> ordered, paired, biorthogonal basis.
template <class MatE>
EigenResult finish_lapack(const MatE& F, const Lu<typename MatE::Scalar>& e_lu, CVec values, CMat right, CMat left_y,
                          cplx trace, bool real_system, const std::string& subject, const EigenOptions& options) {
  const Eigen::Index m = values.size();
  for (Eigen::Index k = 0; k < m; ++k) {
    double nrm = right.col(k).norm();
    if (nrm > 0) right.col(k) /= nrm;
  }
  EigenResult r;
  r.backend = "lapack";
  r.trace = trace;
  r.modes.eigenvalues = std::move(values);
  r.modes.right = std::move(right);
  r.modes.left = std::move(left_y);
  if (real_system)
    order_real_modes(r.modes);  // y travels with its eigenvalue
  else
    order_modes(r.modes);
  std::vector<bool> pair_second(static_cast<std::size_t>(m), false);
  if (real_system) pair_second = make_exact_pairs(r.modes);

  // chi = E^-T conj(Y) diag(1 / (y_k^H psi_k)) for a simple eigenvalue. Left and right vectors of
  // different eigenvalues are orthogonal (y_j^H psi_k = 0), but inside a cluster of equal
  // eigenvalues (identical subsystems: a train's wheelsets agree to 1e-14) LAPACK's y and psi are
  // not mutually biorthogonal, so a cluster C takes chi_C = E^-T conj(Y_C) (Y_C^H Psi_C)^-T.
  // A singular Y_C^H Psi_C marks a defective eigenvalue: its columns stay zero and the basis is
  // reported as not diagonalizing. The second member of a pair is the conjugate of the first:
  // solved once, copied conjugated.
  const std::vector<Eigen::Index> firsts = first_members(pair_second);
  bool invertible = true;
  CMat w = CMat::Zero(r.modes.right.rows(), static_cast<Eigen::Index>(firsts.size()));
  for (const std::vector<Eigen::Index>& cluster : equal_eigenvalue_clusters(r.modes.eigenvalues, firsts, 1e-8)) {
    const auto k = static_cast<Eigen::Index>(cluster.size());
    CMat y(r.modes.right.rows(), k), psi(r.modes.right.rows(), k);
    for (Eigen::Index c = 0; c < k; ++c) {
      y.col(c) = r.modes.left.col(firsts[static_cast<std::size_t>(cluster[static_cast<std::size_t>(c)])]);
      psi.col(c) = r.modes.right.col(firsts[static_cast<std::size_t>(cluster[static_cast<std::size_t>(c)])]);
    }
    const CMat s = y.adjoint() * psi;
    Eigen::FullPivLU<CMat> s_lu(s);
    if (!s_lu.isInvertible() || !(s_lu.rcond() > kEpsilon)) {
      invertible = false;
      continue;
    }
    const CMat wt = s_lu.solve(CMat(y.adjoint()));  // (conj(Y) S^-T)^T = S^-1 Y^H
    if (!wt.allFinite()) {
      invertible = false;
      continue;
    }
    for (Eigen::Index c = 0; c < k; ++c) w.col(cluster[static_cast<std::size_t>(c)]) = wt.row(c).transpose();
  }
  double inverse_norm = 0;  // ||psi^-1||_1: the largest sum over k of |w_k(j)|, counting pairs twice
  {
    Vec row_sums = Vec::Zero(w.rows());
    for (Eigen::Index c = 0; c < w.cols(); ++c) {
      const Eigen::Index k = firsts[static_cast<std::size_t>(c)];
      const bool paired = k + 1 < m && pair_second[static_cast<std::size_t>(k + 1)];
      row_sums += (paired ? 2.0 : 1.0) * w.col(c).cwiseAbs();
    }
    inverse_norm = w.rows() ? row_sums.maxCoeff() : 0.0;
  }
  lu_solve(e_lu, 'T', w, subject);
  for (Eigen::Index c = 0; c < w.cols(); ++c) r.modes.left.col(firsts[static_cast<std::size_t>(c)]) = w.col(c);
  w.resize(0, 0);
  for (Eigen::Index k = 0; k < m; ++k)
    if (pair_second[static_cast<std::size_t>(k)]) r.modes.left.col(k) = r.modes.left.col(k - 1).conjugate();

  // cond_1(psi) = ||psi||_1 ||psi^-1||_1 exactly, in O(n^2): with chi^T E psi = I, psi^-1 = chi^T E,
  // whose rows are the (E^T chi_k)^T = w_k held before the E^-T solve, a pair's second member the
  // conjugate of its first (equal magnitudes). No LU of psi (the Eigen path's FullPivLU estimate is
  // of the same quantity). Numerically singular like FullPivLU: 1/cond below n * epsilon.
  r.condition = invertible ? one_norm(r.modes.right) * inverse_norm : std::numeric_limits<double>::infinity();
  if (!(r.condition < 1.0 / (static_cast<double>(m) * kEpsilon))) invertible = false;

  r.diagonalized = check_matrix(F, r.modes.left, r.modes.right, pair_second);
  r.off_diagonal = off_diagonal_measure(r.diagonalized, r.modes.eigenvalues, options.orthogonality_tolerance);
  r.diagonalizes = invertible && r.off_diagonal <= options.orthogonality_tolerance;
  add_condition_warning(r, options);
  return r;
}

// D = E^-1 F, checked, with E's factorisation (the left vectors need it again).
template <typename MatT>
std::pair<Lu<typename MatT::Scalar>, MatT> dynamic_matrix(const MatT& E, const MatT& F, const std::string& subject) {
  check_pencil(E, F, subject);
  Lu<typename MatT::Scalar> e_lu = factor_pencil_e(E, subject);
  require_regular(e_lu, subject);
  MatT D = F;
  lu_solve(e_lu, 'N', D, subject);
  if (!D.allFinite()) throw NumericalError(subject, "the dynamic matrix E^-1 F is not finite");
  return {std::move(e_lu), std::move(D)};
}

}  // namespace

CMat transpose_times(const CMat& a, const CMat& b) {
  CMat c(a.cols(), b.cols());
  const cplx one(1, 0), zero(0, 0);
  cblas_zgemm(CblasColMajor, CblasTrans, CblasNoTrans, to_int(a.cols()), to_int(b.cols()), to_int(a.rows()), &one,
              a.data(), to_int(a.rows()), b.data(), to_int(b.rows()), &zero, c.data(), to_int(c.rows()));
  return c;
}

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

  // dgeev stores a complex pair (wi > 0 first) as columns v_j +- i v_{j+1}, for both sides.
  CVec values(n);
  CMat right(n, n), left(n, n);
  for (Eigen::Index k = 0; k < n;) {
    if (wi(k) != 0 && k + 1 < n) {
      values(k) = cplx(wr(k), wi(k));
      values(k + 1) = cplx(wr(k + 1), wi(k + 1));
      right.col(k).real() = vr.col(k);
      right.col(k).imag() = vr.col(k + 1);
      right.col(k + 1) = right.col(k).conjugate();
      left.col(k).real() = vl.col(k);
      left.col(k).imag() = vl.col(k + 1);
      left.col(k + 1) = left.col(k).conjugate();
      k += 2;
    } else {
      values(k) = cplx(wr(k), 0);
      right.col(k) = vr.col(k).cast<cplx>();
      left.col(k) = vl.col(k).cast<cplx>();
      k += 1;
    }
  }
  return finish_lapack(F, e_lu, std::move(values), std::move(right), std::move(left), trace, true, subject, options);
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
  return finish_lapack(F, e_lu, std::move(values), std::move(right), std::move(left), trace, false, subject, options);
}

}  // namespace dynalist::solve::detail
