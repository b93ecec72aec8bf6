// Near-defective clusters as blocks (docs/theory.md "Near-defective clusters"). The blocks come
// from one Schur form B^-1 D B = Q T Q^H of D = E^-1 F, not from the computed eigenvectors, whose
// span is itself lost. For a real D it is the one the LAPACK eigen solve computed on its way
// (RealSchurForm, B its balancing), or the same steps here after an Eigen solve; for a complex D
// zgees (B = I). Cluster by cluster, a windowed reordering (schur_reorder.hpp) gathers its
// eigenvalues at the cluster's first row of T, two trsyl3 calls separate it from the rows above and
// below (schur_block), and then
//   (iW I - D)^-1 restricted to the cluster = V (iW I - T_bb)^-1 W,  V = B Q [Y; I; 0],
//   W = [0  I  X] Q^H B^-1,
// all backward stable, with no vector inverted; the state forcing E^-1 g enters as (W E^-1) g.
#include "dynalist/solve/modal_blocks.hpp"

#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "dynalist/core/error.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/solve/mode_order.hpp"
#include "dynalist/solve/sparse_direct.hpp"
#include "blas.hpp"
#include "dynalist/solve/real_schur_form.hpp"
#include "schur_reorder.hpp"
#include "synthesis_internal.hpp"

namespace dynalist::solve {
namespace {

using detail::gemm;
using detail::Op;
using detail::to_int;

// The clusters of two or more modes that hold an ill-conditioned seed: single-link over ALL modes
// (equal_eigenvalue_clusters, modes ordered by |lambda|) closer than radius relative to the larger
// |lambda|. A cluster must be closed: a close neighbour left outside would share its
// near-defectiveness and make the block itself ill-conditioned. A lone mode's term is its block.
std::vector<std::vector<int>> clusters_of(const CVec& lam, const std::vector<char>& seed, double radius) {
  std::vector<Eigen::Index> all(static_cast<std::size_t>(lam.size()));
  std::iota(all.begin(), all.end(), Eigen::Index{0});
  std::vector<std::vector<int>> out;
  for (const std::vector<Eigen::Index>& group : equal_eigenvalue_clusters(lam, all, radius)) {
    const bool seeded =
        std::any_of(group.begin(), group.end(), [&](Eigen::Index k) { return seed[static_cast<std::size_t>(k)]; });
    if (group.size() >= 2 && seeded) out.emplace_back(group.begin(), group.end());
  }
  return out;
}

// A complex D's Schur form (zgees). The reordering and the Sylvester routines below have a real and
// a complex version behind one name, so the cluster steps are written once: a real D keeps its real
// Schur form, where a conjugate pair sits in one 2 x 2 block and moves whole.
lapack_int gees(CMat& t, CMat& q, CVec& w) {
  const lapack_int n = to_int(t.rows());
  lapack_int sdim = 0;
  w = CVec(n);
  return LAPACKE_zgees(LAPACK_COL_MAJOR, 'V', 'N', nullptr, n, t.data(), n, &sdim, w.data(), q.data(), n);
}
// Solves T11 X - X T22 = scale * C in place of C (m x rest, leading dimension m).
lapack_int trsyl(lapack_int m, lapack_int rest, const double* t11, const double* t22, lapack_int ldt, double* c,
                 double* scale) {
  return LAPACKE_dtrsyl3(LAPACK_COL_MAJOR, 'N', 'N', -1, m, rest, t11, ldt, t22, ldt, c, m, scale);
}
lapack_int trsyl(lapack_int m, lapack_int rest, const cplx* t11, const cplx* t22, lapack_int ldt, cplx* c,
                 double* scale) {
  return LAPACKE_ztrsyl3(LAPACK_COL_MAJOR, 'N', 'N', -1, m, rest, t11, ldt, t22, ldt, c, m, scale);
}
// The complex Schur form of D (B = I), computed once for all clusters.
struct ComplexSchur {
  CMat t, q;
  CVec w;  // its eigenvalues
};

ComplexSchur schur_of(const CMat& d) {
  ComplexSchur s{d, CMat(d.rows(), d.rows()), CVec()};
  const lapack_int info = gees(s.t, s.q, s.w);
  if (info != 0)
    throw NumericalError(
        "system", "the Schur form for the near-defective modes did not converge (gees " + std::to_string(info) + ")");
  return s;
}

// What the blocks need of D's Schur form B^-1 D B = Q T Q^H and of E, but for T and Q themselves
// (blocks_from_schur takes them as its working copy).
template <class MatT>
struct SchurSource {
  const CVec& w;                                  // T's eigenvalues in its diagonal order
  std::function<void(MatT&)> balance_right;       // columns x <- B x
  std::function<void(MatT&)> balance_left;        // columns x <- B^-T x
  std::function<void(MatT&)> solve_e_transposed;  // x <- E^-T x
};

// For each of T's rows, the computed eigenvalue nearest to the Schur eigenvalue it holds: a row belongs
// to a cluster when that one is a member (the two solvers agree on a near-defective eigenvalue only
// to eps times its condition number).
std::vector<Eigen::Index> nearest_modes(const CVec& w, const CVec& lam) {
  std::vector<Eigen::Index> nearest(static_cast<std::size_t>(w.size()), 0);
  for (Eigen::Index i = 0; i < w.size(); ++i)
    (lam.array() - w(i)).abs().minCoeff(&nearest[static_cast<std::size_t>(i)]);
  return nearest;
}

// A real D's cluster and its mirror image (the conjugates) are one block in the real Schur form.
std::vector<std::vector<int>> with_conjugates(const CVec& lam, const std::vector<std::vector<int>>& clusters) {
  std::vector<int> slot(static_cast<std::size_t>(lam.size()), -1);
  for (std::size_t c = 0; c < clusters.size(); ++c)
    for (int k : clusters[c]) slot[static_cast<std::size_t>(k)] = static_cast<int>(c);
  std::vector<int> parent(clusters.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)];
    return i;
  };
  std::vector<std::vector<int>> extra(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c)
    for (int k : clusters[c]) {
      Eigen::Index mirror = 0;
      (lam.array() - std::conj(lam(k))).abs().minCoeff(&mirror);
      const int other = slot[static_cast<std::size_t>(mirror)];
      if (other >= 0)
        parent[static_cast<std::size_t>(root(other))] = root(static_cast<int>(c));
      else
        extra[c].push_back(static_cast<int>(mirror));  // a conjugate outside every cluster joins this one
    }
  std::vector<std::vector<int>> merged(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    auto& into = merged[static_cast<std::size_t>(root(static_cast<int>(c)))];
    into.insert(into.end(), clusters[c].begin(), clusters[c].end());
    into.insert(into.end(), extra[c].begin(), extra[c].end());
  }
  std::vector<std::vector<int>> out;
  for (auto& g : merged) {
    if (g.empty()) continue;
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
    out.push_back(std::move(g));
  }
  return out;
}

