// Windowed reordering of a Schur form, after Kressner, "Block algorithms for reordering standard and
// generalized Schur forms" (ACM TOMS 32, 2006): the selected eigenvalues are taken in batches, the
// first `batch` selected rows below those already in place; a window of at most `window` rows ends
// at the batch's last row, the batch is moved to the window's top by LAPACK's trexc on a copy of the
// window (accumulating its transformation Z), and Z updates T's rows right of the window, T's
// columns above it and Q's columns by gemm. The window then slides up to end at the batch's new
// last row, until the batch reaches the rows in place.
#include "schur_reorder.hpp"

#include <algorithm>
#include <numeric>
#include <type_traits>

#include "blas.hpp"

namespace dynalist::solve::detail {
namespace {

using Index = Eigen::Index;

// The rows of the diagonal block that starts at row k: 2 for a real conjugate pair (a non-zero
// subdiagonal entry), else 1.
template <class MatT>
Index block_rows(const MatT& t, Index k) {
  if constexpr (std::is_same_v<MatT, Mat>)
    return k + 1 < t.rows() && t(k + 1, k) != 0.0 ? 2 : 1;
  else
    return 1;
}

// Moves the block at row ifst of the window copy tw to row ilst (0-based), accumulating into z.
// Returns trexc's info; ilst is where the block ended (also when a swap was refused).
lapack_int trexc(Mat& tw, Mat& z, Index ifst, Index& ilst, Vec& work) {
  const lapack_int n = to_int(tw.rows());
  lapack_int first = to_int(ifst) + 1, last = to_int(ilst) + 1;
  const lapack_int info =
      LAPACKE_dtrexc_work(LAPACK_COL_MAJOR, 'V', n, tw.data(), n, z.data(), n, &first, &last, work.data());
  ilst = last - 1;
  return info;
}
lapack_int trexc(CMat& tw, CMat& z, Index ifst, Index& ilst, Vec&) {
  const lapack_int n = to_int(tw.rows());
  return LAPACKE_ztrexc_work(LAPACK_COL_MAJOR, 'V', n, tw.data(), n, z.data(), n, to_int(ifst) + 1, to_int(ilst) + 1);
}

// The window's transformation z applied to the rest: T's window rows right of the window become
// z^H T, T's window columns above it T z, Q's window columns Q z; the window itself is tw.
template <class MatT>
void apply_window(MatT& t, MatT& q, Index lo, const MatT& tw, const MatT& z) {
  const Index n = t.rows(), nw = tw.rows(), end = lo + nw;
  t.block(lo, lo, nw, nw) = tw;
  if (end < n) {
    const MatT right = t.block(lo, end, nw, n - end);
    gemm<MatT>(Op::adjoint, z, Op::none, right, 0.0, t.block(lo, end, nw, n - end));
  }
  if (lo > 0) {
    const MatT above = t.block(0, lo, lo, nw);
    gemm<MatT>(Op::none, above, Op::none, z, 0.0, t.block(0, lo, lo, nw));
  }
  const MatT columns = q.middleCols(lo, nw);
  gemm<MatT>(Op::none, columns, Op::none, z, 0.0, q.middleCols(lo, nw));
}

}  // namespace

template <class MatT>
SchurReorderResult reorder_schur(const std::vector<char>& select, MatT& t, MatT& q,
                                 const SchurReorderOptions& options) {
  const Index n = t.rows();
  SchurReorderResult result;
  result.from.resize(static_cast<std::size_t>(n));
  std::iota(result.from.begin(), result.from.end(), Index{0});
  // flag[i]: row i holds a selected eigenvalue; kept in step with T as the blocks move.
  std::vector<char> flag(static_cast<std::size_t>(n), 0);
  for (Index k = 0; k < n;) {
    const Index b = block_rows(t, k);
    const char chosen =
        (select[static_cast<std::size_t>(k)] || (b == 2 && select[static_cast<std::size_t>(k + 1)])) ? 1 : 0;
    std::fill_n(flag.begin() + k, b, chosen);
    if (chosen) result.selected += b;
    k += b;
  }
  const Index batch = std::max<Index>(options.batch, 2);
  const Index window = std::max(options.window, batch + 2);
  // Moves the rows [block, block + rows) of the flags and of `from` up to row `to`.
  const auto rotate_rows = [&](Index to, Index block, Index rows) {
    std::rotate(flag.begin() + to, flag.begin() + block, flag.begin() + block + rows);
    std::rotate(result.from.begin() + to, result.from.begin() + block, result.from.begin() + block + rows);
  };
  MatT tw, z;
  Vec work(std::max<Index>(window, 1));
  Index top = 0;  // rows above `top` hold selected eigenvalues only, in their final places
  for (;;) {
    while (top < n && flag[static_cast<std::size_t>(top)]) ++top;
    Index first = top;
    while (first < n && !flag[static_cast<std::size_t>(first)]) ++first;
    if (first == n) break;
    // The batch: the selected rows from `first` on, at most `batch` of them (or one 2 x 2 block)
    // and all within `window` rows of `first`.
    Index count = 0, end = first;
    for (Index k = first; k < n;) {
      const Index b = block_rows(t, k);
      if (k + b - first > window) break;
      if (flag[static_cast<std::size_t>(k)]) {
        if (count > 0 && count + b > batch) break;
        count += b;
        end = k + b;
      }
      k += b;
    }
    for (;;) {
      Index lo = std::max(top, end - window);
      if (lo > top && block_rows(t, lo - 1) == 2) ++lo;  // the window never starts inside a 2 x 2 block
      const Index nw = end - lo;
      tw = t.block(lo, lo, nw, nw);
      z = MatT::Identity(nw, nw);
      bool moved = false, refused = false;
      Index to = 0;  // the window row the next selected block goes to
      for (Index k = 0; k < nw;) {
        const Index b = block_rows(tw, k);
        if (flag[static_cast<std::size_t>(lo + k)]) {
          if (k != to) {
            Index reached = to;
            refused = trexc(tw, z, k, reached, work) != 0;
            rotate_rows(lo + reached, lo + k, b);
            moved = true;
            if (refused) break;
          }
          to += b;
        }
        k += b;
      }
      if (moved) apply_window(t, q, lo, tw, z);
      if (refused) return result;
      if (lo == top) break;
      end = lo + count;
    }
    top += count;
  }
  result.complete = true;
  return result;
}

template SchurReorderResult reorder_schur<Mat>(const std::vector<char>&, Mat&, Mat&, const SchurReorderOptions&);
template SchurReorderResult reorder_schur<CMat>(const std::vector<char>&, CMat&, CMat&, const SchurReorderOptions&);

}  // namespace dynalist::solve::detail
