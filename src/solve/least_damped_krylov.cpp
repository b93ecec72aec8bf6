// Complex Krylov-Schur: Arnoldi with two-pass classical Gram-Schmidt, Schur form of the
// projected matrix (Eigen ComplexSchur), reordering of the kept Ritz values to the top (LAPACK
// ztrsen) and truncation, until the wanted Ritz pairs have small residuals.
#include "least_damped_krylov.hpp"

#include <complex>
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <Eigen/Eigenvalues>

#include "dynalist/core/error.hpp"

namespace dynalist::solve::detail {
namespace {

// Deterministic fill for a restart vector after an (exact) invariant subspace: no global state.
void fill_pseudo_random(CVec& w, std::uint64_t& state) {
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    double part[2];
    for (double& p : part) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      p = static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5;
    }
    w(i) = cplx(part[0], part[1]);
  }
}

// w <- w - V V^H w twice (CGS2: orthogonal to working precision); returns the coefficients.
CVec orthogonalise(const Eigen::Ref<const CMat>& basis, CVec& w) {
  CVec h = basis.adjoint() * w;
  w.noalias() -= basis * h;
  CVec h2 = basis.adjoint() * w;
  w.noalias() -= basis * h2;
  return h + h2;
}

// Eigenvector of the upper-triangular T (leading `size` block) for its p-th diagonal entry.
CVec triangular_eigenvector(const CMat& T, Eigen::Index p, Eigen::Index size) {
  CVec y = CVec::Zero(size);
  const cplx theta = T(p, p);
  const double tiny = std::numeric_limits<double>::epsilon() * std::max(std::abs(theta), 1e-300);
  y(p) = 1;
  for (Eigen::Index i = p - 1; i >= 0; --i) {
    cplx s = 0;
    for (Eigen::Index l = i + 1; l <= p; ++l) s += T(i, l) * y(l);
    cplx d = T(i, i) - theta;
    if (std::abs(d) < tiny) d = tiny;  // a repeated Ritz value: perturb, as LAPACK ztrevc does
    y(i) = -s / d;
  }
  return y / y.norm();
}

}  // namespace

