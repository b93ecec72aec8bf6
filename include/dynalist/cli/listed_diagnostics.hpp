// The run's diagnostics in its listing, where they arose (docs/listing.md): those met reading the
// deck under their cards in the card echo, each later one at the end of the printout of the case
// it arose in, and the error that stops a run last. Standard error and the JSON get them as before.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/deck/cards.hpp"
#include "dynalist/report/listing.hpp"

namespace dynalist::cli {

class ListedDiagnostics {
 public:
  // `cards` and `diags` must outlive this; `deck_name` as the diagnostics name the deck.
  ListedDiagnostics(const std::vector<deck::Card>& cards, std::string deck_name, const Diagnostics& diags)
      : cards_(cards), deck_name_(std::move(deck_name)), diags_(diags) {}

  // The card echo of the whole deck, each diagnostic given so far under the card it names.
  void echo(report::Listing& listing);
  // A deck error: the echo of the cards up to the error's card with their diagnostics, then the
  // error (caret and message under its card), so that the listing ends with it.
  void echo_to_error(report::Listing& listing, const InputError& error);
  // Every diagnostic given since the last call, after a blank line (nothing when there is none).
  void list_new(report::Listing& listing);
  // The error that stopped the run, after the diagnostics not listed yet. `loc` is the deck
  // location of an input error, null for a data-file or numerical error.
  void list_error(report::Listing& listing, const SourceLoc* loc, const std::string& text);

 private:
  const deck::Card* card_of(const SourceLoc& loc) const;  // null when loc names no card of the deck
  bool all_listed() const;

  const std::vector<deck::Card>& cards_;
  std::string deck_name_;
  const Diagnostics& diags_;
  std::vector<bool> listed_;  // per diagnostic given so far
};

}  // namespace dynalist::cli
