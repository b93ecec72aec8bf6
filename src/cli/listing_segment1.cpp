// Segment 1's printout and JSON: title, COMGEN/TRAIN pages, summary, modes, tape, matrices.
#include "dynalist/cli/listing_hooks.hpp"
#include "dynalist/report/comgen_listing.hpp"
#include "dynalist/report/json_modes.hpp"
#include "dynalist/report/modes_listing.hpp"
#include "dynalist/report/segment1_listing.hpp"

namespace dynalist::cli {

void print_segment1(RunContext& ctx, const deck::Case& c, const report::PrintFlags& flags,
                    const SegmentOneListing& what) {
  report::Listing& out = ctx.listing;
  const model::ComponentModel& m = *what.component;
  out.blank();
  out.line(" " + ctx.deck.title);
  if (c.comgen && what.comgen) report::print_comgen(out, *c.comgen, *what.comgen, flags);
  if (c.train) report::print_train(out, *c.train, m, flags);
  // Appendix C order: summary (or the bypass notice), modes, the tape message, then the matrices.
  report::print_component_summary(out, m);
  if (what.modes) {
    report::ModesListing modes;
    modes.subject = "COMPONENT";
    modes.eigen = &what.modes->eigen;
    modes.u_vectors = &what.modes->u_vectors;
    modes.p_vectors = &what.modes->p_vectors;
    // Segment 2 selects component modes by eigenvalue number, so every eigenvalue gets its row.
    modes.rows = report::TableRows::per_eigenvalue;
    report::print_modes(out, modes, flags);
  }
  report::print_cdf_tape(out, what.latest_tape);
  report::print_component_matrices(out, m, flags);
  report::print_updates(out, m);

  nlohmann::json j = {{"case", ctx.case_number},
                      {"ntype", 1},
                      {"segment", 1},
                      {"component", model::component_name(m.name)},
                      {"nu", m.nu},
                      {"ncon", m.ncon},
                      {"nfree", m.nfree},
                      {"cdf_tape", what.latest_tape}};
  if (what.modes) {
    j.update(report::modes_json(what.modes->eigen, what.modes->u_vectors, &what.modes->p_vectors));
    j["mdf_tape"] = 12;
  } else {
    j["eigenproblem"] = "bypassed";
  }
  ctx.json_cases.push_back(std::move(j));
}

}  // namespace dynalist::cli
