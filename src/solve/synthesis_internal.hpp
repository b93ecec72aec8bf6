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
// Block-diagonal PHI (NUNCOT x NCTOTS), dense.
Mat system_phi(const std::vector<ComponentData>& cdf, const SynthesisInput& in, const Layout& l);
// G widened or cut to exactly nu columns (checked columns beyond are zero).
Mat constraint_g(const SynthesisInput& in, int nu);

}  // namespace dynalist::solve::detail
