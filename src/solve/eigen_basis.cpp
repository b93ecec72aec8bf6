// The tail both backends share: right and left eigenvectors -> the ordered, paired, biorthonormal
// basis, its exact cond_1(psi) and the exact check chi^T F psi.
//
// Left vectors. y_k with y_k^H D = lambda_k y_k^H. For lambda_j != lambda_k,
// y_j^H D psi_k = lambda_j y_j^H psi_k = lambda_k y_j^H psi_k, so y_j^H psi_k = 0. With
//   chi_k = E^-T conj(y_k) / (y_k^H psi_k)
// chi_j^T E psi_k = (conj(y_j)^T E^-1) E psi_k / (y_j^H psi_j) = y_j^H psi_k / (y_j^H psi_j) = delta_jk,
// the biorthogonality chi^T E psi = I.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "dynalist/core/format.hpp"
#include "eigen_internal.hpp"

namespace dynalist::solve::detail {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// Moves each real mode or conjugate pair of a real solver's raw output (pairs adjacent and exactly
// conjugate) as one unit, keyed by its negative-imaginary member, which goes first. Sorting members
// one by one can put a member beside the partner of another pair of equal |lambda| (identical
// trucks, a train's repeated wheelset modes), and pairing by value then joins the wrong members.
std::vector<int> real_mode_order(const CVec& lam) {
  const Eigen::Index m = lam.size();
  std::vector<Eigen::Index> first;  // first raw index of each unit
  std::vector<cplx> keys;
  std::vector<char> is_pair;
  for (Eigen::Index k = 0; k < m; ++k) {
    const bool pair = lam(k).imag() != 0 && k + 1 < m && lam(k + 1) == std::conj(lam(k));
    first.push_back(k);
    keys.push_back(pair ? cplx(lam(k).real(), -std::abs(lam(k).imag())) : lam(k));
    is_pair.push_back(pair ? 1 : 0);
    if (pair) ++k;
  }
  std::vector<int> raw;  // raw index placed k-th
  for (int u : mode_order(Eigen::Map<const CVec>(keys.data(), static_cast<Eigen::Index>(keys.size())))) {
    const auto f = static_cast<int>(first[static_cast<std::size_t>(u)]);
    if (!is_pair[static_cast<std::size_t>(u)]) {
      raw.push_back(f);
    } else if (lam(f).imag() < 0) {
      raw.push_back(f);
      raw.push_back(f + 1);
    } else {
      raw.push_back(f + 1);
      raw.push_back(f);
    }
  }
  return raw;
}

// Puts raw mode order[k] at position k. Eigen applies a permutation to its own operand in place
// (cycle by cycle), which two fresh n x n complex copies cannot match (page faults).
void apply_order(ModalBasis& modes, const std::vector<int>& order) {
  Eigen::PermutationMatrix<Eigen::Dynamic> p(static_cast<Eigen::Index>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k) p.indices()(static_cast<Eigen::Index>(k)) = order[k];
  modes.right = modes.right * p;  // column k <- column order[k]
  modes.left = modes.left * p;
  modes.eigenvalues = p.transpose() * modes.eigenvalues;  // entry k <- entry order[k]
}

// Makes the members of each conjugate pair of a real D exact conjugates (eigenvalue and right
// vector; the left column follows once computed). Returns, per position, whether it is the second
// member of a pair.
std::vector<bool> make_exact_pairs(ModalBasis& modes) {
  const Eigen::Index m = modes.eigenvalues.size();
  std::vector<bool> second(static_cast<std::size_t>(m), false);
  for (Eigen::Index k = 0; k + 1 < m; ++k) {
    const cplx a = modes.eigenvalues(k), b = modes.eigenvalues(k + 1);
    if (a.imag() < 0 && std::abs(b - std::conj(a)) <= 1e-12 * std::abs(a)) {
      modes.eigenvalues(k + 1) = std::conj(a);
      modes.right.col(k + 1) = modes.right.col(k).conjugate();
      second[static_cast<std::size_t>(++k)] = true;
    }
  }
  return second;
}

double one_norm(const CMat& a) { return a.cwiseAbs2().cwiseSqrt().colwise().sum().maxCoeff(); }

double off_diagonal_measure(const CMat& X, const CVec& eigenvalues) {
  const Vec magnitude = eigenvalues.cwiseAbs();
  const double floor = kOrthogonalityTolerance * magnitude.maxCoeff();
  double worst = 0;
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      const double a = std::sqrt(std::norm(X(i, j)));
      if (i == j || a == 0) continue;
      const double scale = std::max({magnitude(i), magnitude(j), floor});
      worst = std::max(worst, scale > 0 ? a / scale : std::numeric_limits<double>::infinity());
    }
  return worst;
}

}  // namespace

