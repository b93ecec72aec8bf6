// The Eigen path of solve_real/solve_complex (the small systems, every sample deck): Eigen's
// Hessenberg-QR (EigenSolver / ComplexEigenSolver) of D = E^-1 F, left vectors from the rows of
// psi^-1, finished by eigen_basis.cpp. Only Eigen's own kernels run here, never OpenBLAS, so the
// listings come out the same on every machine.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <limits>
#include <string>
#include <type_traits>

#include "dynalist/core/error.hpp"
#include "eigen_internal.hpp"

namespace dynalist::solve::detail {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// E factored by Eigen's FullPivLU, of M alone when E = blockdiag(I, M), or not at all when M is
// diagonal (divided by); F kept for the check.
template <class Scalar>
class EigenPencil final : public PencilOps {
 public:
  using MatS = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  EigenPencil(const MatS& e, const MatS& f, const std::string& subject)
      : f_(f), h_(leading_identity(e)), diagonal_(real_diagonal_block(e, h_)) {
    const Eigen::Index b = e.rows() - h_;
    if (diagonal_.size() == 0) lu_.compute(e.bottomRightCorner(b, b));
    if (!regular(e.rows())) throw NumericalError(subject, "the E matrix of the eigenproblem is singular");
  }

  MatS dynamic_matrix(const std::string& subject) const {
    MatS d = f_;
    const Eigen::Index b = d.rows() - h_;
    if (diagonal_.size() > 0)
      divide_trailing_rows(d, diagonal_);
    else
      d.bottomRows(b) = lu_.solve(f_.bottomRows(b));
    if (!all_finite(d)) throw NumericalError(subject, "the dynamic matrix E^-1 F is not finite");
    return d;
  }

  void solve_transposed(CMat& x) const override {
    const Eigen::Index b = x.rows() - h_;
    if (diagonal_.size() > 0) {
      divide_trailing_rows(x, diagonal_);  // a diagonal M is its own transpose
    } else if constexpr (std::is_same_v<Scalar, double>) {
      x.bottomRows(b) =
          through_real_parts(x.bottomRows(b), [&](const Mat& parts) { return Mat(lu_.transpose().solve(parts)); });
    } else {
      x.bottomRows(b) = lu_.transpose().solve(x.bottomRows(b)).eval();
    }
  }
  CMat f_times(const CMat& psi) const override {
    if constexpr (std::is_same_v<Scalar, double>) {
      return through_real_parts(psi, [&](const Mat& parts) { return Mat(f_ * parts); });
    } else {
      return f_ * psi;
    }
  }

  Mat f_times_real(const Mat& x) const override {
    if constexpr (std::is_same_v<Scalar, double>)
      return f_ * x;
    else
      return PencilOps::f_times_real(x);
  }

  // (Ar + i Ai)^T (Br + i Bi) as one real product [Ar Ai]^T [Br Bi]: the same flops, but Eigen's
  // real kernels run about twice as fast as its complex ones.
  CMat transpose_times(const CMat& a, const CMat& b) const override {
    const Eigen::Index p = a.cols(), q = b.cols();
    Mat ap(a.rows(), 2 * p), bp(b.rows(), 2 * q);
    ap << a.real(), a.imag();
    bp << b.real(), b.imag();
    const Mat blocks = ap.transpose() * bp;  // [Ar'Br Ar'Bi; Ai'Br Ai'Bi]
    CMat out(p, q);
    out.real() = blocks.topLeftCorner(p, q) - blocks.bottomRightCorner(p, q);
    out.imag() = blocks.topRightCorner(p, q) + blocks.bottomLeftCorner(p, q);
    return out;
  }

