// Segment 2: truncate component modes on the C.D.F. or delete a component (manual 2.2, 3.3).
#include <algorithm>
#include <cmath>
#include <set>

#include "dynalist/solve/synthesis.hpp"

namespace dynalist::solve {

namespace {

int modes_on_file(const ComponentData& c) { return static_cast<int>(c.modes.eigenvalues.size()); }

std::string label(const ComponentData& c) { return "component " + model::component_name(c.model.name); }

// The conjugate partner of mode k among the modes on file, -1 for a real mode.
int conjugate_partner(const CVec& lambda, int k) {
  const cplx lk = lambda[k];
  const double scale = std::max(std::abs(lk), 1e-300);
  if (std::abs(lk.imag()) <= 1e-12 * scale) return -1;
  int best = -1;
  double best_gap = 1e-8 * scale;
  for (int j = 0; j < lambda.size(); ++j) {
    if (j == k) continue;
    const double gap = std::abs(lambda[j] - std::conj(lk));
    if (gap <= best_gap) {
      best_gap = gap;
      best = j;
    }
  }
  return best;
}

}  // namespace

std::vector<EditProblem> check_mode_selection(const std::vector<ComponentData>& cdf,
                                              const std::vector<std::vector<int>>& keep) {
  std::vector<int> on_file;
  for (const auto& c : cdf) on_file.push_back(modes_on_file(c));
  return check_mode_selection(cdf, on_file, keep);
}

std::vector<EditProblem> check_mode_selection(const std::vector<ComponentData>& cdf,
                                              const std::vector<int>& modes_on_file,
                                              const std::vector<std::vector<int>>& keep) {
  std::vector<EditProblem> problems;
  if (keep.size() != cdf.size()) {
    problems.push_back({-1, -1,
                        "NMODE2 must have one entry for each of the " + std::to_string(cdf.size()) +
                            " components on the component data file, but has " + std::to_string(keep.size())});
    return problems;
  }
  for (std::size_t i = 0; i < cdf.size(); ++i) {
    const int on_file = i < modes_on_file.size() ? modes_on_file[i] : 0;
    const int ci = static_cast<int>(i);
    if (static_cast<int>(keep[i].size()) > on_file) {
      problems.push_back({ci, -1,
                          "NMODE2(" + std::to_string(i + 1) + ") = " + std::to_string(keep[i].size()) + " but " +
                              label(cdf[i]) + " has only " + std::to_string(on_file) +
                              " modes on the component data file"});
      continue;
    }
    std::set<int> seen;
    for (std::size_t k = 0; k < keep[i].size(); ++k) {
      const int m = keep[i][k];
      const std::string where = "MODES(" + std::to_string(k + 1) + "," + std::to_string(i + 1) + ") = " +
                                std::to_string(m);
      if (m < 1 || m > on_file) {
        problems.push_back({ci, static_cast<int>(k),
                            where + " is not a mode of " + label(cdf[i]) + " (modes 1 to " +
                                std::to_string(on_file) + " are on the component data file)"});
      } else if (!seen.insert(m).second) {
        problems.push_back({ci, static_cast<int>(k), where + " names mode " + std::to_string(m) + " twice"});
      }
    }
  }
  return problems;
}

std::vector<std::string> keep_modes(std::vector<ComponentData>& cdf, const std::vector<std::vector<int>>& keep) {
  std::vector<std::string> warnings;
  for (std::size_t i = 0; i < cdf.size() && i < keep.size(); ++i) {
    ComponentData& c = cdf[i];
    const ModalBasis old = c.modes;
    const std::vector<int> old_numbers = c.mode_numbers;
    const int m = static_cast<int>(keep[i].size());
    std::set<int> kept(keep[i].begin(), keep[i].end());
    c.modes.eigenvalues.resize(m);
    c.modes.right.resize(old.right.rows(), m);
    c.modes.left.resize(old.left.rows(), m);
    c.mode_numbers.assign(static_cast<std::size_t>(m), 0);
    for (int k = 0; k < m; ++k) {
      const int src = keep[i][static_cast<std::size_t>(k)] - 1;  // checked by check_mode_selection
      c.modes.eigenvalues[k] = old.eigenvalues[src];
      c.modes.right.col(k) = old.right.col(src);
      c.modes.left.col(k) = old.left.col(src);
      c.mode_numbers[static_cast<std::size_t>(k)] =
          src < static_cast<int>(old_numbers.size()) ? old_numbers[static_cast<std::size_t>(src)] : src + 1;
      const int partner = conjugate_partner(old.eigenvalues, src);
      // Report each split pair once, from the kept member (Section 4.3: the trace turns complex).
      if (partner >= 0 && !kept.count(partner + 1)) {
        warnings.push_back(label(c) + ": mode " + std::to_string(src + 1) + " is kept without its conjugate mode " +
                           std::to_string(partner + 1) +
                           "; the system matrices and trace become complex (Section 4.3)");
      }
    }
  }
  return warnings;
}

int find_component(const std::vector<ComponentData>& cdf, double name) {
  for (std::size_t i = 0; i < cdf.size(); ++i)
    if (model::same_name(cdf[i].model.name, name)) return static_cast<int>(i);
  return -1;
}

std::string check_delete(const std::vector<ComponentData>& cdf, double name) {
  if (find_component(cdf, name) >= 0) return "";
  std::string names;
  for (const auto& c : cdf) names += " " + model::component_name(c.model.name);
  return "DELETE = " + model::component_name(name) + " names no component on the component data file" +
         (cdf.empty() ? std::string(" (the file is empty)") : " (it holds" + names + ")");
}

int delete_component(std::vector<ComponentData>& cdf, double name) {
  const auto before = cdf.size();
  std::erase_if(cdf, [name](const ComponentData& c) { return model::same_name(c.model.name, name); });
  return static_cast<int>(before - cdf.size());
}

}  // namespace dynalist::solve
