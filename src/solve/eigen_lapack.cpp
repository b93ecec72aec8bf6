// The LAPACK backend of solve_real/solve_complex (the large systems), the only file of the eigen
// module that calls LAPACK and BLAS (blas.hpp): getrf/gecon/getrs for E (E = blockdiag(I, M) factors
// only M); for a real D dgeev's own steps (dgebal, dgehrd, dorghr, dhseqr, dtrevc3, dgebak) so that
// the Schur form on the way is kept for the near-defective blocks; zgeev for a complex D; BLAS gemm
// for the check chi^T F psi. Every O(n^3) step runs at BLAS speed; nothing is inverted densely.
#include <Eigen/SparseCore>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#include "blas.hpp"
#include "eigen_internal.hpp"

// LAPACK's blocked eigenvector routine (3.6.1 on; what dgeev calls), which LAPACKE does not wrap.
extern "C" void dtrevc3_(const char* side, const char* howmny, lapack_logical* select, const lapack_int* n,
                         const double* t, const lapack_int* ldt, double* vl, const lapack_int* ldvl, double* vr,
                         const lapack_int* ldvr, const lapack_int* mm, lapack_int* m, double* work,
                         const lapack_int* lwork, lapack_int* info, std::size_t side_len, std::size_t howmny_len);

namespace dynalist::solve {
namespace detail {
namespace {

void check_info(lapack_int info, const char* routine, const std::string& subject) {
  if (info < 0)
    throw NumericalError(subject, std::string("LAPACK ") + routine + " rejected argument " + std::to_string(-info));
}

// The real and complex routines behind one name, so the backend is written once.
lapack_int getrf(lapack_int n, double* a, lapack_int* p) { return LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, a, n, p); }
lapack_int getrf(lapack_int n, cplx* a, lapack_int* p) { return LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, a, n, p); }
lapack_int gecon(lapack_int n, const double* a, double norm, double* rcond) {
  return LAPACKE_dgecon(LAPACK_COL_MAJOR, '1', n, a, n, norm, rcond);
}
lapack_int gecon(lapack_int n, const cplx* a, double norm, double* rcond) {
  return LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', n, a, n, norm, rcond);
}
lapack_int getrs(char t, lapack_int n, lapack_int m, const double* a, const lapack_int* p, double* b, lapack_int ldb) {
  return LAPACKE_dgetrs(LAPACK_COL_MAJOR, t, n, m, a, n, p, b, ldb);
}
lapack_int getrs(char t, lapack_int n, lapack_int m, const cplx* a, const lapack_int* p, cplx* b, lapack_int ldb) {
  return LAPACKE_zgetrs(LAPACK_COL_MAJOR, t, n, m, a, n, p, b, ldb);
}

// E = blockdiag(I, M) with M (all of E without the identity block) LU-factored; E is singular to
// working precision when getrf meets a zero pivot or rcond_1(M) < eps. Solves act on the trailing rows.
template <class Scalar>
class LapackPencil final : public PencilOps<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> {
 public:
  using MatS = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  LapackPencil(const MatS& e, const MatS& f, const std::string& subject)
      : f_(f), subject_(subject), h_(leading_identity(e)), lu_(e.bottomRightCorner(e.rows() - h_, e.cols() - h_)) {
    f_shifts_ = h_ > 0 && f.topLeftCorner(h_, h_).isZero(0.0) && f.topRightCorner(h_, h_) == MatS::Identity(h_, h_);
    const Eigen::Index top = f_shifts_ ? h_ : 0, rows = f.rows() - top;
    // Counted first, so that a dense F is not copied into a sparse matrix only to be dropped.
    if ((f.bottomRows(rows).array() != Scalar(0)).count() < rows * f.cols() / kSparseFrom)
      f_sparse_ = f.bottomRows(rows).sparseView();
    const lapack_int b = to_int(lu_.rows());
    pivots_.resize(static_cast<std::size_t>(b));
    const double norm = lu_.cwiseAbs().colwise().sum().maxCoeff();
    lapack_int info = getrf(b, lu_.data(), pivots_.data());
    check_info(info, "getrf", subject);
    double rcond = 0;
    if (info == 0) check_info(gecon(b, lu_.data(), norm, &rcond), "gecon", subject);
    if (info > 0 || !(rcond >= std::numeric_limits<double>::epsilon()))
      throw NumericalError(subject, "the E matrix of the eigenproblem is singular");
  }

