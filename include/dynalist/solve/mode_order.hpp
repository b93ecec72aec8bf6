// The order modes are listed in and how a mode shape is shown: the sort key of every eigen solve
// (and of the synthesis and the sweep that follow it), groups of equal eigenvalues, and a vector's
// unit scaling and principal coordinates as the 1976 listing prints them.
#pragma once
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

// The sort key: |lambda| ascending (equal within 1e-10 relative), then imaginary part ascending
// (the negative-imaginary member of a pair first), then real part ascending. result[k] = index of
// the eigenvalue placed k-th.
std::vector<int> mode_order(const CVec& eigenvalues);

// Groups of eigenvalues values(positions[c]) that agree within `tolerance` relative to the larger
// magnitude (transitively), each group as its indices c into positions, ascending. The positions
// must be in order of increasing |lambda| (modes as ordered).
std::vector<std::vector<Eigen::Index>> equal_eigenvalue_clusters(const CVec& values,
                                                                 const std::vector<Eigen::Index>& positions,
                                                                 double tolerance);

// Scales v so that its largest-magnitude entry (the first on ties) is 1 + 0i exactly; returns the
// factor applied (1 for a zero or empty v, which is left as it is).
cplx scale_to_unit_max(CVec& v);
// Indices (0-based) of the `count` largest-magnitude entries, decreasing amplitude; amplitudes
// equal within 1e-9 relative go higher index first (the 1976 printout: "10, 16, 14").
std::vector<int> principal_indices(const CVec& v, int count = 3);

}  // namespace dynalist::solve
