// Segment 1 printout for one component (Appendix C): summary lines, the bypass notice, the
// matrices (unless IMATX=1), the UPDATE notes and, when solved, the component modes.
#pragma once
#include "dynalist/model/component.hpp"
#include "dynalist/report/listing.hpp"
#include "dynalist/solve/component_modes.hpp"

namespace dynalist::report {

// "THE FOLLOWING INFORMATION IS FOR COMPONENT 1.00", NU/NCON/NFREE/ND lines and, when
// NFREE = 0, "SOLUTION OF THE COMPONENT EIGENPROBLEM HAS BEEN BYPASSED."
void print_component_summary(Listing& out, const model::ComponentModel& c);
// "THE LATEST VERSION OF THE COMPONENT DATA FILE IS NOW ON TAPE 10"
void print_cdf_tape(Listing& out, int tape);
// AMASS, DAMP, STIFF and PHI by rows (nothing when IMATX=1).
void print_component_matrices(Listing& out, const model::ComponentModel& c, const PrintFlags& flags);
// One line per UPDATE term: "AMASS(4,4) UPDATED FROM 3.000E-01 TO 5.000E-01" (always printed).
void print_updates(Listing& out, const model::ComponentModel& c);
// Summary, matrices, updates, then the modes (modes may be null: bypassed).
void print_segment1(Listing& out, const model::ComponentModel& c, const solve::ComponentModes* modes,
                    const PrintFlags& flags);

}  // namespace dynalist::report
