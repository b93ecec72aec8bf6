// Clusters of equal eigenvalues (identical subsystems: a train's wheelsets share one mode to
// 1e-15), where LAPACK's left and right vectors are not mutually biorthogonal.
#include <algorithm>
#include <cmath>

#include "eigen_internal.hpp"

namespace dynalist::solve::detail {

std::vector<std::vector<Eigen::Index>> equal_eigenvalue_clusters(const CVec& values,
                                                                 const std::vector<Eigen::Index>& positions,
                                                                 double tolerance) {
  const auto n = static_cast<Eigen::Index>(positions.size());
  std::vector<Eigen::Index> parent(static_cast<std::size_t>(n));
  for (Eigen::Index c = 0; c < n; ++c) parent[static_cast<std::size_t>(c)] = c;
  auto root = [&](Eigen::Index c) {
    while (parent[static_cast<std::size_t>(c)] != c) c = parent[static_cast<std::size_t>(c)];
    return c;
  };
  // The values are ordered by |lambda|: only a window of similar magnitude can match.
  for (Eigen::Index a = 0; a < n; ++a) {
    const cplx la = values(positions[static_cast<std::size_t>(a)]);
    for (Eigen::Index b = a + 1; b < n; ++b) {
      const cplx lb = values(positions[static_cast<std::size_t>(b)]);
      const double scale = std::max({std::abs(la), std::abs(lb), 1e-300});
      if (std::abs(lb) - std::abs(la) > tolerance * scale) break;
      if (std::abs(la - lb) <= tolerance * scale) parent[static_cast<std::size_t>(root(b))] = root(a);
    }
  }
  std::vector<std::vector<Eigen::Index>> groups;
  std::vector<Eigen::Index> group_of(static_cast<std::size_t>(n), -1);
  for (Eigen::Index c = 0; c < n; ++c) {
    const Eigen::Index r = root(c);
    if (group_of[static_cast<std::size_t>(r)] < 0) {
      group_of[static_cast<std::size_t>(r)] = static_cast<Eigen::Index>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<std::size_t>(group_of[static_cast<std::size_t>(r)])].push_back(c);
  }
  return groups;
}

}  // namespace dynalist::solve::detail