KrylovResult krylov_schur(const std::function<void(const CVec&, CVec&)>& op, const CVec& start,
                          const KrylovOptions& options, const std::string& subject) {
  const Eigen::Index dim = start.size();
  if (dim == 0) throw NumericalError(subject, "Krylov iteration on an empty operator");
  const Eigen::Index ncv = std::min<Eigen::Index>(std::max<Eigen::Index>(options.basis, options.wanted + 1), dim);
  const Eigen::Index nev = std::clamp<Eigen::Index>(options.wanted, 1, ncv);
  // Keep half the unwanted Ritz vectors at a restart (Stewart's advice), but leave room to grow.
  const Eigen::Index keep = std::max(nev, std::min(ncv - 1, nev + (ncv - nev) / 2));

  CMat V = CMat::Zero(dim, ncv + 1);
  CMat H = CMat::Zero(ncv + 1, ncv);
  const double start_norm = start.norm();
  if (!(start_norm > 0) || !std::isfinite(start_norm))
    throw NumericalError(subject, "Krylov iteration: the start vector is zero or not finite");
  V.col(0) = start / start_norm;
  std::uint64_t seed = 0x9e3779b97f4a7c15ULL;

  KrylovResult out;
  CVec w(dim);
  Eigen::Index k = 0;
  for (int restart = 0;; ++restart) {
    for (Eigen::Index j = k; j < ncv; ++j) {
      op(V.col(j), w);
      ++out.operator_applications;
      if (!w.allFinite()) throw NumericalError(subject, "Krylov iteration: the operator returned a non-finite vector");
      const double w_norm = w.norm();
      H.col(j).head(j + 1) = orthogonalise(V.leftCols(j + 1), w);
      const double beta = w.norm();
      if (beta > 1e-12 * w_norm) {
        H(j + 1, j) = beta;
        V.col(j + 1) = w / beta;
        continue;
      }
      // Invariant subspace: its Ritz values are exact; go on in a fresh direction.
      H(j + 1, j) = 0;
      V.col(j + 1).setZero();
      if (j + 1 < dim) {
        fill_pseudo_random(w, seed);
        orthogonalise(V.leftCols(j + 1), w);
        V.col(j + 1) = w / w.norm();
      }
    }

    Eigen::ComplexSchur<CMat> schur(H.topRows(ncv));
    if (schur.info() != Eigen::Success)
      throw NumericalError(subject, "Krylov iteration: the Schur form of the projected matrix did not converge");
    CMat T = schur.matrixT();
    CMat U = schur.matrixU();
    // Bring the `keep` largest |theta| to the top (ztrsen keeps T upper triangular, U unitary).
    std::vector<Eigen::Index> by_size(static_cast<std::size_t>(ncv));
    std::iota(by_size.begin(), by_size.end(), 0);
    std::stable_sort(by_size.begin(), by_size.end(),
                     [&](Eigen::Index a, Eigen::Index b) { return std::abs(T(a, a)) > std::abs(T(b, b)); });
    std::vector<lapack_logical> select(static_cast<std::size_t>(ncv), 0);
    for (Eigen::Index i = 0; i < keep; ++i) select[static_cast<std::size_t>(by_size[static_cast<std::size_t>(i)])] = 1;
    CVec reordered(ncv);
    lapack_int selected = 0;
    double s_unused = 0, sep_unused = 0;
    const lapack_int n_int = static_cast<lapack_int>(ncv);
    const lapack_int info = LAPACKE_ztrsen(LAPACK_COL_MAJOR, 'N', 'V', select.data(), n_int, T.data(), n_int, U.data(),
                                           n_int, reordered.data(), &selected, &s_unused, &sep_unused);
    if (info != 0)
      throw NumericalError(subject, "Krylov iteration: LAPACK ztrsen failed (info " + std::to_string(info) + ")");
    const CVec b = (H(ncv, ncv - 1) * U.row(ncv - 1)).transpose();  // residual row of the Krylov-Schur relation

    // Convergence of the nev largest among the kept Ritz values: ||S z - theta z|| = |b^T y|.
    std::vector<Eigen::Index> kept(static_cast<std::size_t>(keep));
    std::iota(kept.begin(), kept.end(), 0);
    std::stable_sort(kept.begin(), kept.end(),
                     [&](Eigen::Index a, Eigen::Index c) { return std::abs(T(a, a)) > std::abs(T(c, c)); });
    CMat Y(keep, nev);
    int converged = 0;
    for (Eigen::Index i = 0; i < nev; ++i) {
      const Eigen::Index p = kept[static_cast<std::size_t>(i)];
      Y.col(i) = triangular_eigenvector(T, p, keep);
      const double residual = std::abs(b.head(keep).dot(Y.col(i).conjugate()));  // b^T y
      if (residual <= options.tolerance * std::abs(T(p, p))) ++converged;
    }
    if (converged == nev || H(ncv, ncv - 1) == cplx(0, 0)) {
      const CMat Z = V.leftCols(ncv) * (U.leftCols(keep) * Y);
      out.values.resize(nev);
      out.vectors.resize(dim, nev);
      for (Eigen::Index i = 0; i < nev; ++i) {
        out.values(i) = T(kept[static_cast<std::size_t>(i)], kept[static_cast<std::size_t>(i)]);
        out.vectors.col(i) = Z.col(i) / Z.col(i).norm();
      }
      out.restarts = restart;
      return out;
    }
    if (restart >= options.max_restarts)
      throw NumericalError(subject, "the Krylov iteration did not converge in " + std::to_string(options.max_restarts) +
                                        " restarts (" + std::to_string(converged) + " of " + std::to_string(nev) +
                                        " modes)");
    // Truncate to the kept Schur vectors: S V_k = V_k T_kk + v b^T, then extend again.
    const CMat kept_basis = V.leftCols(ncv) * U.leftCols(keep);
    const CVec next = V.col(ncv);
    V.leftCols(keep) = kept_basis;
    V.col(keep) = next;
    H.setZero();
    H.topLeftCorner(keep, keep) = T.topLeftCorner(keep, keep).triangularView<Eigen::Upper>();
    H.row(keep).head(keep) = b.head(keep).transpose();
    k = keep;
  }
}

}  // namespace dynalist::solve::detail
