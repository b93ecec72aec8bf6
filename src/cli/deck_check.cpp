// --check without the tapes (see deck_check.hpp).
#include "dynalist/cli/deck_check.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "dynalist/cli/size_guards.hpp"
#include "dynalist/cli/strict_limits.hpp"
#include "dynalist/datafile/tapes.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/request/edit_request.hpp"
#include "dynalist/request/shake_request.hpp"
#include "dynalist/request/syn_request.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::cli {
namespace {

// The C.D.F. as the cases leave it: every component's name, and its model when a Segment 1 case
// of this deck built it (a component read from TAPE10 is known by its name only).
struct KnownFile {
  std::vector<solve::ComponentData> components;
  std::vector<bool> built;
  bool all_built() const { return std::all_of(built.begin(), built.end(), [](bool b) { return b; }); }
  std::vector<double> names() const {
    std::vector<double> out;
    for (const auto& c : components) out.push_back(c.model.name);
    return out;
  }
};


}  // namespace

void check_deck(const deck::Deck& deck, const Options& options, datafile::FileSystem& fs) {
  datafile::Tapes tapes(options.tapes, fs);
  // nullopt: a TAPE10 that does not read (the run reports that as a data-file error).
  std::optional<KnownFile> cdf = KnownFile{};
  bool have_cdf = false;
  if (fs.exists(tapes.path(10))) {
    have_cdf = true;
    try {
      for (const auto& c : tapes.read_cdf().components) {
        solve::ComponentData named;
        named.model.name = c.model.name;  // only the names are looked at
        cdf->components.push_back(std::move(named));
        cdf->built.push_back(false);
      }
    } catch (const DataFileError&) {
      cdf.reset();
    }
  }
  bool have_mdf = fs.exists(tapes.path(12));
  std::optional<int> mdf_nu;  // NUNCOT of the M.D.F. the cases leave, when the deck made it
  int input_tape = 10;        // INT: each C.D.F. written swaps TAPE10 and TAPE11 (Section 2.5)

  int number = 0;
  for (const deck::Case& c : deck.cases) {
    ++number;
    check_size_limits(c, options.limits);
    if (options.strict_limits) check_legacy_limits(c);
    if (c.ntype < 1 || c.ntype > 4) return;  // NTYPE=5: normal termination
    const deck::GroupValues& g = *c.group;
    if (c.ntype == 1) {
      Diagnostics ignored;  // warnings of the model are the run's to give
      model::CaseComponent built = model::build_component(c, ignored, options.limits);
      if (c.start.integer("NEWTAP") == 0) cdf = KnownFile{};
      const double name = built.model.name;
      if (cdf) {
        if (solve::find_component(cdf->components, name) >= 0)
          throw InputError(g.loc_of("COMNAM"), "component " + model::component_name(name) +
                                                   " is already on the component data file (tape " +
                                                   std::to_string(input_tape) + "); delete it first with $EDITT DELETE=" +
                                                   model::component_name(name) + " (Section 3.7)");
        if (options.strict_limits)
          check_legacy_cdf_size(static_cast<int>(cdf->components.size()) + 1, g.loc_of("COMNAM"));
        solve::ComponentData data;
        data.model = std::move(built.model);
        if (data.model.nfree > 0) mdf_nu = data.model.nu;  // Segment 1 writes the component's M.D.F.
        cdf->components.push_back(std::move(data));
        cdf->built.push_back(true);
      } else if (built.model.nfree > 0) {
        mdf_nu = built.model.nu;
      }
      have_cdf = true;
      if (built.model.nfree > 0) have_mdf = true;
      input_tape = 21 - input_tape;
      continue;
    }
    if (c.ntype == 4) {
      if (!have_mdf)
        throw InputError(c.loc, "Segment 4 (case " + std::to_string(number) +
                                    ") needs a modal data file: no Segment 3 case (or Segment 1 with free coordinates) "
                                    "comes before it and the tapes folder holds no TAPE12");
      request::check_shake(g, c.wheelsets, mdf_nu);
      continue;
    }
    if (!have_cdf)
      throw InputError(c.loc, "Segment " + std::to_string(c.ntype) + " (case " + std::to_string(number) +
                                  ") needs a component data file: no Segment 1 case comes before it and the tapes folder holds no TAPE10");
    if (c.ntype == 2) {
      const double del = g.real("DELETE");
      if (cdf) request::check_edit(g, cdf->components);
      if (del != 0.0 && cdf) {
        const int at = solve::find_component(cdf->components, del);
        cdf->components.erase(cdf->components.begin() + at);
        cdf->built.erase(cdf->built.begin() + at);
      }
      input_tape = 21 - input_tape;  // the C.D.F. is written again (modes kept or a component deleted)
      continue;
    }
    // Segment 3.
    request::check_syn_counts(g);
    mdf_nu.reset();
    if (cdf && cdf->all_built()) {
      // Every component assembled has its model: the whole request, as Segment 3 checks it.
      const request::SynRequest syn = request::syn_request(g, cdf->components);
      int nu = 0;
      for (int index : syn.input.components) nu += cdf->components[static_cast<std::size_t>(index)].model.nu;
      mdf_nu = nu;
    } else if (cdf) {
      request::check_syn_names(g, cdf->names());
    }
    have_mdf = true;
  }
}

}  // namespace dynalist::cli
