// Complex modes of E x' = F x: the dispatch between the two paths of eigen_paths.cpp (Eigen's
// Hessenberg-QR below the crossover state dimension, LAPACK from it on; docs/performance.md has
// the measurements behind kLapackCrossover*), and the pieces both share: mode ordering, exact
// conjugate pairs, the orthogonality measure, unit-max scaling.
#include "dynalist/solve/eigen.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "dynalist/core/error.hpp"
#include "dynalist/core/format.hpp"
#include "eigen_internal.hpp"

namespace dynalist::solve {
namespace detail {

// In place, cycle by cycle (each column moved once through one spare column): no second pair of
// n x n complex matrices, whose allocation and first touch cost more than the moves at n = 100.
void apply_order(ModalBasis& modes, const std::vector<int>& order) {
  const Eigen::Index m = modes.eigenvalues.size();
  const bool with_right = modes.right.cols() == m, with_left = modes.left.cols() == m;
  std::vector<char> placed(static_cast<std::size_t>(m), 0);
  CVec spare_right(with_right ? modes.right.rows() : 0), spare_left(with_left ? modes.left.rows() : 0);
  for (Eigen::Index start = 0; start < m; ++start) {
    if (placed[static_cast<std::size_t>(start)] || order[static_cast<std::size_t>(start)] == start) continue;
    const cplx spare_value = modes.eigenvalues(start);
    if (with_right) spare_right = modes.right.col(start);
    if (with_left) spare_left = modes.left.col(start);
    Eigen::Index k = start;
    for (;;) {  // position k takes old entry order[k]; the cycle closes when that is start
      placed[static_cast<std::size_t>(k)] = 1;
      const Eigen::Index from = order[static_cast<std::size_t>(k)];
      if (from == start) {
        modes.eigenvalues(k) = spare_value;
        if (with_right) modes.right.col(k) = spare_right;
        if (with_left) modes.left.col(k) = spare_left;
        break;
      }
      modes.eigenvalues(k) = modes.eigenvalues(from);
      if (with_right) modes.right.col(k) = modes.right.col(from);
      if (with_left) modes.left.col(k) = modes.left.col(from);
      k = from;
    }
  }
}

void order_real_modes(ModalBasis& modes) {
  const Eigen::Index m = modes.eigenvalues.size();
  const CVec& lam = modes.eigenvalues;
  std::vector<Eigen::Index> first;  // first raw index of each unit (a real value or a pair)
  std::vector<char> is_pair;
  for (Eigen::Index k = 0; k < m; ++k) {
    const bool pair = lam(k).imag() != 0 && k + 1 < m && lam(k + 1) == std::conj(lam(k));
    first.push_back(k);
    is_pair.push_back(pair ? 1 : 0);
    if (pair) ++k;
  }
  // Key of a unit: its negative-imaginary member.
  CVec key(static_cast<Eigen::Index>(first.size()));
  for (std::size_t u = 0; u < first.size(); ++u) {
    const cplx v = lam(first[u]);
    key(static_cast<Eigen::Index>(u)) = is_pair[u] ? cplx(v.real(), -std::abs(v.imag())) : v;
  }
  std::vector<int> raw;  // raw index placed k-th
  for (int u : mode_order(key)) {
    const Eigen::Index f = first[static_cast<std::size_t>(u)];
    if (!is_pair[static_cast<std::size_t>(u)]) {
      raw.push_back(static_cast<int>(f));
    } else if (lam(f).imag() < 0) {
      raw.push_back(static_cast<int>(f));
      raw.push_back(static_cast<int>(f + 1));
    } else {
      raw.push_back(static_cast<int>(f + 1));
      raw.push_back(static_cast<int>(f));
    }
  }
  apply_order(modes, raw);
}

std::vector<bool> make_exact_pairs(ModalBasis& modes) {
  const Eigen::Index m = modes.eigenvalues.size();
  const bool with_left = modes.left.cols() == m;
  std::vector<bool> pair_second(static_cast<std::size_t>(m), false);
  for (Eigen::Index k = 0; k + 1 < m; ++k) {
    cplx a = modes.eigenvalues(k), b = modes.eigenvalues(k + 1);
    if (a.imag() < 0 && std::abs(b - std::conj(a)) <= 1e-12 * std::abs(a)) {
      modes.eigenvalues(k + 1) = std::conj(a);
      modes.right.col(k + 1) = modes.right.col(k).conjugate();
      if (with_left) modes.left.col(k + 1) = modes.left.col(k).conjugate();
      pair_second[static_cast<std::size_t>(k + 1)] = true;
      ++k;
    }
  }
  return pair_second;
}

double off_diagonal_measure(const CMat& X, const CVec& eigenvalues, double tolerance) {
  // n^2 magnitudes: sqrt(re^2 + im^2) instead of std::abs (hypot, several times slower; it was 10 ms
  // of the LAPACK path at n = 400). Entries beyond 1e154 would overflow to infinity, which only
  // makes an absurd matrix fail the check.
  const Eigen::Index m = eigenvalues.size();
  const Vec magnitude = eigenvalues.cwiseAbs();
  const double max_lambda = m > 0 ? magnitude.maxCoeff() : 0.0;
  const double floor = tolerance * max_lambda;
  double worst = 0;
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = 0; i < m; ++i) {
      if (i == j) continue;
      const double a = std::sqrt(std::norm(X(i, j)));
      if (a == 0) continue;
      const double scale = std::max({magnitude(i), magnitude(j), floor});
      worst = std::max(worst, scale > 0 ? a / scale : std::numeric_limits<double>::infinity());
    }
  return worst;
}

void add_condition_warning(EigenResult& r, const EigenOptions& options) {
  if (r.condition > options.condition_warning)
    r.warnings.push_back("the eigenvector matrix is ill-conditioned (condition estimate " +
                         format_double("%.3e", r.condition) +
                         "): the modes are nearly dependent, and modal superposition may lose "
                         "digits; "
                         "--response-method direct or --system-method sparse solve without "
                         "them");
}

}  // namespace detail