template <class MatT>
struct SchurBlock {
  MatT b, v, z;  // T11 (m x m), V = B Q1 (n x m), Z = W E^-1 (m x n)
  bool ok = false;
};

// One working copy of the Schur form for all clusters (the form itself when its owner hands it
// over). The eigen solve's Schur form already holds a long train's clusters in a few runs of rows
// each, so each cluster is gathered where its first row is: its members move up (reorder_schur,
// trsen's reordering by windows) to just below that row, past only the rows between them. The
// clusters are gathered in the order of their first rows; gathering one moves other rows down in
// their order, so no eigenvalue moves past a gathered cluster and T and Q are copied at most once,
// not per cluster.
template <class MatT>
struct ReorderedSchur {
  MatT t, q;
  std::vector<Eigen::Index> nearest;  // nearest_modes of T's rows in their current order
};

// The first of the rows `nearest` assigns to a member of the cluster (n if none).
Eigen::Index first_row(const std::vector<Eigen::Index>& nearest, const std::vector<char>& member) {
  const auto it = std::find_if(nearest.begin(), nearest.end(),
                               [&](Eigen::Index k) { return member[static_cast<std::size_t>(k)] != 0; });
  return it - nearest.begin();
}

// The cluster selected by `member`, gathered into rows s .. s+m-1 of T, s its first row:
//   T = [T_aa T_ab T_ac; 0 T_bb T_bc; 0 0 T_cc],  T_bb the cluster's m x m block.
// Its right invariant subspace is Q [Y; I; 0] with T_aa Y - Y T_bb = -T_ab, its left one
// [0 I X] Q^H with T_bb X - X T_cc = T_bc (so that the two are biorthonormal), hence
//   V = B Q [Y; I; 0],  W = [0 I X] Q^H B^-1.
// With s = 0 there is no Y and this is the top-left block alone.
template <class MatT>
SchurBlock<MatT> schur_block(const SchurSource<MatT>& schur, ReorderedSchur<MatT>& r, const std::vector<char>& member,
                             Eigen::Index m) {
  const lapack_int n = to_int(r.t.rows());
  SchurBlock<MatT> out;
  Eigen::Index first = first_row(r.nearest, member);
  if constexpr (std::is_same_v<MatT, Mat>)
    if (first > 0 && first < n && r.t(first, first - 1) != 0.0) --first;  // a pair's block starts a row higher
  // The rows above `first` count as selected: they are in place and the reordering leaves them.
  std::vector<char> select(static_cast<std::size_t>(n), 0);
  for (lapack_int i = 0; i < n; ++i)
    select[static_cast<std::size_t>(i)] =
        i < first || member[static_cast<std::size_t>(r.nearest[static_cast<std::size_t>(i)])];
  const detail::SchurReorderResult moved = detail::reorder_schur(select, r.t, r.q);
  // What the reordering did stays a Schur form of D, also when it stopped early.
  std::vector<Eigen::Index> nearest(r.nearest.size());
  for (std::size_t i = 0; i < nearest.size(); ++i) nearest[i] = r.nearest[static_cast<std::size_t>(moved.from[i])];
  r.nearest = std::move(nearest);
  if (!moved.complete || moved.selected != first + m) return out;
  const lapack_int s = to_int(first), k = to_int(m), rest = n - s - k;
  const MatT& t = r.t;
  const MatT& q = r.q;
  const auto at = [&](lapack_int row, lapack_int col) { return t.data() + row + static_cast<std::ptrdiff_t>(col) * n; };
  MatT x = t.block(s, s + k, k, rest);
  double scale = 1;
  if (rest > 0) {
    const lapack_int info = trsyl(k, rest, at(s, s), at(s + k, s + k), n, x.data(), &scale);
    if (info < 0 || !(scale > 0)) return out;
    x /= scale;  // info = 1: T_bb and T_cc share an eigenvalue to rounding; the checks below decide
  }
  MatT y = -t.block(0, s, s, k);
  if (s > 0) {
    const lapack_int info = trsyl(s, k, at(0, 0), at(s, s), n, y.data(), &scale);
    if (info < 0 || !(scale > 0)) return out;
    y /= scale;
  }
  out.b = t.block(s, s, k, k);
  // V = Q [Y; I; 0] and conj(W^T) = Q [0  I  X]^H (before the balancing), by BLAS gemm.
  out.v = q.middleCols(s, k);
  if (s > 0) gemm<MatT>(Op::none, q.leftCols(s), Op::none, y, 1.0, out.v);
  schur.balance_right(out.v);
  // Z^T = E^-T W^T = E^-T B^-T conj(Q) [0  I  X]^T.
  MatT zt = q.middleCols(s, k);
  if (rest > 0)
    gemm<MatT>(Op::none, q.middleCols(s + k, rest), Op::adjoint, x, 1.0, zt);
  if constexpr (!std::is_same_v<MatT, Mat>) zt = zt.conjugate().eval();
  schur.balance_left(zt);
  schur.solve_e_transposed(zt);
  out.z = zt.transpose();
  out.ok = out.b.allFinite() && out.v.allFinite() && out.z.allFinite();
  return out;
}

