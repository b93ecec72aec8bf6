// Pieces shared by the Eigen (small) and LAPACK (large) paths of solve_real/solve_complex, so
// both give the same ordering, exact conjugate pairs, orthogonality measure and warnings.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/eigen.hpp"

namespace dynalist::solve::detail {

// Every entry finite, in one vectorised pass: x * 0 is 0 for a finite x and NaN for an infinite or
// NaN one, and a NaN makes the sum NaN. (Eigen's allFinite compares entry by entry, scalar: 1.6 us
// of a 32 x 32 solve for the pencil alone.)
template <class M>
bool all_finite(const Eigen::DenseBase<M>& a) {
  return (a.derived().array() * 0.0).sum() == typename M::Scalar(0.0);
}

template <class M>
void check_pencil(const M& E, const M& F, const std::string& subject) {
  if (E.rows() == 0 || E.rows() != E.cols() || F.rows() != E.rows() || F.cols() != E.cols())
    throw NumericalError(subject, "the E and F matrices of the eigenproblem are not square of one size");
  if (!all_finite(E) || !all_finite(F))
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

// |a_ij| for the 1-norms below: complex magnitudes as sqrt(re^2 + im^2), vectorised, instead of
// std::abs (hypot, n^2 calls: 10% of a 32 x 32 solve). Entries beyond 1e154 would overflow to
// infinity, which only makes an absurd matrix look singular.
template <class M>
auto magnitudes(const M& a) {
  if constexpr (Eigen::NumTraits<typename M::Scalar>::IsComplex)
    return a.cwiseAbs2().cwiseSqrt();
  else
    return a.cwiseAbs();
}

template <class M>
double one_norm(const M& a) {
  return magnitudes(a).colwise().sum().maxCoeff();
}

// For a finite a (checked before): a sum of magnitudes is 0 exactly when every term is, and sums
// vectorise.
template <class Segment>
bool exactly_zero(const Segment& segment) {
  return segment.size() == 0 || segment.cwiseAbs().sum() == 0.0;
}

// The size h of a leading identity block when a = blockdiag(I_h, B) exactly, h = n/2 (the
// first-order form E = blockdiag(I, M) of x = [q ; q']); 0 otherwise.
template <class Scalar>
Eigen::Index leading_identity(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& a) {
  const Eigen::Index n = a.rows(), h = n / 2;
  if (n < 2 || n % 2 != 0) return 0;
  for (Eigen::Index j = 0; j < h; ++j)
    if (a(j, j) != Scalar(1.0) || !exactly_zero(a.col(j).head(j)) || !exactly_zero(a.col(j).segment(j + 1, n - j - 1)))
      return 0;
  for (Eigen::Index j = h; j < n; ++j)
    if (!exactly_zero(a.col(j).head(h))) return 0;
  return h;
}

// M of E = blockdiag(I_h, M) when M is diagonal with real entries (lumped masses): its diagonal;
// empty otherwise (or h = 0). Such an E is solved by dividing rows, which is exact: D is then F's
// rows divided by the masses, bit for bit, and no LU is formed.
template <class Scalar>
Vec real_diagonal_block(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& e, Eigen::Index h) {
  const Eigen::Index b = e.rows() - h;
  if (h == 0) return {};
  const auto m = e.bottomRightCorner(b, b);
  Vec d(b);
  for (Eigen::Index j = 0; j < b; ++j) {
    if (std::imag(m(j, j)) != 0 || !exactly_zero(m.col(j).head(j)) || !exactly_zero(m.col(j).tail(b - j - 1)))
      return {};
    d(j) = std::real(m(j, j));
  }
  return d;
}

// The trailing d.size() rows of x divided by d, a real or complex x (each part divided: the same
// bits as x / d).
template <class X>
void divide_trailing_rows(X& x, const Vec& d) {
  auto rows = x.bottomRows(d.size());
  if constexpr (Eigen::NumTraits<typename X::Scalar>::IsComplex) {
    rows.real().array().colwise() /= d.array();
    rows.imag().array().colwise() /= d.array();
  } else {
    rows.array().colwise() /= d.array();
  }
}

// A real linear operation on complex columns x: the real and imaginary parts side by side as 2m
// real columns, one call of op (a Mat -> Mat of the same column count), split again. What a real
// E or F does to complex vectors, at real-kernel speed.
template <class X, class Op>
CMat through_real_parts(const X& x, Op op) {
  const Eigen::Index m = x.cols();
  Mat parts(x.rows(), 2 * m);
  parts.leftCols(m) = x.real();
  parts.rightCols(m) = x.imag();
  const Mat done = op(parts);
  CMat out(done.rows(), m);
  out.real() = done.leftCols(m);
  out.imag() = done.rightCols(m);
  return out;
}

// How a path applies E^-T and F in finish_basis. The LAPACK path uses getrs and BLAS gemm; the
// Eigen path uses Eigen's own kernels, so small systems (every sample deck) give the same bits on
// every x86-64 machine: OpenBLAS picks its kernels by the CPU at run time.
class PencilOps {
 public:
  virtual ~PencilOps() = default;
  virtual void solve_transposed(CMat& x) const = 0;                      // x <- E^-T x
  virtual CMat f_times(const CMat& psi) const = 0;                       // F psi
  // F x for a real F and real x (the real-form probes); the real pencils multiply in real arithmetic.
  virtual Mat f_times_real(const Mat& x) const { return f_times(CMat(x.cast<cplx>())).real(); }
  virtual CMat transpose_times(const CMat& a, const CMat& b) const = 0;  // a^T b
};

// Right vectors psi and left eigenvectors y (y_k^H D = lambda_k y_k^H, of any scale) -> the
// ordered, exactly paired, biorthonormal basis chi^T E psi = I, with cond_1(psi) and the
// chi^T F psi check (eigen_basis.cpp).
EigenResult finish_basis(const PencilOps& pencil, CVec values, CMat right, CMat left_y, cplx trace, bool real_system,
                         const char* backend, const EigenOptions& options);

// The probes' estimate of a bound on off_diagonal_measure (eigen_probe.cpp) when they pass the
// basis without the exact chi^T F psi: at most tolerance / 100 by a first stage of probes, else at
// most tolerance / 10 by a second. nullopt: the exact product must judge.
inline constexpr double kProbeLimit = 1e-1;  // the largest estimate a pass reports, over tolerance
std::optional<double> probe_passes(const PencilOps& pencil, const ModalBasis& modes,
                                   const std::vector<bool>& pair_second, bool real_system, double tolerance);

// One side's eigenvectors in dgeev's layout (a complex pair, wi > 0 first, as columns
// v_j +- i v_{j+1}) as complex columns. Eigen's real pseudo-eigenvectors use the same layout.
// Any matrix expression: the Eigen path passes the rows of V^-1 as a transpose, not a copy.
template <class Derived>
CMat unpack_real_vectors(const Vec& wi, const Eigen::MatrixBase<Derived>& v) {
  const Eigen::Index n = wi.size();
  CMat out(v.rows(), n);
  for (Eigen::Index k = 0; k < n;) {
    if (wi(k) != 0 && k + 1 < n) {
      out.col(k).real() = v.col(k);
      out.col(k).imag() = v.col(k + 1);
      out.col(k + 1) = out.col(k).conjugate();
      k += 2;
    } else {
      out.col(k) = v.col(k).template cast<cplx>();
      k += 1;
    }
  }
  return out;
}

// The two paths: LAPACK dgeev/zgeev with left and right vectors (eigen_lapack.cpp), and Eigen's
// Hessenberg-QR with left vectors from psi^-1 (eigen_hqr.cpp). Both check the pencil.
EigenResult solve_real_lapack(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options);
EigenResult solve_complex_lapack(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options);
EigenResult solve_real_hqr(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options);
EigenResult solve_complex_hqr(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options);

}  // namespace dynalist::solve::detail