namespace {

constexpr double kTieTolerance = 1e-10;  // |lambda| equal within this relative size: same magnitude
constexpr double kPairTolerance = 1e-8;  // lambda_b = conj(lambda_a) within this: one conjugate pair

}  // namespace

std::vector<int> mode_order(const CVec& eigenvalues) {
  const int m = static_cast<int>(eigenvalues.size());
  std::vector<int> idx(static_cast<std::size_t>(m));
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<double> mag(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) mag[static_cast<std::size_t>(k)] = std::abs(eigenvalues(k));
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return mag[a] < mag[b]; });
  // Runs of magnitudes equal within rounding sort by imaginary, then real part.
  std::size_t start = 0;
  while (start < idx.size()) {
    std::size_t end = start + 1;
    double base = mag[static_cast<std::size_t>(idx[start])];
    while (end < idx.size() && mag[static_cast<std::size_t>(idx[end])] - base <=
                                   kTieTolerance * std::max(base, mag[static_cast<std::size_t>(idx[end])]))
      ++end;
    std::stable_sort(idx.begin() + static_cast<long>(start), idx.begin() + static_cast<long>(end), [&](int a, int b) {
      cplx la = eigenvalues(a), lb = eigenvalues(b);
      if (la.imag() != lb.imag()) return la.imag() < lb.imag();
      return la.real() < lb.real();
    });
    start = end;
  }
  // A conjugate pair of a complex (synthesised) D may differ in |lambda| by
  // more than the tie tolerance; keep its negative-imaginary member first all
  // the same.
  for (std::size_t k = 0; k + 1 < idx.size(); ++k) {
    cplx a = eigenvalues(idx[k]), b = eigenvalues(idx[k + 1]);
    if (a.imag() > 0 && b.imag() < 0 && std::abs(a - std::conj(b)) <= kPairTolerance * std::abs(a)) {
      std::swap(idx[k], idx[k + 1]);
      ++k;
    }
  }
  return idx;
}

void order_modes(ModalBasis& modes) { detail::apply_order(modes, mode_order(modes.eigenvalues)); }

EigenBackend choose_backend(Eigen::Index n, bool real_system, const EigenOptions& options) {
  if (options.backend != EigenBackend::automatic) return options.backend;
  const int crossover = real_system ? options.lapack_crossover_real : options.lapack_crossover_complex;
  return n >= crossover ? EigenBackend::lapack : EigenBackend::eigen;
}

namespace {
// The Eigen path's left vectors are the rows of psi^-1: with psi ill-conditioned every mode's
// force projection carries cond(psi) * eps errors, not only the nearly dependent modes'. LAPACK
// computes the left vectors on their own, so an automatic solve redoes such a system there, and
// one whose basis fails its check (a defective D split by rounding can show a modest cond(psi)).
bool wants_lapack_left_vectors(const EigenResult& r, const EigenOptions& options) {
  return options.backend == EigenBackend::automatic &&
         (r.condition > options.lapack_above_condition || !r.diagonalizes);
}
}  // namespace

EigenResult solve_real(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options) {
  if (choose_backend(E.rows(), true, options) == EigenBackend::lapack)
    return detail::solve_real_lapack(E, F, subject, options);
  EigenResult r = detail::solve_real_hqr(E, F, subject, options);
  return wants_lapack_left_vectors(r, options) ? detail::solve_real_lapack(E, F, subject, options) : r;
}

EigenResult solve_complex(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options) {
  if (choose_backend(E.rows(), false, options) == EigenBackend::lapack)
    return detail::solve_complex_lapack(E, F, subject, options);
  EigenResult r = detail::solve_complex_hqr(E, F, subject, options);
  return wants_lapack_left_vectors(r, options) ? detail::solve_complex_lapack(E, F, subject, options) : r;
}

int largest_index(const CVec& v) {
  int best = -1;
  double best_mag = -1;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    double a = std::abs(v(i));
    if (a > best_mag) {
      best_mag = a;
      best = static_cast<int>(i);
    }
  }
  return best;
}

cplx scale_to_unit_max(CVec& v) {
  int k = largest_index(v);
  if (k < 0 || v(k) == cplx(0, 0)) return {1, 0};
  cplx factor = cplx(1, 0) / v(k);
  v *= factor;
  v(k) = cplx(1, 0);  // exactly, not 1 + rounding
  return factor;
}

std::vector<int> principal_indices(const CVec& v, int count) {
  // Picked one at a time like the 1976 scan: amplitudes equal within rounding
  // (u14 = u16 tied by a constraint) go to the higher coordinate number first,
  // as Appendix C lists "10, 16, 14".
  constexpr double kAmplitudeTie = 1e-9;
  std::vector<int> out;
  std::vector<bool> taken(static_cast<std::size_t>(v.size()), false);
  const Vec magnitude = v.cwiseAbs();  // once: the scan below is O(count n)
  const int wanted = count < 0 ? static_cast<int>(v.size()) : std::min(count, static_cast<int>(v.size()));
  for (int r = 0; r < wanted; ++r) {
    double top = -1;
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!taken[static_cast<std::size_t>(i)]) top = std::max(top, magnitude(i));
    int pick = -1;
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!taken[static_cast<std::size_t>(i)] && magnitude(i) >= top * (1 - kAmplitudeTie)) pick = static_cast<int>(i);
    taken[static_cast<std::size_t>(pick)] = true;
    out.push_back(pick);
  }
  return out;
}

}  // namespace dynalist::solve