// a b for a complex a and a real or complex b, in real arithmetic when both are real.
template <class MatT>
CMat complex_times(const CMat& a, const MatT& b) {
  if constexpr (std::is_same_v<MatT, Mat>) {
    if (a.imag().isZero(0.0)) return (a.real() * b).template cast<cplx>();
    CMat out(a.rows(), b.cols());
    out.real() = a.real() * b;
    out.imag() = a.imag() * b;
    return out;
  } else {
    return a * b;
  }
}
// a b for a real or complex a and a complex b.
template <class MatT>
CMat times_complex(const MatT& a, const CMat& b) {
  if constexpr (std::is_same_v<MatT, Mat>) {
    CMat out(a.rows(), b.cols());
    out.real() = a * b.real();
    out.imag() = a * b.imag();
    return out;
  } else {
    return a * b;
  }
}

// to_u and force_to_state times a block's basis: for a real system both are real, and a long
// train's have a few non-zeros per row, so the products are sparse and real, O(nnz m) instead of
// the dense O(n^2 m); a complex system keeps the dense products.
template <class MatT>
class BlockFactor {
 public:
  explicit BlockFactor(const CMat& a) : dense_(&a) {
    if constexpr (std::is_same_v<MatT, Mat>) {
      real_ = a.imag().isZero(0.0);
      if (real_) sparse_ = a.real().sparseView();
    }
  }
  explicit BlockFactor(const Mat& a) : real_(true), sparse_(a.sparseView()) {}
  CMat times(const MatT& b) const {  // a b
    if constexpr (std::is_same_v<MatT, Mat>)
      if (real_) return (sparse_ * b).template cast<cplx>();
    return complex_times(*dense_, b);
  }
  CMat times_on_the_left(const MatT& b) const {  // b a
    if constexpr (std::is_same_v<MatT, Mat>)
      if (real_) return (b * sparse_).template cast<cplx>();
    return times_complex(b, *dense_);
  }

