// Segment 3 (NTYPE=3): synthesise the C.D.F. components into a system and find its modes, or
// (--system-method sparse) keep the assembled sparse system and its few least-damped modes.
#include <optional>

#include "dynalist/cli/driver.hpp"
#include "dynalist/cli/memory_estimate.hpp"
#include "dynalist/cli/stage_times.hpp"
#include "dynalist/cli/strict_limits.hpp"
#include "dynalist/request/syn_request.hpp"
#include "dynalist/report/json_system.hpp"
#include "dynalist/report/segment3_listing.hpp"
#include "dynalist/solve/least_damped.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::cli {
namespace {

report::SystemSummary summary_of(const request::SynRequest& syn, int nu) {
  report::SystemSummary summary;
  summary.names = syn.names;
  summary.nrowg = static_cast<int>(syn.input.kdep.size());
  summary.nu = nu;
  summary.kdep = syn.input.kdep;
  return summary;
}

void run_sparse(RunContext& ctx, const deck::Case& c, const request::SynRequest& syn, const datafile::ComponentDataFile& cdf) {
  // Timed in the dense path's stages: the assembly as synthesis, the least-damped modes as eigen.
  std::optional<StageTimes::Scope> time(std::in_place, stage_times(), "synthesis");
  progress_stage(ctx, 3, "sparse assembly");
  solve::ModalData md = solve::assemble_sparse(cdf.components, syn.input);
  const int np = static_cast<int>(md.beta.rows()), dof = static_cast<int>(md.beta.cols());
  if (ctx.options.strict_limits) check_legacy_system_size(np, md.nu, 2 * dof, c.group->loc());
  const solve::ReducedSystem reduced = solve::reduce(md);

  report::SparseSystemSizes sizes;
  sizes.nctots = np;
  sizes.nuncot = md.nu;
  sizes.nrowg = static_cast<int>(syn.input.kdep.size());
  sizes.dof = dof;
  sizes.nnz_k = reduced.stiffness.nonZeros();
  sizes.nnz_c = reduced.damping.nonZeros();
  sizes.nnz_m = reduced.mass.nonZeros();
  sizes.least_damped_requested = dof > 0 ? std::min(ctx.options.least_damped, 2 * dof) : 0;
  if (dof > 0 && ctx.options.least_damped > 2 * dof)  // the listing gives the number solved for
    ctx.diags.warn("system", "--least-damped " + std::to_string(ctx.options.least_damped) +
                                 " asks for more eigenvalues than the system has (" + std::to_string(2 * dof) +
                                 "): all " + std::to_string(2 * dof) + " are found");
  solve::SparseSystemModes found;
  report::LeastDampedTable table;
  if (sizes.least_damped_requested > 0) {
    time.emplace(stage_times(), "eigen");
    progress_stage(ctx, 3, "least-damped eigenvalues");
    found = solve::least_damped_system_modes(md, reduced, sizes.least_damped_requested);
    for (const auto& w : found.modes.warnings) ctx.diags.warn("system", w);
    table = {&found.modes, &found.u_vectors};
  }

  // The sparse M.D.F.: the assembled block and no modes (NCOLT = 0), so Segment 4 cannot
  // superpose a partial mode set; it solves the system directly.
  md.title = ctx.deck.title;
  md.component_names = syn.names;
  md.truncated = false;
  md.eigenvalues = CVec(0);
  md.u_vectors = CMat(md.nu, 0);
  md.force_projection = CMat(0, md.nu);
  const int nu = md.nu;
  time.emplace(stage_times(), "M.D.F.");
  ctx.tapes.write_mdf(std::make_shared<const solve::ModalData>(std::move(md)));

  time.emplace(stage_times(), "listing");
  const report::SystemSummary summary = summary_of(syn, nu);
  ctx.listing.blank();
  ctx.listing.line(" " + ctx.deck.title);
  report::print_segment3_sparse(ctx.listing, summary, solve::constraint_matrix(syn.input, nu), sizes, table,
                                print_flags(c.start));

  if (!ctx.json_cases.wanted()) return;
  time.emplace(stage_times(), "JSON");
  nlohmann::json j = report::sparse_system_json(summary, sizes, table);
  j["case"] = ctx.case_number;
  j["ntype"] = 3;
  j["mdf_tape"] = 12;
  ctx.json_cases.add(std::move(j));
}

}  // namespace

void run_segment3(RunContext& ctx, const deck::Case& c) {
  datafile::ComponentDataFile cdf = ctx.tapes.read_cdf();
  request::SynRequest syn = request::syn_request(*c.group, cdf.components);
  if (ctx.options.system_method == SystemMethod::sparse) {
    run_sparse(ctx, c, syn, cdf);
    return;
  }
  check_memory(segment3_memory(*c.group, syn, cdf.components), memory_limit(ctx.options.max_memory));
  std::optional<StageTimes::Scope> time(std::in_place, stage_times(), "synthesis");
  progress_stage(ctx, 3, "synthesis");
  solve::SystemModel system = solve::synthesize(cdf.components, syn.input);
  if (ctx.options.strict_limits) check_legacy_system_size(system.np, system.nu, system.ncolt, c.group->loc());

  // solve_system in its two stages, timed apart.
  time.emplace(stage_times(), "eigen");
  progress_stage(ctx, 3, "system eigenvalues");
  solve::EigenOptions options;
  options.keep_check = print_flags(c.start).inovec != 1;  // the listing prints X with the eigenvectors
  options.keep_packed = true;  // take_modal_data reads psi and chi as they are packed
  solve::SystemModes modes = solve::system_modes(system, options);
  time.emplace(stage_times(), "blocks");
  progress_stage(ctx, 3, "modal data");
  modes.modal = solve::take_modal_data(system, modes, modes.eigen.warnings);
  const int nu = system.nu;
  system = solve::SystemModel();  // nor are E, F, to_u and force_to_state needed past the modal data
  for (const auto& w : modes.eigen.warnings) ctx.diags.warn("system", w);
  modes.modal.title = ctx.deck.title;
  modes.modal.component_names = syn.names;
  // The M.D.F. content stays in memory, shared with a Segment 4 of this run (which need not decode
  // the tape); the listing and JSON read its u-vectors and blocks.
  const auto md = std::make_shared<const solve::ModalData>(std::move(modes.modal));
  time.emplace(stage_times(), "M.D.F.");
  ctx.tapes.write_mdf(md);

  time.emplace(stage_times(), "listing");
  progress_stage(ctx, 3, "listing");
  const report::SystemSummary summary = summary_of(syn, nu);
  ctx.listing.blank();
  ctx.listing.line(" " + ctx.deck.title);
  report::print_segment3(ctx.listing, summary, Mat(solve::constraint_matrix(syn.input, nu)), modes.eigen, *md,
                         print_flags(c.start));

  if (!ctx.json_cases.wanted()) return;
  time.emplace(stage_times(), "JSON");
  report::JsonObject j = report::system_json(summary, modes.eigen, *md);
  j.tree["case"] = ctx.case_number;
  j.tree["ntype"] = 3;
  j.tree["mdf_tape"] = 12;
  ctx.json_cases.add(std::move(j));
}

}  // namespace dynalist::cli
