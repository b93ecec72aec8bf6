// Segment 2 (NTYPE=2): edit the latest C.D.F. (keep modes, or delete a component).
#include <algorithm>

#include "dynalist/cli/driver.hpp"
#include "dynalist/request/edit_request.hpp"
#include "dynalist/report/segment1_listing.hpp"
#include "dynalist/report/segment2_listing.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::cli {

void run_segment2(RunContext& ctx, const deck::Case& c) {
  datafile::ComponentDataFile cdf = ctx.tapes.read_cdf();
  request::EditRequest edit = request::edit_request(*c.group, cdf.components, ctx.diags);
  nlohmann::json j = {{"case", ctx.case_number}, {"ntype", 2}, {"segment", 2}};

  ctx.listing.blank();
  ctx.listing.line(" " + ctx.deck.title);
  if (edit.delete_component) {
    auto& v = cdf.components;
    v.erase(std::remove_if(v.begin(), v.end(),
                           [&](const solve::ComponentData& d) { return model::same_name(d.model.name, edit.delete_name); }),
            v.end());
    int latest = ctx.tapes.write_cdf(cdf);
    report::print_deletion(ctx.listing, edit.delete_name);
    report::print_cdf_tape(ctx.listing, latest);
    j["deleted"] = model::component_name(edit.delete_name);
    j["cdf_tape"] = latest;
  } else {
    for (const auto& w : solve::keep_modes(cdf.components, edit.keep)) ctx.diags.warn(ctx.tapes.path(ctx.tapes.input_tape()), w);
    int latest = ctx.tapes.write_cdf(cdf);
    report::print_mode_edit(ctx.listing, cdf.components);
    report::print_cdf_tape(ctx.listing, latest);
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& d : cdf.components)
      kept.push_back({{"component", model::component_name(d.model.name)}, {"modes", d.mode_numbers}});
    j["kept"] = kept;
    j["cdf_tape"] = latest;
  }
  ctx.json_cases.add(std::move(j));
}

}  // namespace dynalist::cli
