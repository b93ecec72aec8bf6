// Diagnostics in the listing, where they arose (docs/listing.md "Diagnostics in the listing").
// One at a card prints the card as the card echo does, a caret under the column it names (none
// when it names the whole card), then the message as standard error gives it:
//      3   $COMPO NCON=2,NFREX=1,$END
//                        ^
//  deck.dat:3:18: error: unknown variable NFREX in namelist $COMPO
// One without a card (a component's or the system's) prints its message only. Formatting only.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/deck/cards.hpp"
#include "dynalist/report/listing.hpp"

namespace dynalist::report {

// The card echo's two heading lines (the banner and the column ruler) and one card's line.
void print_echo_heading(Listing& listing);
std::string echo_line(const deck::Card& card);
// Blanks up to the card column `column` (1-based) of an echo line, then '^'.
std::string caret_line(int column);

// One diagnostic. `card` is null when it has none; `echoed` says the card's line is the one just
// printed (the card echo), so that only the caret and the message follow it.
void print_diagnostic(Listing& listing, const deck::Card* card, int column, const std::string& message,
                      bool echoed = false);

// The card echo of `cards` with each diagnostic printed under the card it names (`at[k]` the
// diagnostics of cards[k], in the order given). `complete`: the whole deck was read, so the echo
// ends with a blank line; a deck cut short by an error ends with that error instead.
struct CardDiagnostic {
  int column = 0;
  std::string message;
};
void print_card_echo(Listing& listing, const std::vector<deck::Card>& cards,
                     const std::vector<std::vector<CardDiagnostic>>& at, bool complete);

}  // namespace dynalist::report
