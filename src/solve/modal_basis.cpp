// A real system's packed modes and their complex columns (modal_basis.hpp).
#include "dynalist/solve/modal_basis.hpp"

namespace dynalist::solve {

PackedLayout packed_layout(const CVec& lam) {
  const Eigen::Index m = lam.size();
  PackedLayout part(static_cast<std::size_t>(m), PackedPart::own);
  for (Eigen::Index k = 0; k + 1 < m; ++k)
    if (lam(k).imag() != 0 && lam(k + 1) == std::conj(lam(k))) {
      part[static_cast<std::size_t>(k)] = PackedPart::first;
      part[static_cast<std::size_t>(++k)] = PackedPart::second;
    }
  return part;
}

CVec packed_vector(const Mat& a, const PackedLayout& part, Eigen::Index k) {
  CVec v(a.rows());
  switch (part[static_cast<std::size_t>(k)]) {
    case PackedPart::own: v = a.col(k).cast<cplx>(); break;
    case PackedPart::first: v.real() = a.col(k), v.imag() = a.col(k + 1); break;
    case PackedPart::second: v.real() = a.col(k - 1), v.imag() = -a.col(k); break;
  }
  return v;
}

CMat unpack_vectors(const Mat& packed, const CVec& values) {
  const PackedLayout part = packed_layout(values);
  CMat out(packed.rows(), packed.cols());
  for (Eigen::Index k = 0; k < packed.cols(); ++k) out.col(k) = packed_vector(packed, part, k);
  return out;
}

void unpack_basis(ModalBasis& basis) {
  if (!basis.packed()) return;
  basis.right = unpack_vectors(basis.packed_right, basis.eigenvalues);
  basis.packed_right = Mat();  // its memory for the next
  basis.left = unpack_vectors(basis.packed_left, basis.eigenvalues);
  basis.packed_left = Mat();
}

}  // namespace dynalist::solve