 private:
  const CMat* dense_ = nullptr;
  bool real_ = false;
  SpMat sparse_;
};

// One block per cluster. The checks are backward errors of the pencil: F V = E V T11 and
// Z F = T11 Z E, relative to ||F|| + ||E|| ||T11||, and the block's trace against the (well
// conditioned) sum of the cluster's eigenvalues.
template <class MatT, class MatG>
void blocks_from_schur(const SchurSource<MatT>& schur, MatT t, MatT q, const std::vector<std::vector<int>>& clusters,
                       const CVec& lam, const Vec& kappa, const MatT& e_dense, const MatT& f_dense, const MatG& forcing, const MatG& to_u,
                       std::vector<std::string>& warnings, std::vector<ModalBlock>& blocks) {
  // E and F of a long train hold a few non-zeros per row: the checks cost O(nnz m), not O(n^2 m).
  using SpMatT = Eigen::SparseMatrix<typename MatT::Scalar>;
  const SpMatT e = e_dense.sparseView(), f = f_dense.sparseView();
  const double e_norm = e_dense.norm(), f_norm = f_dense.norm();
  ReorderedSchur<MatT> reordered{std::move(t), std::move(q), nearest_modes(schur.w, lam)};
  const BlockFactor<MatT> u_of(to_u), forced_by(forcing);
  const std::size_t count = clusters.size();
  std::vector<std::vector<char>> members(count, std::vector<char>(static_cast<std::size_t>(lam.size()), 0));
  std::vector<Eigen::Index> first(count);
  for (std::size_t c = 0; c < count; ++c) {
    for (int k : clusters[c]) members[c][static_cast<std::size_t>(k)] = 1;
    first[c] = first_row(reordered.nearest, members[c]);
  }
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return first[a] < first[b]; });
  // Gathered in the order of their first rows; blocks and warnings are given in the clusters' order.
  std::vector<std::optional<ModalBlock>> made(count);
  std::vector<std::string> failed(count);
  for (const std::size_t c : order) {
    const std::vector<int>& cluster = clusters[c];
    const auto m = static_cast<Eigen::Index>(cluster.size());
    cplx sum(0, 0);
    double scale = 0, worst = 0;
    for (int k : cluster) {
      sum += lam(k);
      scale = std::max(scale, std::abs(lam(k)));
      worst = std::max(worst, kappa(k));
    }
    const SchurBlock<MatT> sb = schur_block(schur, reordered, members[c], m);
    double residual = INFINITY, trace_error = INFINITY;
    if (sb.ok) {
      const double size = std::max(f_norm + e_norm * sb.b.norm(), 1e-300);
      // E V T11 - F V and T11 Z E - Z F, their m x m products by BLAS gemm into F V and Z F.
      const MatT ev = e * sb.v, ze = sb.z * e;
      MatT right = f * sb.v, left = sb.z * f;
      gemm<MatT>(Op::none, ev, Op::none, sb.b, -1.0, right);
      gemm<MatT>(Op::none, sb.b, Op::none, ze, -1.0, left);
      residual = std::max(right.norm() / (size * sb.v.norm()), left.norm() / (size * sb.z.norm()));
      trace_error = std::abs(cplx(sb.b.trace()) - sum) / (static_cast<double>(m) * std::max(scale, 1e-300));
    }
    if (!(residual < 1e-10) || !(trace_error < 1e-8)) {
      failed[c] = ("modes " + one_based_list(cluster) + " are nearly defective (eigenvalue condition " +
                   format_double("%.3e", worst) + ") but their invariant subspace could not be separated (residual " +
                   format_double("%.1e", residual) + "); the modal response keeps their separate terms");
      continue;
    }
    ModalBlock block;
    block.modes = cluster;
    block.matrix = sb.b.template cast<cplx>();
    block.u_basis = u_of.times(sb.v);
    block.projection = forced_by.times_on_the_left(sb.z);
    block.condition = worst;
    made[c] = std::move(block);
  }
  for (std::size_t c = 0; c < count; ++c)
    if (made[c])
      blocks.push_back(std::move(*made[c]));
    else
      warnings.push_back(std::move(failed[c]));
}

}  // namespace

