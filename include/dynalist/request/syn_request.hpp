// SYN namelist values -> the Segment 3 synthesis input (manual Sections 2.3, 3.3): PRENAM names
// looked up on the C.D.F., G sized NROWG x NUNCOT, KDEP 0-based. Every error (including the
// rules of Section 2.3 found by solve::check_synthesis) is an InputError at the element's card.
#pragma once
#include <vector>

#include "dynalist/deck/group_values.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::request {

struct SynRequest {
  solve::SynthesisInput input;
  std::vector<double> names;  // PRENAM, assembly order
};

// NCOMP >= 1 with NCOMP PRENAM entries, each a component name (model::check_component_name),
// NROWG >= 0 with NROWG KDEP entries: what needs no component data file (syn_request checks
// these first).
void check_syn_counts(const deck::GroupValues& syn);
// Every PRENAM entry names a component of `on_file` (the names on the C.D.F., in file order).
void check_syn_names(const deck::GroupValues& syn, const std::vector<double>& on_file);

SynRequest syn_request(const deck::GroupValues& syn, const std::vector<solve::ComponentData>& cdf);

}  // namespace dynalist::request
