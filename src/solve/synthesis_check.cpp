// The three constraint rules of Section 2.3 (plus shape checks), reported with 1-based numbers.
#include <algorithm>
#include <map>

#include <Eigen/LU>
#include <Eigen/QR>

#include "dynalist/core/error.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/solve/sparse_direct.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "synthesis_internal.hpp"

namespace dynalist::solve {

namespace {

// Up to this NROWG the rank test is the dense QR (with its 1e-10 threshold) alone.
constexpr int kDenseRankCheckRows = 400;

}  // namespace

namespace detail {

Layout layout_of(const std::vector<ComponentData>& cdf, const SynthesisInput& in) {
  Layout l;
  for (int ci : in.components) {
    const auto& c = cdf[static_cast<std::size_t>(ci)];
    l.u_offset.push_back(l.nu);
    l.p_offset.push_back(l.np);
    l.nu += c.model.nu;
    l.np += c.model.n();
  }
  return l;
}

Mat constraint_g(const SynthesisInput& in, int nu) { return Mat(constraint_matrix(in, nu)); }

}  // namespace detail

std::vector<SynthesisProblem> check_synthesis(const std::vector<ComponentData>& cdf, const SynthesisInput& in) {
  std::vector<SynthesisProblem> problems;
  if (in.components.empty()) {
    problems.push_back({{}, {}, "no components are to be assembled (NCOMP = 0)"});
    return problems;
  }
  for (std::size_t a = 0; a < in.components.size(); ++a) {
    const int ci = in.components[a];
    if (ci < 0 || ci >= static_cast<int>(cdf.size()))
      problems.push_back({{}, {},
                          "assembled component " + std::to_string(a + 1) + " is not on the component data file"});
  }
  if (!problems.empty()) return problems;

  const detail::Layout l = detail::layout_of(cdf, in);
  const int nrowg = constraint_rows(in);

  // G columns beyond the system u-coordinates (column by column, rows ascending).
  auto beyond = [&](Eigen::Index i, Eigen::Index j) {
    problems.push_back({{static_cast<int>(i)}, {},
                        "G(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ") is beyond the " +
                            std::to_string(l.nu) + " system u-coordinates (NUNCOT)"});
  };
  if (in.g_sparse.rows() > 0 || in.g_sparse.cols() > 0) {
    for (Eigen::Index j = l.nu; j < in.g_sparse.outerSize(); ++j)
      for (SpMat::InnerIterator it(in.g_sparse, j); it; ++it)
        if (it.value() != 0.0) beyond(it.row(), j);
  } else {
    for (Eigen::Index j = l.nu; j < in.g.cols(); ++j)
      for (Eigen::Index i = 0; i < in.g.rows(); ++i)
        if (in.g(i, j) != 0.0) beyond(i, j);
  }

  // Rule 1: one dependent p-coordinate per constraint row.
  if (static_cast<int>(in.kdep.size()) != nrowg)
    problems.push_back({{}, {},
                        "KDEP names " + std::to_string(in.kdep.size()) + " dependent p-coordinates but NROWG = " +
                            std::to_string(nrowg) + ": each constraint row must eliminate one p-coordinate"});

  // Rule 3: dependent coordinates come from the constrained (NCON) category.
  std::map<int, std::size_t> first_use;
  bool kdep_ok = true;
  for (std::size_t k = 0; k < in.kdep.size(); ++k) {
    const int p = in.kdep[k];
    const std::string where = "KDEP(" + std::to_string(k + 1) + ") = " + std::to_string(p + 1);
    if (p < 0 || p >= l.np) {
      problems.push_back({{}, {p}, where + " is not a system p-coordinate (1 to " + std::to_string(l.np) + ")"});
      kdep_ok = false;
      continue;
    }
    if (auto it = first_use.find(p); it != first_use.end()) {
      problems.push_back({{}, {p}, where + " repeats KDEP(" + std::to_string(it->second + 1) + ")"});
      kdep_ok = false;
      continue;
    }
    first_use[p] = k;
    const std::size_t a = static_cast<std::size_t>(
        std::upper_bound(l.p_offset.begin(), l.p_offset.end(), p) - l.p_offset.begin() - 1);
    const auto& m = cdf[static_cast<std::size_t>(in.components[a])].model;
    const int local = p - l.p_offset[a];
    if (local >= m.ncon) {
      problems.push_back({{}, {p},
                          where + " is free coordinate p" + std::to_string(local + 1) + " of component " +
                              model::component_name(m.name) + " (assembled component " + std::to_string(a + 1) +
                              "); only constrained (NCON) p-coordinates may be dependent"});
      kdep_ok = false;
    }
  }
  if (!problems.empty() || !kdep_ok || nrowg == 0) return problems;

  // Rule 2: the dependent coordinates must be solvable from the constraints. (G PHI)_d is built
  // sparse; a large one is tested by sparse LU and only a failing one is taken dense to name rows.
  const SpMat gphi = (constraint_matrix(in, l.nu) * detail::system_phi_sparse(cdf, in, l)).pruned();
  const SpMat ad_sparse = detail::dependent_block(gphi, in.kdep);
  if (nrowg > kDenseRankCheckRows) {
    try {
      RealSparseLu lu("system");
      lu.factor(ad_sparse);
      return problems;
    } catch (const NumericalError&) {
    }  // singular: the dense rank check below names the dependent rows
  }
  const Mat ad(ad_sparse);
  Eigen::ColPivHouseholderQR<Mat> qr(ad.transpose());  // columns = G rows: finds the dependent rows
  qr.setThreshold(1e-10);
  const int rank = static_cast<int>(qr.rank());
  if (rank < nrowg) {
    std::vector<int> all_rows(static_cast<std::size_t>(nrowg));
    for (int i = 0; i < nrowg; ++i) all_rows[static_cast<std::size_t>(i)] = i;
    std::vector<int> bad;
    for (int k = rank; k < nrowg; ++k) bad.push_back(qr.colsPermutation().indices()[k]);
    std::sort(bad.begin(), bad.end());
    problems.push_back({bad, in.kdep,
                        "the dependent p-coordinates " + one_based_list(in.kdep, " ") +
                            " cannot be solved from constraint rows " + one_based_list(all_rows, " ") +
                            ": (G PHI)_d is singular (rank " + std::to_string(rank) + " of " +
                            std::to_string(nrowg) + ")" +
                            (rank == 0 ? std::string("; the constraint rows do not involve them")
                                       : "; row" + std::string(bad.size() > 1 ? "s " : " ") + one_based_list(bad, " ") +
                                             (bad.size() > 1 ? " depend" : " depends") + " on the others")});
  }
  return problems;
}

}  // namespace dynalist::solve
