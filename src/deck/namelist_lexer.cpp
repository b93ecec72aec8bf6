// Namelist tokens. Blanks and card ends separate tokens; `!` starts a comment to the card's end.
#include "namelist_lexer.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace dynalist::deck::detail {

namespace {
bool is_alpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }
char upper(char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); }
// Characters that may end a number or name.
bool is_delimiter(char c) {
  return c == ' ' || c == ',' || c == '(' || c == ')' || c == '=' || c == '*' || c == '$' || c == '&' ||
         c == '/' || c == '!' || c == ':';
}
}  // namespace

std::string describe(const Token& t) {
  switch (t.kind) {
    case Tok::end_of_deck: return "end of deck";
    case Tok::dollar: return "'$" + t.text + "'";
    default: return "'" + t.text + "'";
  }
}

bool spells_non_finite(const std::string& word) { return word == "NAN" || word == "INF" || word == "INFINITY"; }

Lexer::Lexer(const std::vector<Card>& cards, std::size_t first_card, const std::string& deck_name,
             Diagnostics& diags)
    : cards_(cards), card_(first_card), deck_(deck_name), diags_(diags) {}

SourceLoc Lexer::end_loc() const { return end_of_deck(cards_, deck_); }

bool Lexer::advance_to_text() {
  while (card_ < cards_.size()) {
    const std::string& t = cards_[card_].text;
    if (checked_card_ != card_) {
      checked_card_ = card_;
      check_column1(cards_[card_], deck_, diags_);
    }
    while (col_ < t.size() && t[col_] == ' ') ++col_;
    if (col_ < t.size() && t[col_] != '!') return true;
    ++card_;
    col_ = 0;
  }
  return false;
}

Token Lexer::peek() {
  if (!has_peek_) {
    peeked_ = lex();
    has_peek_ = true;
  }
  return peeked_;
}

Token Lexer::next() {
  if (has_peek_) {
    has_peek_ = false;
    return peeked_;
  }
  return lex();
}

Token Lexer::lex() {
  Token tok;
  if (!advance_to_text()) {
    tok.loc = end_loc();
    return tok;
  }
  const std::string& t = cards_[card_].text;
  tok.loc = SourceLoc{deck_, cards_[card_].number, static_cast<int>(col_) + 1};
  const char c = t[col_];
  auto single = [&](Tok k) {
    tok.kind = k;
    tok.text = std::string(1, c);
    ++col_;
    return tok;
  };
  switch (c) {
    case '(': return single(Tok::lparen);
    case ')': return single(Tok::rparen);
    case ',': return single(Tok::comma);
    case '=': return single(Tok::equals);
    case '*': return single(Tok::star);
    case ':': return single(Tok::colon);
    case '/': return single(Tok::slash);
    default: break;
  }
  if (c == '$' || c == '&') {
    tok.kind = Tok::dollar;
    ++col_;
    while (col_ < t.size() && is_alnum(t[col_])) tok.text += upper(t[col_++]);
    return tok;
  }
  if (is_alpha(c)) {
    tok.kind = Tok::name;
    while (col_ < t.size() && is_alnum(t[col_])) tok.text += upper(t[col_++]);
    return tok;
  }
  // Anything else is read up to the next delimiter and must be a number.
  const std::size_t start = col_;
  while (col_ < t.size() && !is_delimiter(t[col_])) ++col_;
  tok.text = t.substr(start, col_ - start);
  tok.kind = Tok::number;
  // Fortran: [sign] digits [. digits] [E|D [sign] digits]; at least one mantissa digit.
  std::string s;
  for (char ch : tok.text) s += upper(ch);
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (spells_non_finite(s.substr(i))) throw InputError(tok.loc, "'" + tok.text + "' is not a finite number");
  std::size_t mant = 0;
  bool point = false, exponent = false;
  while (i < s.size() && (is_digit(s[i]) || (s[i] == '.' && !point))) {
    if (s[i] == '.') point = true;
    else ++mant;
    ++i;
  }
  bool ok = mant > 0;
  if (ok && i < s.size() && (s[i] == 'E' || s[i] == 'D')) {
    exponent = true;
    s[i] = 'E';  // strtod does not know Fortran's D
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t digits_at = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    ok = i > digits_at;
  }
  ok = ok && i == s.size();
  if (!ok) throw InputError(tok.loc, "malformed number '" + tok.text + "'");
  tok.value = std::strtod(s.c_str(), nullptr);
  // Well formed but beyond double range (1E999): strtod gives Inf, which must never reach a matrix.
  if (!std::isfinite(tok.value))
    throw InputError(tok.loc, "number '" + tok.text + "' is too large (beyond 1.8E308)");
  tok.integer = !point && !exponent;
  return tok;
}

}  // namespace dynalist::deck::detail