Vec eigenvalue_conditions(const CMat& E, const ModalBasis& basis) {
  // w = E^T chi: the left eigenvectors of D = E^-1 F (one BLAS gemm; a_k = w_k^T psi_k is then O(n)).
  CMat w(E.cols(), basis.left.cols());
  gemm<CMat>(Op::transpose, E, Op::none, basis.left, 0.0, w);
  Vec kappa(basis.eigenvalues.size());
  for (Eigen::Index k = 0; k < kappa.size(); ++k) {
    const cplx a = w.col(k).transpose() * basis.right.col(k);
    kappa(k) = w.col(k).norm() * basis.right.col(k).norm() / std::abs(a);
  }
  return kappa;
}

namespace {

// The eigen solve's condition numbers, or (a result without them) the product with E.
template <class MatE>
Vec conditions_of(const EigenResult& eigen, const MatE& E) {
  if (eigen.conditions.size() == eigen.modes.eigenvalues.size()) return eigen.conditions;
  return eigenvalue_conditions(E.template cast<cplx>(), eigen.modes);
}

// The clusters that hold a mode whose eigenvalue condition number exceeds the threshold.
std::vector<std::vector<int>> seeded_clusters(const CVec& lam, const Vec& kappa, const ModalBlockOptions& options) {
  std::vector<char> seed(static_cast<std::size_t>(kappa.size()), 0);
  for (Eigen::Index k = 0; k < kappa.size(); ++k)
    seed[static_cast<std::size_t>(k)] = !(kappa(k) <= options.condition_threshold);
  if (std::none_of(seed.begin(), seed.end(), [](char s) { return s != 0; })) return {};
  return clusters_of(lam, seed, options.cluster_radius);
}

// A large system's E^T as a sparse LU, for the blocks' Z = W E^-1: E = blockdiag(I, M) and a long
// train's mass matrix M holds a few non-zeros per row, so each of Z's columns costs O(nnz) instead
// of O(n^2) with the eigen solve's dense factors of M. Small systems keep the dense factors, whose
// rounding the sample listings' last digits depend on, and so does an E the sparse LU rejects as
// singular to its pivot ratio (the dense factors passed gecon).
std::unique_ptr<RealSparseLu> sparse_transposed_factor(const Mat& e) {
  if (e.rows() < detail::kBlockwiseFrom) return nullptr;
  auto lu = std::make_unique<RealSparseLu>("system");
  try {
    lu->factor(SpMat(e.transpose().sparseView()));
  } catch (const NumericalError&) {
    return nullptr;
  }
  return lu;
}

// A real D's blocks from the real Schur form: the eigen solve's (`owned`, reordered in place when
// nothing else holds it, else copied) or computed here.
template <class MatG>
std::vector<ModalBlock> real_blocks(const Mat& e, const Mat& f, const EigenResult& eigen, std::shared_ptr<RealSchurForm> owned,
                                    const Vec& kappa, const std::vector<std::vector<int>>& clusters, const MatG& to_u,
                                    const MatG& force_to_state, std::vector<std::string>& warnings) {
  std::vector<ModalBlock> blocks;
  const CVec& lam = eigen.modes.eigenvalues;
  std::shared_ptr<RealSchurForm> s = owned ? std::move(owned) : real_schur_form(e, f, "system");
  const bool alone = s.use_count() == 1;
  Mat t = alone ? std::move(s->t) : s->t, q = alone ? std::move(s->q) : s->q;
  const std::unique_ptr<RealSparseLu> sparse_e_t = sparse_transposed_factor(e);
  const SchurSource<Mat> source{s->eigenvalues, [&](Mat& x) { s->balance_right(x); }, [&](Mat& x) { s->balance_left(x); },
                                [&](Mat& x) {
                                  if (sparse_e_t)
                                    x = sparse_e_t->solve(x);
                                  else
                                    s->solve_e_transposed(x);
                                }};
  blocks_from_schur(source, std::move(t), std::move(q), with_conjugates(lam, clusters), lam, kappa, e, f, force_to_state,
                    to_u, warnings, blocks);
  return blocks;
}

// A real system's blocks from `schur` (the eigen solve's Schur form, shared or handed over; empty:
// computed here).
std::vector<ModalBlock> real_system_blocks(const Mat& E, const Mat& F, const EigenResult& eigen,
                                           std::shared_ptr<RealSchurForm> schur, const Mat& to_u,
                                           const Mat& force_to_state, std::vector<std::string>& warnings,
                                           const ModalBlockOptions& options) {
  const Vec kappa = conditions_of(eigen, E);
  const std::vector<std::vector<int>> clusters = seeded_clusters(eigen.modes.eigenvalues, kappa, options);
  if (clusters.empty()) return {};
  return real_blocks(E, F, eigen, std::move(schur), kappa, clusters, to_u, force_to_state, warnings);
}

}  // namespace

