// Reordering of a Schur form Q T Q^H by windows (docs/theory.md "Near-defective clusters"): the
// selected eigenvalues move to T's leading rows as LAPACK's trsen moves them, one neighbouring swap
// at a time by trexc, but each swap works on a copy of a small diagonal window of T and accumulates
// the window's orthogonal (unitary) transformation Z; Z is then applied to the rest of T's rows and
// columns and to Q by one matrix product each, so the O(n) work per swap becomes level-3 BLAS.
#pragma once
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve::detail {

struct SchurReorderOptions {
  Eigen::Index batch = 32;   // selected rows moved together through one window
  Eigen::Index window = 96;  // the window's rows (at least batch + 2 are used)
};

struct SchurReorderResult {
  bool complete = false;           // false: a swap was refused (two blocks too close to exchange stably)
  Eigen::Index selected = 0;       // the selected rows (a 2 x 2 block counts both rows)
  std::vector<Eigen::Index> from;  // row i of T now holds the eigenvalue that was in row from[i]
};

// Moves the eigenvalues whose rows `select` flags (a 2 x 2 block moves whole when either of its rows
// is flagged) to T's leading rows, keeping the order of the selected ones among themselves and of
// the others among themselves, as trsen does; T and Q are updated so that Q T Q^H is unchanged. T is
// upper quasi-triangular in LAPACK's standard form for a real MatT, upper triangular for a complex
// one. A 2 x 2 block is never split at a window's edge. When a swap is refused, T and Q hold the
// reordering done so far, still a Schur form of the same matrix, and `from` says where it left each
// eigenvalue.
template <class MatT>
SchurReorderResult reorder_schur(const std::vector<char>& select, MatT& t, MatT& q,
                                 const SchurReorderOptions& options = {});

}  // namespace dynalist::solve::detail
