// The Appendix C pages COMGEN (IGEN=1) and TRAIN (IGEN=2/3) print before the component matrices:
// the control-card summary, nodal tables, elements with UPDATE marks, coordinate counts.
// The matrices themselves ("LISTED BY ROWS") are the Segment 1 printer's job.
#pragma once
#include <string>

#include "dynalist/deck/fixed_inputs.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/report/listing.hpp"

namespace dynalist::report {

// Nothing is printed when flags.imatx = 1 (Section 3.3: IMATX suppresses all COMGEN data).
void print_comgen(Listing& out, const deck::ComgenInput& cards, const model::ComgenResult& result,
                  const PrintFlags& flags);
void print_train(Listing& out, const deck::TrainInput& cards, const model::ComponentModel& model,
                 const PrintFlags& flags);

// A real value as these pages print it: ".0" for zero, F with `sig` significant digits when
// 0.1 <= |v| < 10^sig, else 1PE with sig-1 decimals; right-justified in w columns.
std::string comgen_number(double value, int w, int sig = 7);

}  // namespace dynalist::report
