// Complex modes of E x' = F x: the backend choice, the Eigen backend (Eigen's Hessenberg-QR of
// D = E^-1 F, left vectors from the rows of psi^-1; only Eigen's own kernels, so small systems give
// the same bits on every machine).
#include "dynalist/solve/eigen.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <limits>
#include <type_traits>

#include "dynalist/core/error.hpp"
#include "eigen_internal.hpp"

namespace dynalist::solve {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// E = blockdiag(I, M) with M factored by FullPivLU (all of E when it has no identity block).
template <class Scalar>
class EigenPencil final : public detail::PencilOps<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> {
 public:
  using MatS = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  EigenPencil(const MatS& e, const MatS& f, const std::string& subject) : f_(f), h_(detail::leading_identity(e)) {
    const Eigen::Index n = e.rows(), b = n - h_;
    lu_.compute(e.bottomRightCorner(b, b));
    // FullPivLU's rank rule on the whole E, whose pivots are M's and the identity's 1s: regular
    // when every pivot exceeds n eps times the largest (model::mass_scale_problem predicts it from
    // the deck).
    const double cut = kEpsilon * static_cast<double>(n) * std::max(h_ > 0 ? 1.0 : 0.0, lu_.maxPivot());
    if (lu_.nonzeroPivots() != b || !(lu_.matrixLU().diagonal().cwiseAbs().array() > cut).all() || (h_ > 0 && !(1.0 > cut)))
      throw NumericalError(subject, "the E matrix of the eigenproblem is singular");
  }

  MatS dynamic_matrix(const std::string& subject) const {
    MatS d = f_;
    d.bottomRows(d.rows() - h_) = lu_.solve(f_.bottomRows(d.rows() - h_));
    if (!d.allFinite()) throw NumericalError(subject, "the dynamic matrix E^-1 F is not finite");
    return d;
  }

  void solve_transposed(MatS& x) const override {
    auto rows = x.bottomRows(x.rows() - h_);
    rows = lu_.transpose().solve(rows).eval();
  }
  void check_product(const MatS& chi, Eigen::Ref<const MatS> psi, MatS& x) const override {
    x.noalias() = chi.transpose() * (f_ * psi);
  }

 private:
  const MatS& f_;
  Eigen::Index h_;
  Eigen::FullPivLU<MatS> lu_;
};

// V^-1, or V's pseudo-inverse when V is singular to working precision (a defective D): the inverse
// is then not finite or its exact cond_1 exceeds 1 / (n eps).
template <class M>
M inverse_or_pseudo_inverse(const M& v) {
  M inverse = Eigen::PartialPivLU<M>(v).inverse();
  const auto one_norm = [](const M& a) { return a.cwiseAbs().colwise().sum().maxCoeff(); };
  if (inverse.allFinite() && one_norm(v) * one_norm(inverse) * static_cast<double>(v.rows()) * kEpsilon < 1.0)
    return inverse;
  return Eigen::CompleteOrthogonalDecomposition<M>(v).pseudoInverse();
}

// The Eigen backend. Eigen's real pseudo-eigenvectors V are packed as dgeev's (eigen_internal.hpp),
// unit as eigenvectors() gives them; the rows w of V^-1 are left vectors in the same layout: row j of
// Psi^-1 is (w_a - i w_b) / 2, so y_j = (w_a + i w_b)^T. A complex D's y_k is (row k of Psi^-1)^H.
template <class MatS>
EigenResult solve_eigen(const MatS& E, const MatS& F, const std::string& subject, const EigenOptions& options) {
  using Scalar = typename MatS::Scalar;
  constexpr bool real = std::is_same_v<Scalar, double>;
  detail::check_pencil(E, F, subject);
  const EigenPencil<Scalar> pencil(E, F, subject);
  MatS D = pencil.dynamic_matrix(subject);
  const cplx trace(D.trace());
  CVec values;
  MatS right, left;
  {  // the solver's Schur form and vectors are freed before the inverse, whose memory they become
    std::conditional_t<real, Eigen::EigenSolver<Mat>, Eigen::ComplexEigenSolver<CMat>> es;
    es.compute(D, true);
    D = MatS();  // the solver holds its own copy
    if (es.info() != Eigen::Success)
      throw NumericalError(subject, "the QR algorithm did not converge for the dynamic matrix");
    values = es.eigenvalues();
    if constexpr (real)
      right = es.pseudoEigenvectors();
    else
      right = es.eigenvectors();
  }
  if constexpr (real) {
    left = inverse_or_pseudo_inverse(right).transpose();
    detail::normalize_packed(right, values);
  } else {
    left = inverse_or_pseudo_inverse(right).adjoint();
  }
  return detail::finish_basis<MatS>(pencil, std::move(values), std::move(right), std::move(left), trace,
                                    EigenBackend::eigen, options.keep_check);
}

// The one place the backend is decided. Eigen is the faster below the crossovers (measured in
// docs/performance.md; its complex QR is the slower from n = 16 on) and the sample listings were
// blessed on it. One rule more for automatic: the Eigen backend's left vectors are the rows of
// psi^-1, which carry cond(psi) eps into every mode's force projection; LAPACK computes them on
// their own. A near-defective result (cond(psi) above 1e6, or a basis that does not diagonalize)
// is therefore redone by LAPACK, as the near-defective blocks of the modal response need.
template <class MatS, class LapackSolve>
EigenResult dispatch(const MatS& E, const MatS& F, const std::string& subject, const EigenOptions& options,
                     LapackSolve lapack_solve) {
  const EigenBackend requested = options.backend;
  constexpr bool real_system = std::is_same_v<typename MatS::Scalar, double>;
  const EigenBackend start = choose_backend(E.rows(), real_system, requested);
  EigenResult r =
      start == EigenBackend::lapack ? lapack_solve(E, F, subject, options) : solve_eigen(E, F, subject, options);
  if (requested == EigenBackend::automatic && start == EigenBackend::eigen && (r.condition > 1e6 || !r.diagonalizes))
    r = lapack_solve(E, F, subject, options);
  r.requested = requested;
  return r;
}

}  // namespace

const char* backend_name(EigenBackend backend) {
  switch (backend) {
    case EigenBackend::automatic: return "automatic";
    case EigenBackend::eigen: return "eigen";
    case EigenBackend::lapack: return "lapack";
  }
  return "?";
}

EigenBackend choose_backend(Eigen::Index n, bool real_system, EigenBackend requested) {
  if (requested != EigenBackend::automatic) return requested;
  return n >= (real_system ? kLapackFromReal : kLapackFromComplex) ? EigenBackend::lapack : EigenBackend::eigen;
}

EigenResult solve_real(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options) {
  EigenResult r = dispatch(E, F, subject, options, detail::solve_real_lapack);
  if (!options.keep_packed) unpack_basis(r.modes);
  return r;
}

EigenResult solve_complex(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options) {
  return dispatch(E, F, subject, options, detail::solve_complex_lapack);
}

}  // namespace dynalist::solve
