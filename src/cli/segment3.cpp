// Segment 3 (NTYPE=3): synthesise the C.D.F. components into a system and find its modes.
#include "dynalist/cli/driver.hpp"
#include "dynalist/cli/strict_limits.hpp"
#include "dynalist/cli/syn_request.hpp"
#include "dynalist/report/json_system.hpp"
#include "dynalist/report/segment3_listing.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::cli {

void run_segment3(RunContext& ctx, const deck::Case& c) {
  datafile::ComponentDataFile cdf = ctx.tapes.read_cdf();
  SynRequest syn = syn_request(*c.group, cdf.components);
  solve::SystemModel system = solve::synthesize(cdf.components, syn.input);
  if (ctx.options.strict_limits) check_legacy_system_size(system.np, system.nu, system.ncolt, c.group->loc());

  solve::SystemModes modes = solve::solve_system(system);
  for (const auto& w : modes.eigen.warnings) ctx.diags.warn("system", w);
  modes.modal.title = ctx.deck.title;
  modes.modal.component_names = syn.names;
  ctx.tapes.write_mdf(modes.modal);

  report::SystemSummary summary;
  summary.names = syn.names;
  summary.nrowg = static_cast<int>(syn.input.kdep.size());
  summary.nu = system.nu;
  summary.kdep = syn.input.kdep;
  ctx.listing.blank();
  ctx.listing.line(" " + ctx.deck.title);
  report::print_segment3(ctx.listing, summary, syn.input.g, modes, print_flags(c.start));

  nlohmann::json j = {{"case", ctx.case_number}, {"ntype", 3}, {"mdf_tape", 12}};
  j.update(report::system_json(summary, modes));
  ctx.json_cases.push_back(std::move(j));
}

}  // namespace dynalist::cli
