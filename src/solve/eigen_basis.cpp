// The tail both backends share: right and left eigenvectors -> the ordered, paired, biorthonormal
// basis, its exact cond_1(psi) and the exact check chi^T F psi.
//
// Left vectors. y_k with y_k^H D = lambda_k y_k^H. For lambda_j != lambda_k,
// y_j^H D psi_k = lambda_j y_j^H psi_k = lambda_k y_j^H psi_k, so y_j^H psi_k = 0. With
//   chi_k = E^-T conj(y_k) / (y_k^H psi_k)
// chi_j^T E psi_k = (conj(y_j)^T E^-1) E psi_k / (y_j^H psi_j) = y_j^H psi_k / (y_j^H psi_j) = delta_jk,
// the biorthogonality chi^T E psi = I.
//
// Packed vectors. A real D's vectors stay in the solver's layout (a pair's v_j +- i v_{j+1} as the
// real columns j, j+1) until the result is written: the E^-T solve of the left vectors and the
// check chi^T F psi are then real products of n columns (4 n^3 flops for the check where complex
// columns take 6 n^3), and a mode's complex vector is formed only for its O(n) steps (mode_vector).
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "dynalist/core/format.hpp"
#include "dynalist/solve/mode_order.hpp"
#include "eigen_internal.hpp"

