// The --check printout: every namelist element and every fixed-format card as the reader
// understood it, with the card it came from. Formatting only; the deck is already parsed.
#pragma once
#include <ostream>
#include <string>

#include "dynalist/deck/deck.hpp"

namespace dynalist::report {

// For each case: its START (only what that $START assigned), the paired group, UPDATE, then the
// COMGEN / TRAIN / wheelset cards. Lines look like
//   COMPO AMASS(1,3) = 1082.25   [card 4]
//   COMGEN spring-damper  card 79: element=1 N1=1 N2=2 NR=0 NDIR=2 SP=17500 DA=1550 update=0
void print_check(const deck::Deck& deck, std::ostream& out);

// One number as the echo prints it: integers without decimals, reals with %.10g.
std::string check_number(double value, bool integer);

}  // namespace dynalist::report
