// EDITT -> delete-by-name or per-component keep lists, errors at the element's card.
#include "dynalist/request/edit_request.hpp"

#include <string>

#include "dynalist/model/builders.hpp"

namespace dynalist::request {
namespace {

std::string sub(const std::string& name, long i) { return name + "(" + std::to_string(i) + ")"; }
std::string sub(const std::string& name, long i, long j) {
  return name + "(" + std::to_string(i) + "," + std::to_string(j) + ")";
}

bool given(const deck::GroupValues& g, const std::string& name, long i, long j) {
  const auto it = g.arrays().find(name);
  return it != g.arrays().end() && it->second.elements.count({i, j}) > 0;
}

// The mode numbers are checked against the modes cdf holds, or against `modes_on_file` (the
// number of modes of each component) when given, and not at all when neither is known.
EditRequest read_edit(const deck::GroupValues& editt, const std::vector<solve::ComponentData>& cdf, Diagnostics& diags,
                      bool modes_known, const std::vector<int>* modes_on_file = nullptr) {
  EditRequest out;
  const double del = editt.real("DELETE");
  if (del != 0.0) {
    model::check_component_name(del, editt.loc_of("DELETE"), "DELETE");
    if (const std::string why = solve::check_delete(cdf, del); !why.empty()) throw InputError(editt.loc_of("DELETE"), why);
    if (editt.has("NMODE2") || editt.has("MODES"))
      diags.warn(editt.loc_of(editt.has("NMODE2") ? "NMODE2" : "MODES"),
                 "NMODE2 and MODES are ignored when DELETE is given (no modal editing occurs)");
    out.delete_component = true;
    out.delete_name = del;
    return out;
  }

  const long ncdf = static_cast<long>(cdf.size());
  const long entries = editt.extent("NMODE2").first;
  if (entries == 0)
    throw InputError(editt.loc(), "EDITT gives neither DELETE nor NMODE2: NMODE2 needs one entry for each of the " +
                                      std::to_string(ncdf) + " components on the component data file");
  if (entries > ncdf)
    throw InputError(editt.loc_of("NMODE2", entries),
                     sub("NMODE2", entries) + " is given but the component data file holds only " +
                         std::to_string(ncdf) + (ncdf == 1 ? " component" : " components"));
  if (entries < ncdf)
    throw InputError(editt.loc_of("NMODE2", 1), "NMODE2 has " + std::to_string(entries) + (entries == 1 ? " entry" : " entries") +
                                                    " but needs one for each of the " + std::to_string(ncdf) +
                                                    " components on the component data file");

  out.keep.resize(static_cast<std::size_t>(ncdf));
  for (long i = 1; i <= ncdf; ++i) {
    const long n = editt.integer("NMODE2", i);
    if (n < 0) throw InputError(editt.loc_of("NMODE2", i), sub("NMODE2", i) + " = " + std::to_string(n) + " must not be negative");
    for (long k = 1; k <= n; ++k) {
      if (!given(editt, "MODES", k, i))
        throw InputError(editt.loc_of("NMODE2", i), sub("NMODE2", i) + " = " + std::to_string(n) + " but " +
                                                        sub("MODES", k, i) + " is not given");
      out.keep[static_cast<std::size_t>(i - 1)].push_back(static_cast<int>(editt.integer("MODES", k, i)));
    }
  }
  // MODES entries past a component's NMODE2 are ignored, as the 1976 program read only NMODE2(i).
  if (const auto it = editt.arrays().find("MODES"); it != editt.arrays().end())
    for (const auto& [ij, e] : it->second.elements) {
      const long i = ij.second;
      if (i > ncdf) throw InputError(e.loc, sub("MODES", ij.first, i) + " is beyond the " + std::to_string(ncdf) +
                                                " components on the component data file");
      if (ij.first > editt.integer("NMODE2", i)) {
        diags.warn(e.loc, sub("MODES", ij.first, i) + " is ignored: NMODE2(" + std::to_string(i) + ") = " +
                              std::to_string(editt.integer("NMODE2", i)));
        break;  // one warning is enough
      }
    }

  if (!modes_known && !modes_on_file) return out;
  const auto problems = modes_on_file ? solve::check_mode_selection(cdf, *modes_on_file, out.keep)
                                      : solve::check_mode_selection(cdf, out.keep);
  for (const auto& p : problems) {
    const long i = p.component + 1;
    const SourceLoc loc = p.component < 0   ? editt.loc_of("NMODE2", 1)
                          : p.entry < 0     ? editt.loc_of("NMODE2", i)
                                            : editt.loc_of("MODES", p.entry + 1, i);
    throw InputError(loc, p.message);
  }
  return out;
}

}  // namespace

EditRequest edit_request(const deck::GroupValues& editt, const std::vector<solve::ComponentData>& cdf,
                         Diagnostics& diags) {
  return read_edit(editt, cdf, diags, true);
}

EditRequest check_edit(const deck::GroupValues& editt, const std::vector<solve::ComponentData>& cdf,
                       const std::vector<int>* modes_on_file) {
  Diagnostics ignored;  // the warnings are the run's to give
  return read_edit(editt, cdf, ignored, false, modes_on_file);
}

}  // namespace dynalist::request
