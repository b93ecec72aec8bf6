// Text -> 80-column cards, as the 1976 card reader saw them.
#include "dynalist/deck/cards.hpp"

#include <algorithm>

namespace dynalist::deck {

namespace {
constexpr std::size_t kColumns = 80;
constexpr std::size_t kTabStop = 8;
}  // namespace

std::vector<Card> split_cards(const std::string& text, const std::string& deck_name, Diagnostics& diags) {
  std::vector<Card> cards;
  std::size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    const bool last = end == std::string::npos;
    if (last) end = text.size();
    std::string raw = text.substr(pos, end - pos);
    pos = last ? text.size() : end + 1;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();  // DOS line ends
    ++number;

    std::string expanded;
    bool had_tab = false;
    for (char ch : raw) {
      if (ch == '\t') {
        had_tab = true;
        do expanded += ' ';
        while (expanded.size() % kTabStop != 0);
      } else {
        expanded += ch;
      }
    }
    if (had_tab)
      diags.warn(SourceLoc{deck_name, number, 0},
                 "tab expanded to blanks (stops every 8 columns); fixed-format fields may shift");
    if (expanded.size() > kColumns) {
      const std::size_t first = expanded.find_first_not_of(' ', kColumns);
      if (first != std::string::npos)
        diags.warn(SourceLoc{deck_name, number, 81}, "text past column 80 ignored");
      expanded.resize(kColumns);
    }
    expanded.resize(kColumns, ' ');
    Card& card = cards.emplace_back();
    card.number = number;
    card.text = std::move(expanded);
    card.raw = std::move(raw);
  }
  return cards;
}

void check_column1(const Card& card, const std::string& deck_name, Diagnostics& diags) {
  if (!card.text.empty() && card.text[0] != ' ')
    diags.warn(SourceLoc{deck_name, card.number, 1},
               "column 1 should be blank (the 1976 reader skipped it); read anyway");
}

SourceLoc end_of_deck(const std::vector<Card>& cards, const std::string& deck_name) {
  if (cards.empty()) return SourceLoc{deck_name, 0, 0};
  const Card& last = cards.back();
  const auto text_end = last.text.find_last_not_of(' ');
  const int column = text_end == std::string::npos ? 1 : std::min(static_cast<int>(text_end) + 2, 80);
  return SourceLoc{deck_name, last.number, column};
}

}  // namespace dynalist::deck