namespace dynalist::solve::detail {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

template <class MatS>
CVec mode_vector(const MatS& a, const PackedLayout& part, Eigen::Index k) {
  if constexpr (std::is_same_v<MatS, CMat>)
    return a.col(k);
  else
    return packed_vector(a, part, k);
}

// Writes mode k's vector (k not a pair's second member: that one follows).
template <class MatS>
void set_mode_vector(MatS& a, const PackedLayout& part, Eigen::Index k, const CVec& v) {
  if constexpr (std::is_same_v<MatS, CMat>) {
    a.col(k) = v;
  } else {
    a.col(k) = v.real();
    if (part[static_cast<std::size_t>(k)] == PackedPart::first) a.col(k + 1) = v.imag();
  }
}

// Each mode's vector divided by its norm. A packed column is divided as Eigen divides a complex
// one by a real scalar, v norm / norm^2, so that the packed basis has the bits of the complex.
template <class MatS>
void normalize(MatS& right, const PackedLayout& part) {
  for (Eigen::Index k = 0; k < right.cols(); ++k) {
    if (part[static_cast<std::size_t>(k)] == PackedPart::second) continue;
    const double norm = mode_vector(right, part, k).norm(), square = norm * norm;
    if (norm <= 0) continue;
    if constexpr (std::is_same_v<MatS, CMat>) {
      right.col(k) /= norm;
    } else {
      right.col(k) = right.col(k) * norm / square;
      if (part[static_cast<std::size_t>(k)] == PackedPart::first) right.col(k + 1) = right.col(k + 1) * norm / square;
    }
  }
}

// Moves each real mode or conjugate pair of a real solver's raw output as one unit, keyed by its
// negative-imaginary member, which goes first. Sorting members one by one can put a member beside
// the partner of another pair of equal |lambda| (identical trucks, a train's repeated wheelset
// modes), and pairing by value then joins the wrong members. Returns the raw mode placed k-th.
std::vector<int> real_mode_order(const CVec& lam, const PackedLayout& raw_part) {
  const Eigen::Index m = lam.size();
  std::vector<int> first;  // first raw index of each unit
  std::vector<cplx> keys;
  for (Eigen::Index k = 0; k < m; ++k) {
    const bool pair = raw_part[static_cast<std::size_t>(k)] == PackedPart::first;
    first.push_back(static_cast<int>(k));
    keys.push_back(pair ? cplx(lam(k).real(), -std::abs(lam(k).imag())) : lam(k));
    if (pair) ++k;
  }
  std::vector<int> raw;
  for (int u : mode_order(Eigen::Map<const CVec>(keys.data(), static_cast<Eigen::Index>(keys.size())))) {
    const int f = first[static_cast<std::size_t>(u)];
    if (raw_part[static_cast<std::size_t>(f)] == PackedPart::own) {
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

// Puts entry values_from[k] and column columns_from[k] at k. Eigen applies a permutation to its own
// operand in place (cycle by cycle), which fresh n x n copies cannot match (page faults).
template <class MatS>
void permute(CVec& values, MatS& right, MatS& left, const std::vector<int>& values_from,
             const std::vector<int>& columns_from) {
  const auto permutation = [](const std::vector<int>& from) {
    Eigen::PermutationMatrix<Eigen::Dynamic> p(static_cast<Eigen::Index>(from.size()));
    for (std::size_t k = 0; k < from.size(); ++k) p.indices()(static_cast<Eigen::Index>(k)) = from[k];
    return p;
  };
  const Eigen::PermutationMatrix<Eigen::Dynamic> columns = permutation(columns_from);
  right = right * columns;  // column k <- column columns_from[k]
  left = left * columns;
  values = permutation(values_from).transpose() * values;  // entry k <- entry values_from[k]
}

// Orders the modes (mode_order; a real basis by units, real_mode_order). A pair placed with its
// raw second member first keeps its packed columns, the imaginary one negated: the ordered basis
// has the layout packed_layout gives for the ordered eigenvalues.
template <class MatS>
void order_basis(CVec& values, MatS& right, MatS& left) {
  const auto m = static_cast<std::size_t>(values.size());
  if constexpr (std::is_same_v<MatS, CMat>) {
    const std::vector<int> order = mode_order(values);
    permute(values, right, left, order, order);
  } else {
    const PackedLayout raw_part = packed_layout(values);
    const std::vector<int> raw = real_mode_order(values, raw_part);
    std::vector<int> columns = raw;
    std::vector<Eigen::Index> negated;
    for (std::size_t k = 0; k < m; ++k) {
      if (raw_part[static_cast<std::size_t>(raw[k])] == PackedPart::own) continue;
      const int f = std::min(raw[k], raw[k + 1]);
      columns[k] = f;
      columns[k + 1] = f + 1;
      if (raw[k] != f) negated.push_back(static_cast<Eigen::Index>(k + 1));
      ++k;
    }
    permute(values, right, left, raw, columns);
    for (Eigen::Index c : negated) {
      right.col(c) = -right.col(c);
      left.col(c) = -left.col(c);
    }
  }
}

// max over i != j of |X_ij| / max(|lambda_i|, |lambda_j|, floor) for the columns j0, j0 + 1, ... of X
// held in x (the measure of X is the largest over its blocks of columns, the same number).
double off_diagonal_measure(const Eigen::Ref<const CMat>& x, Eigen::Index j0, const Vec& magnitude, double floor) {
  double worst = 0;
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const Eigen::Index j = j0 + c;
      const double a = std::sqrt(std::norm(x(i, c)));
      if (i == j || a == 0) continue;
      const double scale = std::max({magnitude(i), magnitude(j), floor});
      worst = std::max(worst, scale > 0 ? a / scale : std::numeric_limits<double>::infinity());
    }
  return worst;
}

}  // namespace

void normalize_packed(Mat& right, const CVec& values) { normalize(right, packed_layout(values)); }

// With chi_i = a + i s b and psi_j = c + i t d (s, t = -1 for a pair's second member, else 1; no b
// or d for a real mode), X_ij = (a'Fc - s t b'Fd) + i (t a'Fd + s b'Fc).
void unpack_check(const Mat& h, const CVec& values, Eigen::Index j0, Eigen::Ref<CMat> x) {
  const PackedLayout part = packed_layout(values);
  for (Eigen::Index c = 0; c < h.cols(); ++c) {
    const PackedPart pj = part[static_cast<std::size_t>(j0 + c)];
    const bool has_d = pj != PackedPart::own;
    const double t = pj == PackedPart::second ? -1.0 : 1.0;
    const auto hc = h.col(pj == PackedPart::second ? c - 1 : c), hd = h.col(pj == PackedPart::first ? c + 1 : c);
    for (Eigen::Index i = 0; i < h.rows(); ++i) {
      const PackedPart pi = part[static_cast<std::size_t>(i)];
      const bool has_b = pi != PackedPart::own;
      const double s = pi == PackedPart::second ? -1.0 : 1.0;
      const Eigen::Index a = pi == PackedPart::second ? i - 1 : i, b = pi == PackedPart::first ? i + 1 : i;
      double real = hc(a), imag = 0;
      if (has_b && has_d) real -= s * t * hd(b);
      if (has_d) imag = t * hd(a);
      if (has_b) imag += s * hc(b);
      x(i, c) = cplx(real, imag);
    }
  }
}

template <class MatS>
EigenResult finish_basis(const PencilOps<MatS>& pencil, CVec values, MatS right, MatS left, cplx trace,
                         EigenBackend used, bool keep_check) {
  const Eigen::Index m = values.size(), n = right.rows();
  constexpr bool packed = std::is_same_v<MatS, Mat>;
  const auto own = [m] { return PackedLayout(static_cast<std::size_t>(m), PackedPart::own); };
  normalize(right, packed ? packed_layout(values) : own());
  order_basis(values, right, left);
  const PackedLayout part = packed ? packed_layout(values) : own();
  std::vector<Eigen::Index> firsts;  // modes that are not the second member of a pair
  for (Eigen::Index k = 0; k < m; ++k)
    if (part[static_cast<std::size_t>(k)] != PackedPart::second) firsts.push_back(k);

  // w_k = E^T chi_k = conj(y_k) / (y_k^H psi_k) for a simple eigenvalue, in place of y. Inside a
  // cluster of equal eigenvalues (identical subsystems agree to 1e-14) y and psi are not mutually
  // biorthogonal, so a cluster C takes W_C^T = (Y_C^H Psi_C)^-1 Y_C^H; a singular Y_C^H Psi_C marks a
  // defective eigenvalue: its w are zero and the basis does not diagonalize. A pair is solved once,
  // by its first member.
  bool invertible = true;
  for (const std::vector<Eigen::Index>& cluster : equal_eigenvalue_clusters(values, firsts, 1e-8)) {
    const auto k = static_cast<Eigen::Index>(cluster.size());
    const auto mode = [&](Eigen::Index c) { return firsts[static_cast<std::size_t>(cluster[static_cast<std::size_t>(c)])]; };
    CMat y(n, k), psi(n, k);
    for (Eigen::Index c = 0; c < k; ++c) {
      y.col(c) = mode_vector(left, part, mode(c));
      psi.col(c) = mode_vector(right, part, mode(c));
    }
    CMat wt;
    if (k == 1) {  // nearly every eigenvalue
      wt = y.adjoint() * (cplx(1.0, 0.0) / y.col(0).dot(psi.col(0)));
    } else {
      const Eigen::FullPivLU<CMat> s(y.adjoint() * psi);
      if (s.isInvertible() && s.rcond() > kEpsilon) wt = s.solve(CMat(y.adjoint()));
    }
    const bool solved = wt.size() > 0 && wt.allFinite();
    invertible = invertible && solved;
    for (Eigen::Index c = 0; c < k; ++c)
      set_mode_vector(left, part, mode(c), solved ? CVec(wt.row(c).transpose()) : CVec(CVec::Zero(n)));
  }
  // cond_1(psi) = ||psi||_1 ||psi^-1||_1 exactly, in O(n^2): psi^-1 = chi^T E has the rows w_k^T (a
  // pair's second member the conjugate of its first, counted twice). Numerically singular like
  // FullPivLU: 1 / cond below n eps. The eigenvalue condition numbers likewise: kappa_k =
  // ||w_k|| ||psi_k|| / |w_k^T psi_k| (a defective mode's zero w: infinite); a pair shares its.
  Vec row_sums = Vec::Zero(n);
  double psi_norm = 0;
  EigenResult r;
  r.conditions = Vec::Constant(m, std::numeric_limits<double>::infinity());
  for (Eigen::Index k : firsts) {
    const bool pair = part[static_cast<std::size_t>(k)] == PackedPart::first;
    const CVec w = mode_vector(left, part, k), psi = mode_vector(right, part, k);
    row_sums += (pair ? 2.0 : 1.0) * w.cwiseAbs2().cwiseSqrt();
    psi_norm = std::max(psi_norm, psi.cwiseAbs2().cwiseSqrt().sum());
    const double a = std::abs(cplx(w.transpose() * psi));
    if (a > 0) r.conditions(k) = w.norm() * psi.norm() / a;
    if (pair) r.conditions(k + 1) = r.conditions(k);
  }
  r.condition = invertible ? psi_norm * row_sums.maxCoeff() : std::numeric_limits<double>::infinity();
  if (!(r.condition < 1.0 / (static_cast<double>(m) * kEpsilon))) invertible = false;

  pencil.solve_transposed(left);  // chi = E^-T w
  // The check X = chi^T F psi, formed by blocks of columns (a pair's two together) so that no
  // n x n product is held; its measure is the largest over the blocks. X itself is kept only when
  // the basis does not diagonalize and keep_check (the listing prints it then); a basis found not
  // to diagonalize only by the measure (rare: a near-defective one) is checked a second time, into X.
  const Vec magnitude = values.cwiseAbs();
  const double floor = kOrthogonalityTolerance * magnitude.maxCoeff();
  MatS h;  // a block of chi^T F psi, real for a packed basis; its storage serves every block
  CMat x;  // a packed basis's block of X
  const auto check = [&](bool keep) {
    if (keep) r.diagonalized.resize(m, m);
    constexpr Eigen::Index kBlock = 64;
    for (Eigen::Index j0 = 0, j1 = 0; j0 < m; j0 = j1) {
      j1 = std::min(m, j0 + kBlock);
      if (part[static_cast<std::size_t>(j1 - 1)] == PackedPart::first) ++j1;
      pencil.check_product(left, right.middleCols(j0, j1 - j0), h);
      const CMat* block = nullptr;
      if constexpr (packed) {
        x.resize(m, j1 - j0);
        unpack_check(h, values, j0, x);
        block = &x;
      } else {
        block = &h;
      }
      r.off_diagonal = std::max(r.off_diagonal, off_diagonal_measure(*block, j0, magnitude, floor));
      if (keep) r.diagonalized.middleCols(j0, j1 - j0) = *block;
    }
  };
  const bool kept = keep_check && !invertible;  // X is certain to be kept
  check(kept);
  r.diagonalizes = invertible && r.off_diagonal <= kOrthogonalityTolerance;
  if (!r.diagonalizes && keep_check && !kept) check(true);
  if (r.condition > kConditionWarning)
    r.warnings.push_back("the eigenvector matrix is ill-conditioned (condition estimate " +
                         format_double("%.3e", r.condition) +
                         "): the modes are nearly dependent, and modal superposition may lose digits; "
                         "--response-method direct or --system-method sparse solve without them");
  r.used = used;
  r.trace = trace;
  if constexpr (packed) {
    r.modes.packed_right = std::move(right);  // solve_real unpacks them unless keep_packed
    r.modes.packed_left = std::move(left);
  } else {
    r.modes.right = std::move(right);
    r.modes.left = std::move(left);
  }
  r.modes.eigenvalues = std::move(values);
  return r;
}

template EigenResult finish_basis(const PencilOps<Mat>&, CVec, Mat, Mat, cplx, EigenBackend, bool);
template EigenResult finish_basis(const PencilOps<CMat>&, CVec, CMat, CMat, cplx, EigenBackend, bool);

}  // namespace dynalist::solve::detail
