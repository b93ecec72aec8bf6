// The segment driver: runs a parsed deck's stacked cases in order (Section 3.1), keeping the
// tapes, the listing, the JSON results and the plots of one run.
#pragma once
#include <functional>
#include <memory>
#include <ostream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "dynalist/cli/options.hpp"
#include "dynalist/cli/results_json.hpp"
#include "dynalist/core/error.hpp"
#include "dynalist/core/progress.hpp"
#include "dynalist/datafile/tapes.hpp"
#include "dynalist/deck/deck.hpp"
#include "dynalist/plot/plots.hpp"
#include "dynalist/report/listing.hpp"

namespace dynalist::cli {

struct RunContext {
  const Options& options;
  const deck::Deck& deck;
  report::Listing& listing;
  Diagnostics& diags;
  datafile::Tapes& tapes;
  ResultsJson& json_cases;  // each segment hands its case object over (written out, then freed)
  std::unique_ptr<plot::PlotSink> plots;  // opened on the first plot request
  int case_number = 0;                    // 1-based, for labels
  core::Progress& progress = core::no_progress();  // segment and case, frequency k of N (stderr only)
};

report::PrintFlags print_flags(const deck::GroupValues& start);

// Reports the stage "Segment N, case K" (or "Segment N, case K: step") of the current case to
// ctx.progress.
void progress_stage(RunContext& ctx, int segment, std::string_view step = {});

void run_segment1(RunContext& ctx, const deck::Case& c);
void run_segment2(RunContext& ctx, const deck::Case& c);
void run_segment3(RunContext& ctx, const deck::Case& c);
void run_segment4(RunContext& ctx, const deck::Case& c);

// How the deck's cases use the tapes folder, in order: Segments 1 (NEWTAP=1), 2 and 3 read the
// C.D.F., Segment 4 the M.D.F.; Segments 1 and 2 write the C.D.F., 1 and 3 the M.D.F. A read
// before this run's own write of that file reads a saved tape.
datafile::Tapes::FolderUse tape_use(const deck::Deck& deck);

// Runs every case, calling after_case (when given) after each; exceptions propagate (the caller
// maps them to exit statuses).
void run_cases(RunContext& ctx, const std::function<void()>& after_case = {});

}  // namespace dynalist::cli