 private:
  // FullPivLU's rank rule applied to the whole E = blockdiag(I, M), whose pivots are M's (a
  // diagonal M's entries) and the identity's 1s: regular when every pivot exceeds n eps times the
  // largest. The same verdict as factoring E itself, which model::mass_scale_problem predicts from
  // the deck (1 / (2 NFREE eps)).
  bool regular(Eigen::Index n) const {
    const Vec pivots = diagonal_.size() > 0 ? Vec(diagonal_.cwiseAbs()) : Vec(lu_.matrixLU().diagonal().cwiseAbs());
    const double largest = std::max(h_ > 0 ? 1.0 : 0.0, pivots.size() > 0 ? pivots.maxCoeff() : 0.0);
    const double cut = kEpsilon * static_cast<double>(n) * largest;
    if (h_ > 0 && !(1.0 > cut)) return false;
    if (diagonal_.size() == 0 && lu_.nonzeroPivots() != lu_.rows()) return false;
    return (pivots.array() > cut).all();
  }

  const MatS& f_;
  Eigen::Index h_;
  Vec diagonal_;  // M's diagonal when M is diagonal; lu_ is then unused
  Eigen::FullPivLU<MatS> lu_;
};

// V^-1, or V's pseudo-inverse when V is singular to working precision (a defective D): then the
// inverse is not finite or its exact cond_1 = ||V||_1 ||V^-1||_1 (O(n^2) once V^-1 is there; no
// rcond estimate's extra solves) exceeds 1 / (n eps). Partial pivoting: no O(n^3) search of complex
// magnitudes (hypot); finish_basis's exact cond(psi) judges the basis.
template <class M>
M inverse_or_pseudo_inverse(const M& v) {
  M inverse = Eigen::PartialPivLU<M>(v).inverse();
  if (all_finite(inverse) && one_norm(v) * one_norm(inverse) * static_cast<double>(v.rows()) * kEpsilon < 1.0)
    return inverse;
  return Eigen::CompleteOrthogonalDecomposition<M>(v).pseudoInverse();
}

// Eigen's Hessenberg-QR with eigenvectors, of the real or the complex Schur form.
template <class Solver, class MatS>
void decompose(Solver& es, const MatS& d, const std::string& subject, const EigenOptions& options) {
  if (options.max_iterations > 0) es.setMaxIterations(options.max_iterations);
  es.compute(d, true);
  if (es.info() != Eigen::Success)
    throw NumericalError(subject, "the QR algorithm did not converge for the dynamic matrix");
}

}  // namespace

EigenResult solve_real_hqr(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options) {
  check_pencil(E, F, subject);
  const EigenPencil<double> pencil(E, F, subject);
  const Mat D = pencil.dynamic_matrix(subject);
  Eigen::EigenSolver<Mat> es;
  decompose(es, D, subject, options);
  const cplx trace(D.trace(), 0);
  // Eigen's real pseudo-eigenvectors V (D V = V blockdiag) are in dgeev's layout: a pair, positive
  // imaginary part first, is a +- i b in columns j, j + 1. The rows w of V^-1 are then left vectors
  // in the same layout: row j of Psi^-1 is (w_a - i w_b) / 2, so y_j = (w_a + i w_b)^T.
  const Mat v_inverse = inverse_or_pseudo_inverse(es.pseudoEigenvectors());
  CMat left = unpack_real_vectors(es.eigenvalues().imag(), v_inverse.transpose());
  return finish_basis(pencil, es.eigenvalues(), es.eigenvectors(), std::move(left), trace, true, "eigen", options);
}

EigenResult solve_complex_hqr(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options) {
  check_pencil(E, F, subject);
  const EigenPencil<cplx> pencil(E, F, subject);
  const CMat D = pencil.dynamic_matrix(subject);
  Eigen::ComplexEigenSolver<CMat> es;
  decompose(es, D, subject, options);
  CMat left = inverse_or_pseudo_inverse(es.eigenvectors()).adjoint();  // y_k = (row k of Psi^-1)^H
  return finish_basis(pencil, es.eigenvalues(), es.eigenvectors(), std::move(left), D.trace(), false, "eigen", options);
}

}  // namespace dynalist::solve::detail
