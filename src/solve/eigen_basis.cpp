// The tail both eigen paths share (eigen_lapack.cpp, eigen_hqr.cpp): right and left eigenvectors
// -> the ordered, paired, biorthonormal basis, its exact cond_1(psi) and the chi^T F psi check (by
// the probes of eigen_probe.cpp, and by the exact product when they cannot pass the basis).
//
// Left vectors. y_k with y_k^H D = lambda_k y_k^H. For lambda_j != lambda_k,
// y_j^H D psi_k = lambda_j y_j^H psi_k = lambda_k y_j^H psi_k, so y_j^H psi_k = 0. With
//   chi_k = E^-T conj(y_k) / (y_k^H psi_k)
// chi_j^T E psi_k = (conj(y_j)^T E^-1) E psi_k / (y_j^H psi_j) = y_j^H psi_k / (y_j^H psi_j) = delta_jk,
// the biorthogonality chi^T E psi = I.
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "eigen_internal.hpp"

namespace dynalist::solve::detail {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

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
CMat check_matrix(const PencilOps& pencil, const CMat& chi, const CMat& psi, const std::vector<bool>& pair_second) {
  const Eigen::Index m = psi.cols();
  const std::vector<Eigen::Index> firsts = first_members(pair_second);
  CMat psi_first(psi.rows(), static_cast<Eigen::Index>(firsts.size()));
  for (Eigen::Index c = 0; c < psi_first.cols(); ++c) psi_first.col(c) = psi.col(firsts[static_cast<std::size_t>(c)]);
  const CMat x_first = pencil.transpose_times(chi, pencil.f_times(psi_first));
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

}  // namespace

EigenResult finish_basis(const PencilOps& pencil, CVec values, CMat right, CMat left_y, cplx trace, bool real_system,
                         const char* backend, const EigenOptions& options) {
  const Eigen::Index m = values.size();
  for (Eigen::Index k = 0; k < m; ++k) {
    double nrm = right.col(k).norm();
    if (nrm > 0) right.col(k) /= nrm;
  }
  EigenResult r;
  r.backend = backend;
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
    if (k == 1) {  // a simple eigenvalue, nearly every one: w = conj(y) / (y^H psi)
      const Eigen::Index c = cluster[0], j = firsts[static_cast<std::size_t>(c)];
      const cplx s = r.modes.left.col(j).dot(r.modes.right.col(j));  // dot conjugates its left side
      if (s == cplx(0, 0)) {
        invertible = false;
        continue;
      }
      w.col(c) = r.modes.left.col(j).conjugate() * (cplx(1.0, 0.0) / s);  // one complex division, not n
      if (!all_finite(w.col(c))) {
        w.col(c).setZero();
        invertible = false;
      }
      continue;
    }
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
    if (!all_finite(wt)) {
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
      row_sums += (paired ? 2.0 : 1.0) * magnitudes(w.col(c));
    }
    inverse_norm = w.rows() ? row_sums.maxCoeff() : 0.0;
  }
  pencil.solve_transposed(w);
  for (Eigen::Index c = 0; c < w.cols(); ++c) r.modes.left.col(firsts[static_cast<std::size_t>(c)]) = w.col(c);
  w.resize(0, 0);
  for (Eigen::Index k = 0; k < m; ++k)
    if (pair_second[static_cast<std::size_t>(k)]) r.modes.left.col(k) = r.modes.left.col(k - 1).conjugate();

  // cond_1(psi) = ||psi||_1 ||psi^-1||_1 exactly, in O(n^2): with chi^T E psi = I, psi^-1 = chi^T E,
  // whose rows are the (E^T chi_k)^T = w_k held before the E^-T solve, a pair's second member the
  // conjugate of its first (equal magnitudes). No LU of psi. Numerically singular like FullPivLU:
  // 1/cond below n * epsilon.
  r.condition = invertible ? one_norm(r.modes.right) * inverse_norm : std::numeric_limits<double>::infinity();
  if (!(r.condition < 1.0 / (static_cast<double>(m) * kEpsilon))) invertible = false;

  const double tolerance = options.orthogonality_tolerance;
  const std::optional<double> estimate = invertible && options.orthogonality_check == OrthogonalityCheck::probe
                                             ? probe_passes(pencil, r.modes, pair_second, real_system, tolerance)
                                             : std::nullopt;
  if (estimate) {
    r.off_diagonal = *estimate;
    r.off_diagonal_exact = false;
  } else {
    r.diagonalized = check_matrix(pencil, r.modes.left, r.modes.right, pair_second);
    r.off_diagonal = off_diagonal_measure(r.diagonalized, r.modes.eigenvalues, tolerance);
  }
  r.diagonalizes = invertible && r.off_diagonal <= tolerance;
  add_condition_warning(r, options);
  return r;
}

}  // namespace dynalist::solve::detail
