// The assembled system in O(nnz) (docs/theory.md, "The sparse system path"): block-diagonal
// PHI, M, C, K from triplets and the constraint elimination p = beta q with
//   beta = [I on the independent rows ; -(G PHI)_d^-1 (G PHI)_q on the KDEP rows],
// (G PHI)_d factorised once by sparse LU and solved only for the columns (G PHI)_q touches.
#include <algorithm>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/sparse_direct.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "synthesis_internal.hpp"

namespace dynalist::solve {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Appends the non-zeros of a dense block placed at (r0, c0).
void add_block(Triplets& t, const Mat& block, int r0, int c0) {
  for (Eigen::Index j = 0; j < block.cols(); ++j)
    for (Eigen::Index i = 0; i < block.rows(); ++i)
      if (block(i, j) != 0.0) t.emplace_back(r0 + static_cast<int>(i), c0 + static_cast<int>(j), block(i, j));
}

SpMat from_triplets(Eigen::Index rows, Eigen::Index cols, const Triplets& t) {
  SpMat m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

// Columns solved per dense right-hand-side block: bounds the work memory at NROWG x this.
constexpr Eigen::Index kSolveBlock = 64;

}  // namespace

SpMat constraint_matrix(const SynthesisInput& in, int nu) {
  const bool sparse_given = in.g_sparse.rows() > 0 || in.g_sparse.cols() > 0;
  const Eigen::Index rows = sparse_given ? in.g_sparse.rows() : in.g.rows();
  Triplets t;
  if (sparse_given) {
    for (Eigen::Index j = 0; j < std::min<Eigen::Index>(in.g_sparse.outerSize(), nu); ++j)
      for (SpMat::InnerIterator it(in.g_sparse, j); it; ++it)
        if (it.value() != 0.0) t.emplace_back(static_cast<int>(it.row()), static_cast<int>(j), it.value());
  } else {
    add_block(t, in.g.leftCols(std::min<Eigen::Index>(in.g.cols(), nu)), 0, 0);
  }
  return from_triplets(rows, nu, t);
}

int constraint_rows(const SynthesisInput& in) {
  const bool sparse_given = in.g_sparse.rows() > 0 || in.g_sparse.cols() > 0;
  return static_cast<int>(sparse_given ? in.g_sparse.rows() : in.g.rows());
}

namespace detail {

SpMat system_phi_sparse(const std::vector<ComponentData>& cdf, const SynthesisInput& in, const Layout& l) {
  Triplets t;
  for (std::size_t a = 0; a < in.components.size(); ++a)
    add_block(t, cdf[static_cast<std::size_t>(in.components[a])].model.phi, l.u_offset[a], l.p_offset[a]);
  return from_triplets(l.nu, l.np, t);
}

SpMat dependent_block(const SpMat& gphi, const std::vector<int>& kdep) {
  Triplets t;
  for (std::size_t k = 0; k < kdep.size(); ++k)
    for (SpMat::InnerIterator it(gphi, kdep[k]); it; ++it)
      t.emplace_back(static_cast<int>(it.row()), static_cast<int>(k), it.value());
  return from_triplets(gphi.rows(), static_cast<Eigen::Index>(kdep.size()), t);
}

}  // namespace detail

ModalData assemble_sparse(const std::vector<ComponentData>& cdf, const SynthesisInput& in) {
  if (const auto problems = check_synthesis(cdf, in); !problems.empty())
    throw NumericalError("system", problems.front().message);
  return detail::assemble_checked(cdf, in);
}

ModalData detail::assemble_checked(const std::vector<ComponentData>& cdf, const SynthesisInput& in) {
  const detail::Layout lay = detail::layout_of(cdf, in);

  ModalData md;
  md.system = true;
  md.nu = lay.nu;
  Triplets tm, tc, tk;
  for (std::size_t a = 0; a < in.components.size(); ++a) {
    const auto& m = cdf[static_cast<std::size_t>(in.components[a])].model;
    md.component_names.push_back(m.name);
    add_block(tm, m.mass, lay.p_offset[a], lay.p_offset[a]);
    add_block(tc, m.damping, lay.p_offset[a], lay.p_offset[a]);
    add_block(tk, m.stiffness, lay.p_offset[a], lay.p_offset[a]);
  }
  md.mass = from_triplets(lay.np, lay.np, tm);
  md.damping = from_triplets(lay.np, lay.np, tc);
  md.stiffness = from_triplets(lay.np, lay.np, tk);
  md.phi = detail::system_phi_sparse(cdf, in, lay);

  // Independent p-coordinates in ascending order are beta's columns.
  const int nrowg = static_cast<int>(in.kdep.size());
  std::vector<int> column_of(static_cast<std::size_t>(lay.np), 0);
  for (int p : in.kdep) column_of[static_cast<std::size_t>(p)] = -1;
  int nindep = 0;
  for (int& c : column_of) c = c < 0 ? -1 : nindep++;
  Triplets tb;
  tb.reserve(static_cast<std::size_t>(nindep));
  for (int p = 0; p < lay.np; ++p)
    if (column_of[static_cast<std::size_t>(p)] >= 0) tb.emplace_back(p, column_of[static_cast<std::size_t>(p)], 1.0);

  if (nrowg > 0) {
    const SpMat gphi = (constraint_matrix(in, lay.nu) * md.phi).pruned();
    SpMat ad = detail::dependent_block(gphi, in.kdep);
    RealSparseLu lu("system");
    try {
      lu.factor(ad);
    } catch (const NumericalError&) {
      throw NumericalError("system", "(G PHI)_d is singular");
    }
    // Only independent columns that a constraint touches have dependent-row entries.
    std::vector<int> touched;
    for (int p = 0; p < lay.np; ++p)
      if (column_of[static_cast<std::size_t>(p)] >= 0 && gphi.col(p).nonZeros() > 0) touched.push_back(p);
    for (std::size_t first = 0; first < touched.size(); first += kSolveBlock) {
      const auto width = static_cast<Eigen::Index>(std::min<std::size_t>(kSolveBlock, touched.size() - first));
      Mat rhs = Mat::Zero(nrowg, width);
      for (Eigen::Index c = 0; c < width; ++c)
        for (SpMat::InnerIterator it(gphi, touched[first + static_cast<std::size_t>(c)]); it; ++it)
          rhs(it.row(), c) = it.value();
      const Mat x = lu.solve(rhs);
      for (Eigen::Index c = 0; c < width; ++c) {
        const int col = column_of[static_cast<std::size_t>(touched[first + static_cast<std::size_t>(c)])];
        for (int k = 0; k < nrowg; ++k)
          if (x(k, c) != 0.0) tb.emplace_back(in.kdep[static_cast<std::size_t>(k)], col, -x(k, c));
      }
    }
  }
  md.beta = from_triplets(lay.np, nindep, tb);
  return md;
}

ReducedSystem reduce(const ModalData& assembled) {
  const SpMat bt = assembled.beta.transpose();
  auto product = [&](const SpMat& x) {
    SpMat r = (bt * (x * assembled.beta).pruned()).pruned();
    r.makeCompressed();
    return r;
  };
  return {product(assembled.mass), product(assembled.damping), product(assembled.stiffness)};
}

SparseSystemModes least_damped_system_modes(const ModalData& assembled, const ReducedSystem& reduced, int count) {
  SparseSystemModes out;
  LeastDampedOptions options;
  options.count = count;
  out.modes = least_damped_modes(reduced.mass, reduced.damping, reduced.stiffness, options, "system");
  const SpMat phib = (assembled.phi * assembled.beta).pruned();
  out.u_vectors = phib.cast<cplx>() * out.modes.vectors;
  return out;
}

}  // namespace dynalist::solve
