// Segment 1 (NTYPE=1): build a component, solve its modes, put it on the C.D.F.
#include <algorithm>

#include "dynalist/cli/driver.hpp"
#include "dynalist/cli/strict_limits.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/report/segment1_listing.hpp"
#include "dynalist/solve/component_modes.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::cli {

void run_segment1(RunContext& ctx, const deck::Case& c) {
  const deck::GroupValues& compo = *c.group;
  report::PrintFlags flags = print_flags(c.start);

  model::CaseComponent built = model::build_component(c, ctx.diags, ctx.options.limits);
  const model::ComponentModel& component = built.model;

  // The latest C.D.F. (NEWTAP=0 starts a new one).
  datafile::ComponentDataFile cdf;
  if (c.start.integer("NEWTAP") != 0) cdf = ctx.tapes.read_cdf();
  for (const auto& existing : cdf.components)
    if (model::same_name(existing.model.name, component.name))
      throw InputError(compo.loc_of("COMNAM"), "component " + model::component_name(component.name) +
                                                   " is already on the component data file (tape " +
                                                   std::to_string(ctx.tapes.input_tape()) +
                                                   "); delete it first with $EDITT DELETE=" +
                                                   model::component_name(component.name) + " (Section 3.7)");
  if (ctx.options.strict_limits)
    check_legacy_cdf_size(static_cast<int>(cdf.components.size()) + 1, compo.loc_of("COMNAM"));

  // Modes of the free partition.
  solve::ComponentData data;
  data.model = component;
  std::optional<solve::ComponentModes> modes;
  if (component.nfree > 0) {
    progress_stage(ctx, 1, "component modes");
    modes = solve::solve_component(component);
    data.modes = modes->eigen.modes;
    data.modes_computed = static_cast<int>(data.modes.eigenvalues.size());
    data.mode_numbers.resize(static_cast<std::size_t>(data.modes_computed));
    for (int k = 0; k < data.modes_computed; ++k) data.mode_numbers[static_cast<std::size_t>(k)] = k + 1;
    for (const auto& w : modes->eigen.warnings) ctx.diags.warn("component " + model::component_name(component.name), w);
  }
  cdf.components.push_back(data);

  // Tapes: the C.D.F. alternates; an M.D.F. is written whenever an eigenproblem is solved.
  int latest = ctx.tapes.write_cdf(cdf);
  if (modes) {
    auto mdf = std::make_shared<solve::ModalData>(solve::component_modal_data(component, *modes));
    mdf->title = ctx.deck.title;
    ctx.tapes.write_mdf(std::move(mdf));
  }

  report::Segment1Printout printed;
  printed.title = ctx.deck.title;
  printed.component = &component;
  if (c.comgen && built.comgen) {
    printed.comgen_cards = &*c.comgen;
    printed.comgen = &*built.comgen;
  }
  if (c.train) printed.train_cards = &*c.train;
  printed.modes = modes ? &*modes : nullptr;
  printed.latest_tape = latest;
  report::print_segment1(ctx.listing, printed, flags);
  if (ctx.json_cases.wanted()) {
    report::JsonObject j = report::segment1_json(printed);
    j.tree["case"] = ctx.case_number;
    ctx.json_cases.add(std::move(j));
  }
}

}  // namespace dynalist::cli
