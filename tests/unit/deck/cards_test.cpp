// Cards: 80 columns, tabs, overlong lines, column 1.
#include <gtest/gtest.h>

#include "dynalist/deck/cards.hpp"

namespace dynalist::deck {
namespace {

TEST(Cards, PaddedToEightyColumnsAndNumberedByLine) {
  Diagnostics d;
  const auto c = split_cards(" TITLE\r\n $START NTYPE=5,$END\n\n", "t.dat", d);
  ASSERT_EQ(c.size(), 3u);  // the final newline does not make a card, the empty line does
  for (const Card& k : c) EXPECT_EQ(k.text.size(), 80u);
  EXPECT_EQ(c[0].raw, " TITLE");
  EXPECT_EQ(c[1].number, 2);
  EXPECT_EQ(c[1].text.substr(0, 20), " $START NTYPE=5,$END");
  EXPECT_EQ(d.warning_count(), 0u);
}

TEST(Cards, TabsExpandedAndWarned) {
  Diagnostics d;
  const auto c = split_cards("\t1\tX", "t.dat", d);
  EXPECT_EQ(c[0].text.substr(0, 17), "        1       X");
  ASSERT_EQ(d.warning_count(), 1u);
  EXPECT_EQ(format(d.items()[0]),
            "t.dat:1: warning: tab expanded to blanks (stops every 8 columns); fixed-format fields may shift");
}

TEST(Cards, TextPastColumn80IgnoredAndWarned) {
  Diagnostics d;
  const std::string line = std::string(80, 'A') + "SEQ00010";
  const auto c = split_cards(line + "\n" + std::string(80, 'B') + "    \n", "t.dat", d);
  EXPECT_EQ(c[0].text, std::string(80, 'A'));
  ASSERT_EQ(d.warning_count(), 1u);  // trailing blanks past 80 are harmless
  EXPECT_EQ(format(d.items()[0]), "t.dat:1:81: warning: text past column 80 ignored");
}

TEST(Cards, Column1MustBeBlankIsAWarning) {
  Diagnostics d;
  const auto c = split_cards("$START NTYPE=5,$END", "t.dat", d);
  check_column1(c[0], "t.dat", d);
  ASSERT_EQ(d.warning_count(), 1u);
  EXPECT_EQ(format(d.items()[0]), "t.dat:1:1: warning: column 1 should be blank (the 1976 reader skipped it); read anyway");
}

}  // namespace
}  // namespace dynalist::deck
