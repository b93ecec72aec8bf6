// The modes a dense eigen solve gives (eigen.hpp): eigenvalues with their right and left vectors,
// as complex columns, or for a real system packed as the real solvers form them, a conjugate pair
// as two real columns, so that products with a long train's sparse matrices stay real.
#pragma once
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

struct ModalBasis {
  CVec eigenvalues;  // m
  CMat right;        // state dim x m  (psi)
  CMat left;         // state dim x m  (chi), chi^T E psi = I
  // A real system's psi and chi packed (EigenOptions::keep_packed; right and left are then empty):
  // a real mode's vector is its column k; a conjugate pair, adjacent with lambda_{k+1} =
  // conj(lambda_k) exactly, is column k + i column k+1 for mode k and its conjugate for mode k+1.
  Mat packed_right{}, packed_left{};
  bool packed() const { return packed_right.cols() > 0 || packed_left.cols() > 0; }
};
// Packed vectors to complex columns (right and left filled, the packed ones released); a no-op
// for a basis that is not packed.
void unpack_basis(ModalBasis& basis);

// Where mode k's vector is in a basis: its own column k (a real mode, or any mode of a complex
// basis), or packed, as a pair's first member column k + i column k+1, as its second the conjugate,
// column k-1 - i column k.
enum class PackedPart : char { own, first, second };
using PackedLayout = std::vector<PackedPart>;
// The packed layout of a real solver's eigenvalues: a pair is adjacent and exactly conjugate.
PackedLayout packed_layout(const CVec& values);
// Mode k's complex vector from the packed columns.
CVec packed_vector(const Mat& packed, const PackedLayout& part, Eigen::Index k);
// All of them: the complex columns of packed vectors with these eigenvalues.
CMat unpack_vectors(const Mat& packed, const CVec& values);

}  // namespace dynalist::solve
