// Shared by the synthesis sources only: system numbering and the assembled PHI / G.
#pragma once
#include <vector>

#include "dynalist/solve/synthesis.hpp"

namespace dynalist::solve::detail {

struct Layout {
  int nu = 0, np = 0;
  std::vector<int> u_offset, p_offset;  // per assembled component
};

Layout layout_of(const std::vector<ComponentData>& cdf, const SynthesisInput& in);
// G widened or cut to exactly nu columns (checked columns beyond are zero), dense.
Mat constraint_g(const SynthesisInput& in, int nu);
// Block-diagonal PHI, sparse (exact zeros dropped, as sparseView does).
SpMat system_phi_sparse(const std::vector<ComponentData>& cdf, const SynthesisInput& in, const Layout& l);
// (G PHI) restricted to the KDEP columns, in KDEP order (NROWG x NROWG), compressed.
SpMat dependent_block(const SpMat& gphi, const std::vector<int>& kdep);

// How synthesize forms E_s, F_s, to_u and force_to_state: dense products of the stacked
// matrices, or block-wise (sparse) products; automatic takes dense below kBlockwiseFrom stacked
// z-coordinates. Both give the same numbers to rounding, not bit for bit.
enum class Products { automatic, dense, blockwise };
inline constexpr int kBlockwiseFrom = 200;
SystemModel synthesize_with(const std::vector<ComponentData>& cdf, const SynthesisInput& in, Products products);

// assemble_sparse without repeating check_synthesis (the caller has checked).
ModalData assemble_checked(const std::vector<ComponentData>& cdf, const SynthesisInput& in);

}  // namespace dynalist::solve::detail
