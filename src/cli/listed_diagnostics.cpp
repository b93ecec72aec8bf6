// The run's diagnostics in its listing (see listed_diagnostics.hpp).
#include "dynalist/cli/listed_diagnostics.hpp"

#include <algorithm>

#include "dynalist/report/diagnostics_listing.hpp"

namespace dynalist::cli {

const deck::Card* ListedDiagnostics::card_of(const SourceLoc& loc) const {
  if (loc.deck != deck_name_ || loc.card < 1 || static_cast<std::size_t>(loc.card) > cards_.size()) return nullptr;
  return &cards_[static_cast<std::size_t>(loc.card) - 1];  // cards are numbered from 1 without gaps
}

bool ListedDiagnostics::all_listed() const {
  return listed_.size() == diags_.items().size() && std::all_of(listed_.begin(), listed_.end(), [](bool b) { return b; });
}

void ListedDiagnostics::echo(report::Listing& listing) {
  const auto& items = diags_.items();
  listed_.resize(items.size(), false);
  std::vector<std::vector<report::CardDiagnostic>> at(cards_.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (listed_[i]) continue;
    if (const deck::Card* card = card_of(items[i].loc)) {
      at[static_cast<std::size_t>(card->number) - 1].push_back({items[i].loc.column, format(items[i])});
      listed_[i] = true;
    }
  }
  report::print_card_echo(listing, cards_, at, true);
}

void ListedDiagnostics::echo_to_error(report::Listing& listing, const InputError& error) {
  const auto& items = diags_.items();
  listed_.resize(items.size(), false);
  const deck::Card* error_card = card_of(error.loc());
  const std::size_t shown = error_card ? static_cast<std::size_t>(error_card->number) : cards_.size();
  const std::vector<deck::Card> cards(cards_.begin(), cards_.begin() + static_cast<std::ptrdiff_t>(shown));
  std::vector<std::vector<report::CardDiagnostic>> at(shown);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const deck::Card* card = card_of(items[i].loc);
    if (listed_[i] || !card || static_cast<std::size_t>(card->number) > shown) continue;
    at[static_cast<std::size_t>(card->number) - 1].push_back({items[i].loc.column, format(items[i])});
    listed_[i] = true;
  }
  if (error_card && all_listed()) {  // the error stands under its card, the echo's last
    at[shown - 1].push_back({error.loc().column, error.formatted()});
    report::print_card_echo(listing, cards, at, false);
    return;
  }
  report::print_card_echo(listing, cards, at, false);
  list_error(listing, &error.loc(), error.formatted());
}

void ListedDiagnostics::list_new(report::Listing& listing) {
  const auto& items = diags_.items();
  listed_.resize(items.size(), false);
  bool first = true;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (listed_[i]) continue;
    if (first) listing.blank();
    first = false;
    report::print_diagnostic(listing, card_of(items[i].loc), items[i].loc.column, format(items[i]));
    listed_[i] = true;
  }
}

void ListedDiagnostics::list_error(report::Listing& listing, const SourceLoc* loc, const std::string& text) {
  list_new(listing);
  listing.blank();
  const deck::Card* card = loc ? card_of(*loc) : nullptr;
  report::print_diagnostic(listing, card, card ? loc->column : 0, text);
}

}  // namespace dynalist::cli
