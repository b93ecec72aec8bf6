// Diagnostics in the listing (see diagnostics_listing.hpp).
#include "dynalist/report/diagnostics_listing.hpp"

#include "dynalist/report/fortran_format.hpp"

namespace dynalist::report {
namespace {

constexpr std::size_t kEchoIndent = 8;  // " NNNN   " before column 1 of the card

}  // namespace

void print_echo_heading(Listing& listing) {
  listing.line(" DYNALIST II  -  PROGRAM CARD INPUT");
  listing.line(" CARD   " + std::string("----+----1----+----2----+----3----+----4----+----5----+----6----+----7----+----8"));
}

std::string echo_line(const deck::Card& card) { return " " + fmt_i(card.number, 4) + "   " + card.text; }

std::string caret_line(int column) {
  return std::string(kEchoIndent + static_cast<std::size_t>(column > 1 ? column - 1 : 0), ' ') + "^";
}

void print_diagnostic(Listing& listing, const deck::Card* card, int column, const std::string& message, bool echoed) {
  if (card && !echoed) listing.line(echo_line(*card));
  if (card && column > 0) listing.line(caret_line(column));
  listing.line(" " + message);
}

void print_card_echo(Listing& listing, const std::vector<deck::Card>& cards,
                     const std::vector<std::vector<CardDiagnostic>>& at, bool complete) {
  print_echo_heading(listing);
  for (std::size_t k = 0; k < cards.size(); ++k) {
    listing.line(echo_line(cards[k]));
    if (k >= at.size()) continue;
    bool echoed = true;  // the first diagnostic stands under the echo line itself
    for (const CardDiagnostic& d : at[k]) {
      print_diagnostic(listing, &cards[k], d.column, d.message, echoed);
      echoed = false;
    }
  }
  if (complete) listing.blank();
}

}  // namespace dynalist::report
