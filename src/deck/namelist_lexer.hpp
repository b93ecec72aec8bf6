// Tokens of namelist input across card boundaries (internal to the deck stage).
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/deck/cards.hpp"

namespace dynalist::deck::detail {

enum class Tok { name, number, lparen, rparen, comma, equals, star, colon, dollar, slash, end_of_deck };

struct Token {
  Tok kind = Tok::end_of_deck;
  std::string text;         // name upper-cased; number as written; dollar: the name after it ("" bare)
  double value = 0.0;       // numbers
  bool integer = false;     // number written without point or exponent
  SourceLoc loc;
};

std::string describe(const Token& t);  // "'AMASS'", "end of deck", ...
// NAN, INF or INFINITY (upper case, without a sign): how C and Fortran libraries spell the
// non-finite values, which no deck value may be.
bool spells_non_finite(const std::string& word);

class Lexer {
 public:
  Lexer(const std::vector<Card>& cards, std::size_t first_card, const std::string& deck_name, Diagnostics& diags);
  Token next();
  Token peek();
  std::size_t card_index() const { return card_; }  // index of the card holding the last token
  int column_after_last() const { return static_cast<int>(col_) + 1; }  // 1-based column after it
  const std::string& deck_name() const { return deck_; }
  SourceLoc end_loc() const;  // where "deck ends" errors point: the last card

 private:
  Token lex();
  bool advance_to_text();  // skips blanks, comments and card ends; false at end of deck
  const std::vector<Card>& cards_;
  std::size_t card_;
  std::size_t col_ = 0;  // 0-based column in cards_[card_]
  std::size_t checked_card_ = static_cast<std::size_t>(-1);
  const std::string& deck_;
  Diagnostics& diags_;
  bool has_peek_ = false;
  Token peeked_;
};

}  // namespace dynalist::deck::detail
