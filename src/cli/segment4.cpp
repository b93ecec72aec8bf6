// Segment 4 (NTYPE=4): response of the system on the M.D.F., its listing, JSON and plots.
#include "dynalist/cli/driver.hpp"
#include "dynalist/request/shake_request.hpp"
#include "dynalist/cli/strict_limits.hpp"
#include "dynalist/core/parallel.hpp"
#include "dynalist/report/json_response.hpp"
#include "dynalist/report/segment4_listing.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::cli {
namespace {

std::vector<plot::Scale> scales(const deck::GroupValues& start, const char* name, std::size_t n) {
  std::vector<plot::Scale> out(n);
  for (std::size_t j = 0; j < n; ++j) {
    long col = static_cast<long>(j) + 1;
    out[j] = {start.real(name, 1, col), start.real(name, 2, col)};
  }
  return out;
}

void draw_plots(RunContext& ctx, const deck::Case& c, const request::ShakeRequest& shake, const solve::ResponseResult& result) {
  if (ctx.options.no_plots || c.start.integer("IPLOT") != 1) return;
  plot::PlotJob job;
  job.title = ctx.deck.title;
  job.case_number = ctx.case_number;
  job.case_label = "case " + std::to_string(ctx.case_number) + " (Segment 4)";
  job.kind = shake.request.kind;
  job.size_in = c.start.real("SIZE");
  for (int u : shake.request.look) job.look.push_back(u + 1);
  job.nplot = shake.plot;
  std::size_t n = job.look.size();
  job.freqsc = scales(c.start, "FREQSC", n);
  job.sinesc = scales(c.start, "SINESC", n);
  job.psdsc = scales(c.start, "PSDSC", n);
  job.perdsc = scales(c.start, "PERDSC", n);
  if (plot::plan_plots(result, job).empty()) return;
  if (!ctx.plots) {
    std::string path = ctx.options.plots.empty() ? default_plot_path(ctx.options) : ctx.options.plots;
    ctx.plots = plot::PlotSink::open(path);
  }
  plot::render_response(result, job, *ctx.plots);
}

}  // namespace

void run_segment4(RunContext& ctx, const deck::Case& c) {
  const std::shared_ptr<const solve::ModalData> tape = ctx.tapes.read_mdf();
  const solve::ModalData& mdf = *tape;
  request::ShakeRequest shake = request::shake_request(*c.group, c.wheelsets, mdf.nu);
  shake.request.method = ctx.options.response_method;
  if (ctx.options.strict_limits)
    check_legacy_response_size(shake.request.nfreq, static_cast<int>(mdf.eigenvalues.size()), c.group->loc_of("NFREQ"));

  // A sparse-path M.D.F. holds no modes: the direct method is the only correct one.
  const bool automatic_direct = solve::holds_assembled_only(mdf) && ctx.options.response_method != solve::ResponseMethod::direct;
  shake.request.method = solve::effective_method(mdf, shake.request.method);
  solve::ResponseResult result = solve::compute_response(
      mdf, shake.request, ctx.progress, ctx.options.threads > 0 ? ctx.options.threads : core::default_threads());
  for (const auto& w : result.warnings) ctx.diags.warn("system", w);
  solve::check_finite(result, "case " + std::to_string(ctx.case_number));

  progress_stage(ctx, 4, "listing");
  report::Segment4Listing what;
  what.request = &shake.request;
  what.wheelsets = &shake.wheelsets;
  what.ntime = shake.ntime;
  what.result = &result;
  ctx.listing.blank();
  ctx.listing.line(" " + ctx.deck.title);
  if (automatic_direct) {
    ctx.listing.blank();
    ctx.listing.line(" THE MODAL DATA FILE HOLDS THE SPARSE SYSTEM (SEGMENT 3 --SYSTEM-METHOD SPARSE) AND NO MODES:");
    ctx.listing.line(" THE RESPONSE IS COMPUTED BY THE DIRECT METHOD (A SPARSE SOLVE AT EVERY FREQUENCY).");
  }
  report::print_segment4(ctx.listing, what);

  if (ctx.json_cases.wanted()) {
    nlohmann::json j = report::response_json(shake.request, result);
    j["case"] = ctx.case_number;
    j["ntype"] = 4;
    j["segment"] = 4;
    j["method"] = shake.request.method == solve::ResponseMethod::direct ? "direct" : "modal";
    j["method_reason"] = automatic_direct                                        ? "sparse M.D.F. (no modes)"
                         : shake.request.method == solve::ResponseMethod::direct ? "--response-method direct"
                                                                                 : "default";
    ctx.json_cases.add(std::move(j));
  }

  draw_plots(ctx, c, shake, result);
}

}  // namespace dynalist::cli