std::vector<std::vector<Eigen::Index>> equal_eigenvalue_clusters(const CVec& values,
                                                                 const std::vector<Eigen::Index>& positions,
                                                                 double tolerance) {
  const auto n = positions.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t c = 0; c < n; ++c) parent[c] = c;
  auto root = [&](std::size_t c) {
    while (parent[c] != c) c = parent[c];
    return c;
  };
  for (std::size_t a = 0; a < n; ++a) {  // ordered by |lambda|: only a window can match
    const cplx la = values(positions[a]);
    for (std::size_t b = a + 1; b < n; ++b) {
      const cplx lb = values(positions[b]);
      const double scale = std::max({std::abs(la), std::abs(lb), 1e-300});
      if (std::abs(lb) - std::abs(la) > tolerance * scale) break;
      if (std::abs(la - lb) <= tolerance * scale) parent[root(b)] = root(a);
    }
  }
  std::vector<std::vector<Eigen::Index>> groups;
  std::vector<std::size_t> group_of(n, n);
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t r = root(c);
    if (group_of[r] == n) {
      group_of[r] = groups.size();
      groups.emplace_back();
    }
    groups[group_of[r]].push_back(static_cast<Eigen::Index>(c));
  }
  return groups;
}

EigenResult finish_basis(const PencilOps& pencil, CVec values, CMat right, CMat left_y, cplx trace, bool real_system,
                         EigenBackend used) {
  const Eigen::Index m = values.size();
  for (Eigen::Index k = 0; k < m; ++k)
    if (const double norm = right.col(k).norm(); norm > 0) right.col(k) /= norm;
  EigenResult r;
  r.used = used;
  r.trace = trace;
  r.modes = {std::move(values), std::move(right), std::move(left_y)};
  apply_order(r.modes, real_system ? real_mode_order(r.modes.eigenvalues) : mode_order(r.modes.eigenvalues));
  const std::vector<bool> second =
      real_system ? make_exact_pairs(r.modes) : std::vector<bool>(static_cast<std::size_t>(m), false);
  std::vector<Eigen::Index> firsts;  // columns that are not the second member of a pair
  for (Eigen::Index k = 0; k < m; ++k)
    if (!second[static_cast<std::size_t>(k)]) firsts.push_back(k);

  // w_k = E^T chi_k = conj(y_k) / (y_k^H psi_k) for a simple eigenvalue. Inside a cluster of equal
  // eigenvalues (identical subsystems agree to 1e-14) y and psi are not mutually biorthogonal, so
  // a cluster C takes W_C^T = (Y_C^H Psi_C)^-1 Y_C^H; a singular Y_C^H Psi_C marks a defective
  // eigenvalue: its columns stay zero and the basis does not diagonalize. The second member of a
  // pair is the conjugate of the first: solved once, copied conjugated.
  bool invertible = true;
  CMat w = CMat::Zero(r.modes.right.rows(), static_cast<Eigen::Index>(firsts.size()));
  for (const std::vector<Eigen::Index>& cluster : equal_eigenvalue_clusters(r.modes.eigenvalues, firsts, 1e-8)) {
    const auto k = static_cast<Eigen::Index>(cluster.size());
    CMat y(w.rows(), k), psi(w.rows(), k);
    for (Eigen::Index c = 0; c < k; ++c) {
      y.col(c) = r.modes.left.col(firsts[static_cast<std::size_t>(cluster[static_cast<std::size_t>(c)])]);
      psi.col(c) = r.modes.right.col(firsts[static_cast<std::size_t>(cluster[static_cast<std::size_t>(c)])]);
    }
    CMat wt;
    if (k == 1) {  // nearly every eigenvalue
      wt = y.adjoint() * (cplx(1.0, 0.0) / y.col(0).dot(psi.col(0)));
    } else {
      const Eigen::FullPivLU<CMat> s(y.adjoint() * psi);
      if (s.isInvertible() && s.rcond() > kEpsilon) wt = s.solve(CMat(y.adjoint()));
    }
    if (wt.size() == 0 || !wt.allFinite()) {
      invertible = false;
      continue;
    }
    for (Eigen::Index c = 0; c < k; ++c) w.col(cluster[static_cast<std::size_t>(c)]) = wt.row(c).transpose();
  }
  // cond_1(psi) = ||psi||_1 ||psi^-1||_1 exactly, in O(n^2): psi^-1 = chi^T E has the rows w_k^T (a
  // pair's second member the conjugate of its first, counted twice). Numerically singular like
  // FullPivLU: 1 / cond below n eps.
  Vec row_sums = Vec::Zero(w.rows());
  for (Eigen::Index c = 0; c < w.cols(); ++c) {
    const Eigen::Index k = firsts[static_cast<std::size_t>(c)];
    const bool paired = k + 1 < m && second[static_cast<std::size_t>(k + 1)];
    row_sums += (paired ? 2.0 : 1.0) * w.col(c).cwiseAbs2().cwiseSqrt();
  }
  r.condition = invertible ? one_norm(r.modes.right) * row_sums.maxCoeff() : std::numeric_limits<double>::infinity();
  if (!(r.condition < 1.0 / (static_cast<double>(m) * kEpsilon))) invertible = false;

  // Eigenvalue condition numbers in O(n^2) while w still holds E^T chi: kappa_k = ||w_k|| ||psi_k|| /
  // |w_k^T psi_k| (a defective mode's zero column: infinite). A pair's members share theirs.
  r.conditions = Vec::Constant(m, std::numeric_limits<double>::infinity());
  for (Eigen::Index c = 0; c < w.cols(); ++c) {
    const Eigen::Index k = firsts[static_cast<std::size_t>(c)];
    const double a = std::abs(cplx(w.col(c).transpose() * r.modes.right.col(k)));
    if (a > 0) r.conditions(k) = w.col(c).norm() * r.modes.right.col(k).norm() / a;
    if (k + 1 < m && second[static_cast<std::size_t>(k + 1)]) r.conditions(k + 1) = r.conditions(k);
  }

  pencil.solve_transposed(w);
  for (Eigen::Index c = 0; c < w.cols(); ++c) r.modes.left.col(firsts[static_cast<std::size_t>(c)]) = w.col(c);
  for (Eigen::Index k = 1; k < m; ++k)
    if (second[static_cast<std::size_t>(k)]) r.modes.left.col(k) = r.modes.left.col(k - 1).conjugate();

  // X = chi^T F psi. For a real F only the first members' columns are multiplied: with i* the
  // partner of row i (itself for a real mode), X(i, j+1) = chi_i^T F conj(psi_j) = conj(X(i*, j)).
  CMat psi_first(w.rows(), w.cols());
  for (Eigen::Index c = 0; c < w.cols(); ++c) psi_first.col(c) = r.modes.right.col(firsts[static_cast<std::size_t>(c)]);
  const CMat x_first = pencil.check_product(r.modes.left, psi_first);
  std::vector<Eigen::Index> partner(static_cast<std::size_t>(m));
  for (Eigen::Index k = 0; k < m; ++k) partner[static_cast<std::size_t>(k)] = second[static_cast<std::size_t>(k)] ? k - 1 : k;
  for (Eigen::Index k = 0; k + 1 < m; ++k)
    if (second[static_cast<std::size_t>(k + 1)]) partner[static_cast<std::size_t>(k)] = k + 1;
  r.diagonalized.resize(m, m);
  for (Eigen::Index c = 0; c < x_first.cols(); ++c) {
    const Eigen::Index j = firsts[static_cast<std::size_t>(c)];
    r.diagonalized.col(j) = x_first.col(c);
    if (j + 1 < m && second[static_cast<std::size_t>(j + 1)])
      for (Eigen::Index i = 0; i < m; ++i) r.diagonalized(i, j + 1) = std::conj(x_first(partner[static_cast<std::size_t>(i)], c));
  }
  r.off_diagonal = off_diagonal_measure(r.diagonalized, r.modes.eigenvalues);
  r.diagonalizes = invertible && r.off_diagonal <= kOrthogonalityTolerance;
  if (r.condition > kConditionWarning)
    r.warnings.push_back("the eigenvector matrix is ill-conditioned (condition estimate " +
                         format_double("%.3e", r.condition) +
                         "): the modes are nearly dependent, and modal superposition may lose digits; "
                         "--response-method direct or --system-method sparse solve without them");
  return r;
}

}  // namespace dynalist::solve::detail
