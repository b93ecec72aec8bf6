// SYN -> solve::SynthesisInput; the Section 2.3 rules are cited at the KDEP / G card.
#include "dynalist/request/syn_request.hpp"

#include <algorithm>
#include <string>

#include "dynalist/core/error.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/model/component.hpp"

namespace dynalist::request {
namespace {

std::string sub(const std::string& name, long i) { return name + "(" + std::to_string(i) + ")"; }

// A counted vector (NCOMP/PRENAM, NROWG/KDEP): exactly n entries.
void check_count(const deck::GroupValues& g, const std::string& count_name, long n, const std::string& list) {
  const long have = g.extent(list).first;
  if (have > n)
    throw InputError(g.loc_of(list, have), sub(list, have) + " is given but " + count_name + " = " + std::to_string(n));
  if (have < n)
    throw InputError(g.has(count_name) ? g.loc_of(count_name) : g.loc_of(list),
                     count_name + " = " + std::to_string(n) + " but " + list + " has " + std::to_string(have) +
                         (have == 1 ? " entry" : " entries"));
}

// The card of the first G element given in a (0-based) row.
SourceLoc g_row_loc(const deck::GroupValues& syn, int row) {
  const auto it = syn.arrays().find("G");
  if (it != syn.arrays().end())
    for (const auto& [ij, e] : it->second.elements)
      if (ij.first == row + 1) return e.loc;
  return syn.loc_of("G");
}

}  // namespace

void check_syn_counts(const deck::GroupValues& syn) {
  const long ncomp = syn.integer("NCOMP");
  if (ncomp < 1) throw InputError(syn.loc_of("NCOMP"), "NCOMP = " + std::to_string(ncomp) + ": at least one component must be assembled");
  check_count(syn, "NCOMP", ncomp, "PRENAM");
  for (long i = 1; i <= ncomp; ++i) model::check_component_name(syn.real("PRENAM", i), syn.loc_of("PRENAM", i), sub("PRENAM", i));
  const long nrowg = syn.integer("NROWG");
  if (nrowg < 0) throw InputError(syn.loc_of("NROWG"), "NROWG = " + std::to_string(nrowg) + " must not be negative");
  check_count(syn, "NROWG", nrowg, "KDEP");
}

void check_syn_names(const deck::GroupValues& syn, const std::vector<double>& on_file) {
  for (long i = 1; i <= syn.integer("NCOMP"); ++i) {
    const double name = syn.real("PRENAM", i);
    if (std::any_of(on_file.begin(), on_file.end(), [&](double n) { return model::same_name(n, name); })) continue;
    std::string held;
    for (double n : on_file) held += " " + model::component_name(n);
    throw InputError(syn.loc_of("PRENAM", i), sub("PRENAM", i) + " = " + model::component_name(name) +
                                                  " is not on the component data file" +
                                                  (on_file.empty() ? std::string(" (the file is empty)") : " (it holds" + held + ")"));
  }
}

SynRequest syn_request(const deck::GroupValues& syn, const std::vector<solve::ComponentData>& cdf) {
  SynRequest out;
  solve::SynthesisInput& in = out.input;

  check_syn_counts(syn);
  std::vector<double> on_file;
  for (const auto& c : cdf) on_file.push_back(c.model.name);
  check_syn_names(syn, on_file);
  const long ncomp = syn.integer("NCOMP");
  int nu = 0;
  for (long i = 1; i <= ncomp; ++i) {
    const int index = solve::find_component(cdf, syn.real("PRENAM", i));
    in.components.push_back(index);
    out.names.push_back(cdf[static_cast<std::size_t>(index)].model.name);
    nu += cdf[static_cast<std::size_t>(index)].model.nu;
  }

  const long nrowg = syn.integer("NROWG");
  if (const auto bad = syn.outside("G", nrowg, nu)) {
    const auto [i, j] = bad->first;
    const std::string el = "G(" + std::to_string(i) + "," + std::to_string(j) + ")";
    throw InputError(bad->second, i > nrowg ? el + " is beyond NROWG = " + std::to_string(nrowg)
                                            : el + " is beyond the " + std::to_string(nu) +
                                                  " system u-coordinates (NUNCOT)");
  }
  in.g_sparse = syn.sparse_matrix("G", nrowg, nu);  // O(nnz): long trains have thousands of columns
  for (long k = 1; k <= nrowg; ++k) in.kdep.push_back(static_cast<int>(syn.integer("KDEP", k) - 1));

  for (const auto& p : solve::check_synthesis(cdf, in)) {
    SourceLoc loc = syn.loc();
    if (!p.rows.empty()) {
      loc = g_row_loc(syn, p.rows.front());
    } else if (!p.p_coords.empty()) {
      // The last KDEP entry naming it (a repeat is the later one).
      for (long k = nrowg; k >= 1; --k)
        if (in.kdep[static_cast<std::size_t>(k - 1)] == p.p_coords.front()) {
          loc = syn.loc_of("KDEP", k);
          break;
        }
    } else if (syn.has("KDEP")) {
      loc = syn.loc_of("KDEP");
    }
    throw InputError(loc, p.message);
  }
  return out;
}

}  // namespace dynalist::request
