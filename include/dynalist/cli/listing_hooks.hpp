// What each segment hands to the report layer, and the calls that print it and add its JSON.
// The driver computes; these only pass results on to the printers.
#pragma once
#include <optional>

#include "dynalist/cli/driver.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/solve/component_modes.hpp"
#include "dynalist/solve/response.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::cli {

struct SegmentOneListing {
  const model::ComponentModel* component = nullptr;
  std::optional<model::ComgenResult> comgen;  // IGEN=1
  const solve::ComponentModes* modes = nullptr;  // NFREE > 0
  int latest_tape = 10;
};
void print_segment1(RunContext& ctx, const deck::Case& c, const report::PrintFlags& flags,
                    const SegmentOneListing& what);

}  // namespace dynalist::cli
