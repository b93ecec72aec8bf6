// The mode ordering convention, equal-eigenvalue groups and the mode-shape presentation helpers.
#include "dynalist/solve/mode_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dynalist::solve {

std::vector<int> mode_order(const CVec& eigenvalues) {
  constexpr double kTieTolerance = 1e-10;  // |lambda| equal within this relative size: same magnitude
  constexpr double kPairTolerance = 1e-8;  // lambda_b = conj(lambda_a) within this: one conjugate pair
  const int m = static_cast<int>(eigenvalues.size());
  std::vector<int> idx(static_cast<std::size_t>(m));
  std::iota(idx.begin(), idx.end(), 0);
  const Vec mag = eigenvalues.cwiseAbs();
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return mag(a) < mag(b); });
  // Runs of magnitudes equal within rounding sort by imaginary, then real part.
  for (std::size_t start = 0, end = 0; start < idx.size(); start = end) {
    const double base = mag(idx[start]);
    for (end = start + 1; end < idx.size() && mag(idx[end]) - base <= kTieTolerance * std::max(base, mag(idx[end]));)
      ++end;
    std::stable_sort(idx.begin() + static_cast<long>(start), idx.begin() + static_cast<long>(end), [&](int a, int b) {
      const cplx la = eigenvalues(a), lb = eigenvalues(b);
      return la.imag() != lb.imag() ? la.imag() < lb.imag() : la.real() < lb.real();
    });
  }
  // A conjugate pair of a complex (synthesised) D may differ in |lambda| by more than the tie
  // tolerance; its negative-imaginary member goes first all the same.
  for (std::size_t k = 0; k + 1 < idx.size(); ++k) {
    const cplx a = eigenvalues(idx[k]), b = eigenvalues(idx[k + 1]);
    if (a.imag() > 0 && b.imag() < 0 && std::abs(a - std::conj(b)) <= kPairTolerance * std::abs(a)) {
      std::swap(idx[k], idx[k + 1]);
      ++k;
    }
  }
  return idx;
}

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

cplx scale_to_unit_max(CVec& v) {
  if (v.size() == 0) return {1, 0};
  Eigen::Index k = 0;
  v.cwiseAbs().maxCoeff(&k);  // the first on ties
  if (v(k) == cplx(0, 0)) return {1, 0};
  const cplx factor = cplx(1, 0) / v(k);
  v *= factor;
  v(k) = cplx(1, 0);  // exactly, not 1 + rounding
  return factor;
}

std::vector<int> principal_indices(const CVec& v, int count) {
  // Picked one at a time like the 1976 scan: amplitudes equal within rounding (u14 = u16 tied by a
  // constraint) go to the higher coordinate number first, as Appendix C lists "10, 16, 14".
  constexpr double kAmplitudeTie = 1e-9;
  std::vector<int> out;
  std::vector<bool> taken(static_cast<std::size_t>(v.size()), false);
  const Vec magnitude = v.cwiseAbs();
  const int wanted = std::min(count, static_cast<int>(v.size()));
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
