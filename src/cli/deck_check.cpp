// --check without the tapes (see deck_check.hpp).
#include "dynalist/cli/deck_check.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "dynalist/cli/memory_estimate.hpp"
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

// The C.D.F. as the cases leave it: every component's model (a component read from TAPE10 has
// its modes too) and the number of modes it has on the file (2 NFREE when Segment 1 made it, as
// many as an EDITT kept), which --check counts without solving.
struct KnownFile {
  std::vector<solve::ComponentData> components;
  std::vector<int> modes;
};

// The sizes Segment 3 holds to the 1976 limits (--strict-limits), from the sizes of the
// components SYN assembles (the request checked already): NCTOTS, NUNCOT and NCOLT, the
// synthesised system's eigenvalues, 2 NCON + the modes of each component less 2 NROWG (the
// sparse path: twice its independent p-coordinates, NCTOTS - NROWG).
struct SystemSizes {
  int nctots = 0, nuncot = 0, ncolt = 0;
};
SystemSizes system_sizes(const KnownFile& cdf, const deck::GroupValues& syn, bool sparse) {
  SystemSizes s;
  int states = 0;
  for (long k = 1; k <= syn.integer("NCOMP"); ++k) {
    const auto i = static_cast<std::size_t>(solve::find_component(cdf.components, syn.real("PRENAM", k)));
    const model::ComponentModel& m = cdf.components[i].model;
    s.nctots += m.n();
    s.nuncot += m.nu;
    states += 2 * m.ncon + cdf.modes[i];
  }
  const int nrowg = static_cast<int>(syn.integer("NROWG"));
  s.ncolt = sparse ? 2 * (s.nctots - nrowg) : states - 2 * nrowg;
  return s;
}

}  // namespace

void check_deck(const deck::Deck& deck, const Options& options, datafile::FileSystem& fs) {
  datafile::Tapes tapes(options.tapes, fs);
  // nullopt: a TAPE10 that does not read (the run reports that as a data-file error).
  std::optional<KnownFile> cdf = KnownFile{};
  bool have_cdf = false;
  if (fs.exists(tapes.path(10))) {
    have_cdf = true;
    try {
      cdf->components = tapes.read_cdf().components;
      for (const auto& c : cdf->components) cdf->modes.push_back(static_cast<int>(c.modes.eigenvalues.size()));
    } catch (const DataFileError&) {
      cdf.reset();
    }
  }
  bool have_mdf = fs.exists(tapes.path(12));
  // NUNCOT and the number of modes of the M.D.F. the cases leave, when known: made by the deck,
  // or TAPE12 of the tapes folder until the deck writes one (unknown when it does not read).
  std::optional<int> mdf_nu;
  int mdf_modes = -1;  // -1: unknown
  if (have_mdf) {
    try {
      const std::shared_ptr<const solve::ModalData> md = tapes.read_mdf();
      mdf_nu = md->nu;
      mdf_modes = static_cast<int>(md->eigenvalues.size());
    } catch (const DataFileError&) {
    }
  }
  int input_tape = 10;        // INT: each C.D.F. written swaps TAPE10 and TAPE11 (Section 2.5)

  int number = 0;
  for (const deck::Case& c : deck.cases) {
    ++number;
    check_size_limits(c, options.limits);
    if (options.strict_limits) check_legacy_limits(c);
    if (c.ntype < 1 || c.ntype > 4) return;  // NTYPE=5: normal termination
    const deck::GroupValues& g = *c.group;
    if (c.ntype == 1) {
      // Before the component is built (its matrices are allocated). Segment 3's estimate needs the
      // components' modes, which --check does not compute: it is the run's.
      check_memory(segment1_memory(g), memory_limit(options.max_memory));
      Diagnostics ignored;  // warnings of the model are the run's to give
      model::CaseComponent built = model::build_component(c, ignored, options.limits);
      if (c.start.integer("NEWTAP") == 0) cdf = KnownFile{};
      const double name = built.model.name;
      const int nu = built.model.nu, nfree = built.model.nfree;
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
        cdf->components.push_back(std::move(data));
        cdf->modes.push_back(2 * nfree);  // the first-order eigenproblem's, all kept
      }
      if (nfree > 0) {  // Segment 1 writes the component's M.D.F.
        mdf_nu = nu;
        mdf_modes = 2 * nfree;
      }
      have_cdf = true;
      if (nfree > 0) have_mdf = true;
      input_tape = 21 - input_tape;
      continue;
    }
    if (c.ntype == 4) {
      if (!have_mdf)
        throw InputError(c.loc, "Segment 4 (case " + std::to_string(number) +
                                    ") needs a modal data file: no Segment 3 case (or Segment 1 with free coordinates) "
                                    "comes before it and the tapes folder holds no TAPE12");
      request::check_shake(g, c.wheelsets, mdf_nu);
      if (options.strict_limits && mdf_modes >= 0)
        check_legacy_response_size(g.integer("NFREQ"), mdf_modes, g.loc_of("NFREQ"));
      continue;
    }
    if (!have_cdf)
      throw InputError(c.loc, "Segment " + std::to_string(c.ntype) + " (case " + std::to_string(number) +
                                  ") needs a component data file: no Segment 1 case comes before it and the tapes folder holds no TAPE10");
    if (c.ntype == 2) {
      if (cdf) {
        const request::EditRequest edit = request::check_edit(g, cdf->components, &cdf->modes);
        if (edit.delete_component) {
          const int at = solve::find_component(cdf->components, edit.delete_name);
          cdf->components.erase(cdf->components.begin() + at);
          cdf->modes.erase(cdf->modes.begin() + at);
        } else {
          for (std::size_t i = 0; i < edit.keep.size(); ++i) cdf->modes[i] = static_cast<int>(edit.keep[i].size());
        }
      }
      input_tape = 21 - input_tape;  // the C.D.F. is written again (modes kept or a component deleted)
      continue;
    }
    // Segment 3.
    request::check_syn_counts(g);
    mdf_nu.reset();
    mdf_modes = -1;
    if (cdf) {
      (void)request::syn_request(g, cdf->components);  // the whole request, as Segment 3 checks it
      const bool sparse = options.system_method == SystemMethod::sparse;
      const SystemSizes sizes = system_sizes(*cdf, g, sparse);
      if (options.strict_limits) check_legacy_system_size(sizes.nctots, sizes.nuncot, sizes.ncolt, g.loc());
      mdf_nu = sizes.nuncot;
      mdf_modes = sparse ? 0 : sizes.ncolt;  // the sparse M.D.F. holds no modes
    }
    have_mdf = true;
  }
}

}  // namespace dynalist::cli
