// The deck as 80-column cards.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"

namespace dynalist::deck {

struct Card {
  int number = 0;     // 1-based card (line) number in the deck
  std::string text;   // exactly 80 columns: short lines padded with blanks, tabs expanded
  std::string raw;    // the line as read (without newline)
};

// Splits text into cards. Warns (not fails) about tabs, text past column 80, and a
// non-blank column 1 on cards the caller says must have it blank (see check_column1).
std::vector<Card> split_cards(const std::string& text, const std::string& deck_name, Diagnostics& diags);
void check_column1(const Card& card, const std::string& deck_name, Diagnostics& diags);

// Where a deck that ends too early ends, for "deck ends ..." errors: the last card, at the column
// just past its text (column 1 when it is blank; no card when the deck has none).
SourceLoc end_of_deck(const std::vector<Card>& cards, const std::string& deck_name);

}  // namespace dynalist::deck
