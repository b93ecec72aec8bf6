// Diagnostics in the listing: the card as the echo prints it, a caret under the column, the message.
#include "dynalist/report/diagnostics_listing.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace dynalist::report {
namespace {

deck::Card card(int number, const std::string& text) {
  deck::Card c;
  c.number = number;
  c.text = text;
  c.text.resize(80, ' ');
  c.raw = text;
  return c;
}

const std::string kHeading =
    " DYNALIST II  -  PROGRAM CARD INPUT\n"
    " CARD   ----+----1----+----2----+----3----+----4----+----5----+----6----+----7----+----8\n";

TEST(DiagnosticsListing, TheCaretStandsUnderTheColumnOfTheEchoedCard) {
  std::ostringstream out;
  Listing listing(out);
  const std::vector<deck::Card> cards = {card(1, " TITLE"), card(2, " $START NTYPE=7,$END")};
  print_card_echo(listing, cards, {{}, {{15, "d.dat:2:15: error: NTYPE must be 1, 2, 3, 4 or 5, found 7"}}}, false);
  EXPECT_EQ(out.str(), kHeading +
                           "    1    TITLE\n"
                           "    2    $START NTYPE=7,$END\n"
                           "                      ^\n"
                           " d.dat:2:15: error: NTYPE must be 1, 2, 3, 4 or 5, found 7\n");
  // Column 15 of the card (the 7) is character 8 + 15 of the echo line, where the caret is.
  EXPECT_EQ(echo_line(cards[1]).substr(8 + 14, 1), "7");
  EXPECT_EQ(caret_line(15).size(), 8u + 15u);
}

TEST(DiagnosticsListing, ASecondDiagnosticOnACardRepeatsTheCardAndAWholeCardHasNoCaret) {
  std::ostringstream out;
  Listing listing(out);
  const std::vector<deck::Card> cards = {card(1, "XTITLE")};
  print_card_echo(listing, cards, {{{1, "d.dat:1:1: warning: one"}, {0, "d.dat:1: warning: two"}}}, true);
  EXPECT_EQ(out.str(), kHeading +
                           "    1   XTITLE\n"
                           "        ^\n"
                           " d.dat:1:1: warning: one\n"
                           "    1   XTITLE\n"
                           " d.dat:1: warning: two\n"
                           "\n");
}

TEST(DiagnosticsListing, ADiagnosticWithoutACardIsItsMessage) {
  std::ostringstream out;
  Listing listing(out);
  print_diagnostic(listing, nullptr, 0, "system: warning: beta^T K beta is singular");
  const deck::Card c = card(4, " $SHAKE NAXLE=1,$END");
  print_diagnostic(listing, &c, 9, "d.dat:4:9: error: x");
  EXPECT_EQ(out.str(),
            " system: warning: beta^T K beta is singular\n"
            "    4    $SHAKE NAXLE=1,$END\n"
            "                ^\n"
            " d.dat:4:9: error: x\n");
}

}  // namespace
}  // namespace dynalist::report
