// Segment 1 printout for one component (Appendix C): the title, the COMGEN or TRAIN pages, the
// summary lines (or the bypass notice), the component modes, the tape message, the matrices
// (unless IMATX=1) and the UPDATE notes; and the case's JSON.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "dynalist/deck/fixed_inputs.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/model/component.hpp"
#include "dynalist/report/json_text.hpp"
#include "dynalist/report/listing.hpp"
#include "dynalist/solve/component_modes.hpp"

namespace dynalist::report {

// What Segment 1 hands to its printout. Pointers not set are not printed.
struct Segment1Printout {
  std::string title;                                 // the deck's title card
  const model::ComponentModel* component = nullptr;  // required
  const deck::ComgenInput* comgen_cards = nullptr;   // IGEN=1: the cards and what COMGEN built
  const model::ComgenResult* comgen = nullptr;
  const deck::TrainInput* train_cards = nullptr;     // IGEN=2
  const solve::ComponentModes* modes = nullptr;      // NFREE > 0; null when bypassed
  int latest_tape = 10;                              // the tape now holding the C.D.F.
};

// "THE FOLLOWING INFORMATION IS FOR COMPONENT 1.00", NCON/NFREE/NU/ND lines and, when
// NFREE = 0, "SOLUTION OF THE COMPONENT EIGENPROBLEM HAS BEEN BYPASSED."
void print_component_summary(Listing& out, const model::ComponentModel& c);
// "THE LATEST VERSION OF THE COMPONENT DATA FILE IS NOW ON TAPE 10"
void print_cdf_tape(Listing& out, int tape);
// AMASS, DAMP, STIFF and PHI by rows (nothing when IMATX=1).
void print_component_matrices(Listing& out, const model::ComponentModel& c, const PrintFlags& flags);
// One line per UPDATE term: "AMASS(4,4) UPDATED FROM 3.000E-01 TO 5.000E-01" (always printed).
void print_updates(Listing& out, const model::ComponentModel& c);
// The whole Segment 1 printout, in Appendix C's order.
void print_segment1(Listing& out, const Segment1Printout& what, const PrintFlags& flags);
// {"ntype": 1, "segment": 1, "component", "nu", "ncon", "nfree", "cdf_tape"} plus modes_json(...)
// and "mdf_tape" when solved, or "eigenproblem": "bypassed".
JsonObject segment1_json(const Segment1Printout& what);

}  // namespace dynalist::report
