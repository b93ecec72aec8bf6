// The segment driver: runs a parsed deck's stacked cases in order (Section 3.1), keeping the
// tapes, the listing, the JSON results and the plots of one run.
#pragma once
#include <memory>
#include <ostream>

#include <nlohmann/json.hpp>

#include "dynalist/cli/options.hpp"
#include "dynalist/core/error.hpp"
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
  nlohmann::json& json_cases;  // array; each segment appends its case object
  std::unique_ptr<plot::PlotSink> plots;  // opened on the first plot request
  int case_number = 0;                    // 1-based, for labels
};

report::PrintFlags print_flags(const deck::GroupValues& start);

void run_segment1(RunContext& ctx, const deck::Case& c);
void run_segment2(RunContext& ctx, const deck::Case& c);
void run_segment3(RunContext& ctx, const deck::Case& c);
void run_segment4(RunContext& ctx, const deck::Case& c);

// Runs every case; exceptions propagate (the caller maps them to exit statuses).
void run_cases(RunContext& ctx);

// Echo of the card input (Section 4.1) at the top of the listing.
void echo_cards(const deck::Deck& deck, report::Listing& listing);

}  // namespace dynalist::cli