  // x <- op(E)^-1 x, op = 'N' or 'T'.
  void solve(char trans, MatS& x) const {
    check_info(getrs(trans, to_int(lu_.rows()), to_int(x.cols()), lu_.data(), pivots_.data(), x.data() + h_,
                     to_int(x.rows())),
               "getrs", subject_);
  }
  void solve_transposed(MatS& x) const override { solve('T', x); }
  // With F's first h rows [0 I] exactly (the first-order form's q' = q'), F psi's first h rows are
  // psi's last h, copied, and only F's last rows multiply: the same numbers as the whole product,
  // which any other F takes. The rows that multiply do so as a sparse matrix when they hold few
  // non-zeros (a long train's K and C: a few a row), O(nnz) a column instead of gemm's O(n^2).
  void check_product(const MatS& chi, Eigen::Ref<const MatS> psi, MatS& x) const override {
    const Eigen::Index n = f_.rows(), top = f_shifts_ ? h_ : 0;
    product_.resize(n, psi.cols());
    product_.topRows(top) = psi.bottomRows(top);
    if (f_sparse_.nonZeros() > 0)
      product_.bottomRows(n - top).noalias() = f_sparse_ * psi;
    else
      gemm<MatS>(Op::none, f_.bottomRows(n - top), Op::none, psi, 0.0, product_.bottomRows(n - top));
    x.resize(chi.cols(), psi.cols());
    gemm<MatS>(Op::transpose, chi, Op::none, product_, 0.0, x);
  }
  // Hands M's factors on (the pencil cannot solve afterwards).
  void release_factors(RealSchurForm& s) {
    s.m_lu = std::move(lu_);
    s.m_pivots = std::move(pivots_);
    s.identity_rows = h_;
  }

 private:
  const MatS& f_;
  const std::string& subject_;
  Eigen::Index h_;
  bool f_shifts_ = false;  // F = [0 I; F_21 F_22] with E's identity block
  // F's rows that multiply in check_product, when fewer than 1 in kSparseFrom of their entries are
  // non-zero; else empty (gemm).
  static constexpr Eigen::Index kSparseFrom = 16;
  Eigen::SparseMatrix<Scalar> f_sparse_;
  MatS lu_;
  std::vector<lapack_int> pivots_;
  mutable MatS product_;  // F psi of check_product
};

// D = E^-1 F, checked.
template <class MatS>
MatS dynamic_matrix(const LapackPencil<typename MatS::Scalar>& pencil, const MatS& F, const std::string& subject) {
  MatS d = F;
  pencil.solve('N', d);
  if (!d.allFinite()) throw NumericalError(subject, "the dynamic matrix E^-1 F is not finite");
  return d;
}

void check_geev(lapack_int info, const char* routine, const std::string& subject) {
  check_info(info, routine, subject);
  if (info > 0) throw NumericalError(subject, "the QR algorithm did not converge for the dynamic matrix");
}

// D = E^-1 F's trace and the real Schur form of the balanced D by dgeev's steps: dgebal ('B': permute
// and scale), dgehrd, dorghr, dhseqr with Schur vectors, with T's eigenvalues in dgeev's order. The
// pencil keeps M's factors until release_factors.
std::shared_ptr<RealSchurForm> schur_of_pencil(const LapackPencil<double>& pencil, const Mat& F,
                                               const std::string& subject, cplx& trace) {
  Mat d = dynamic_matrix(pencil, F, subject);
  trace = cplx(d.trace(), 0);
  const lapack_int n = to_int(d.rows());
  auto s = std::make_shared<RealSchurForm>();
  Vec wr(n), wi(n);
  s->balance = Vec(n);
  check_info(LAPACKE_dgebal(LAPACK_COL_MAJOR, 'B', n, d.data(), n, &s->ilo, &s->ihi, s->balance.data()), "dgebal",
             subject);
  Vec tau(std::max<lapack_int>(1, n - 1));
  check_info(LAPACKE_dgehrd(LAPACK_COL_MAJOR, n, s->ilo, s->ihi, d.data(), n, tau.data()), "dgehrd", subject);
  s->q = d;
  check_info(LAPACKE_dorghr(LAPACK_COL_MAJOR, n, s->ilo, s->ihi, s->q.data(), n, tau.data()), "dorghr", subject);
  check_geev(LAPACKE_dhseqr(LAPACK_COL_MAJOR, 'S', 'V', n, s->ilo, s->ihi, d.data(), n, wr.data(), wi.data(),
                            s->q.data(), n),
             "dhseqr", subject);
  s->t = std::move(d);
  s->eigenvalues = CVec(n);
  s->eigenvalues.real() = wr;
  s->eigenvalues.imag() = wi;
  return s;
}

}  // namespace