std::vector<ModalBlock> near_defective_blocks(const Mat& E, const Mat& F, const EigenResult& eigen, const Mat& to_u,
                                              const Mat& force_to_state, std::vector<std::string>& warnings,
                                              const ModalBlockOptions& options) {
  return real_system_blocks(E, F, eigen, eigen.schur, to_u, force_to_state, warnings, options);
}

std::vector<ModalBlock> take_near_defective_blocks(const Mat& E, const Mat& F, EigenResult& eigen, const Mat& to_u,
                                                   const Mat& force_to_state, std::vector<std::string>& warnings,
                                                   const ModalBlockOptions& options) {
  std::shared_ptr<RealSchurForm> schur = std::move(eigen.schur);
  return real_system_blocks(E, F, eigen, std::move(schur), to_u, force_to_state, warnings, options);
}

std::vector<ModalBlock> near_defective_blocks(const CMat& E, const CMat& F, const EigenResult& eigen, const CMat& to_u,
                                              const CMat& force_to_state, std::vector<std::string>& warnings,
                                              const ModalBlockOptions& options) {
  const CVec& lam = eigen.modes.eigenvalues;
  const Vec kappa = conditions_of(eigen, E);
  const std::vector<std::vector<int>> clusters = seeded_clusters(lam, kappa, options);
  if (clusters.empty()) return {};
  if (E.imag().isZero(0.0) && F.imag().isZero(0.0))
    return real_blocks(Mat(E.real()), Mat(F.real()), eigen, eigen.schur, kappa, clusters, to_u, force_to_state, warnings);
  std::vector<ModalBlock> blocks;
  const Eigen::PartialPivLU<CMat> e_lu(E);
  ComplexSchur s = schur_of(e_lu.solve(F));
  const auto same = [](CMat&) {};
  const SchurSource<CMat> source{s.w, same, same, [&](CMat& x) { x = e_lu.transpose().solve(x); }};
  blocks_from_schur(source, std::move(s.t), std::move(s.q), clusters, lam, kappa, E, F, force_to_state, to_u, warnings, blocks);
  return blocks;
}

}  // namespace dynalist::solve