EigenResult solve_real_lapack(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options) {
  check_pencil(E, F, subject);
  LapackPencil<double> pencil(E, F, subject);
  cplx trace;
  std::shared_ptr<RealSchurForm> schur = schur_of_pencil(pencil, F, subject, trace);
  const lapack_int n = to_int(schur->eigenvalues.size());
  // Both vector sets from T, back-transformed by Q and then by the balancing, as dgeev does; the
  // right ones in place of Q unless the Schur form is kept.
  Mat vl = schur->q, vr = options.keep_schur ? schur->q : std::move(schur->q);
  const auto trevc = [&](double* work, lapack_int lwork) {
    lapack_int used = 0, info = 0;
    lapack_logical unused_select = 0;
    dtrevc3_("B", "B", &unused_select, &n, schur->t.data(), &n, vl.data(), &n, vr.data(), &n, &n, &used, work, &lwork,
             &info, 1, 1);
    check_info(info, "dtrevc3", subject);
  };
  double size = 0;
  trevc(&size, -1);  // the workspace query
  Vec work(std::max<Eigen::Index>(1, static_cast<Eigen::Index>(size)));
  trevc(work.data(), to_int(work.size()));
  schur->balance_right(vr);
  schur->balance_left(vl);
  if (!options.keep_schur) schur->t = Mat();
  EigenResult r = finish_basis<Mat>(pencil, schur->eigenvalues, std::move(vr), std::move(vl), trace, EigenBackend::lapack,
                                    options.keep_check);
  if (options.keep_schur) {
    pencil.release_factors(*schur);
    r.schur = std::move(schur);
  }
  return r;
}

EigenResult solve_complex_lapack(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options) {
  check_pencil(E, F, subject);
  const LapackPencil<cplx> pencil(E, F, subject);
  CMat d = dynamic_matrix(pencil, F, subject);
  const lapack_int n = to_int(d.rows());
  const cplx trace = d.trace();
  CVec values(n);
  CMat right(n, n), left(n, n);
  check_geev(LAPACKE_zgeev(LAPACK_COL_MAJOR, 'V', 'V', n, d.data(), n, values.data(), left.data(), n, right.data(), n),
             "zgeev", subject);
  d.resize(0, 0);
  return finish_basis<CMat>(pencil, std::move(values), std::move(right), std::move(left), trace, EigenBackend::lapack,
                            options.keep_check);
}

}  // namespace detail

std::shared_ptr<RealSchurForm> real_schur_form(const Mat& E, const Mat& F, const std::string& subject) {
  detail::check_pencil(E, F, subject);
  detail::LapackPencil<double> pencil(E, F, subject);
  cplx trace;
  std::shared_ptr<RealSchurForm> schur = detail::schur_of_pencil(pencil, F, subject, trace);
  pencil.release_factors(*schur);
  return schur;
}

}  // namespace dynalist::solve
