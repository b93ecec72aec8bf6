// Every tests/bad/deck/<name>.dat fails with exactly the one-line message in <name>.expected
// (the deck named by its path relative to the source tree, as the bad-deck walker runs it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dynalist/deck/deck.hpp"

namespace dynalist::deck {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(BadDecks, EachFailsWithItsExpectedMessage) {
  const fs::path dir = fs::path(DYNALIST_SOURCE_DIR) / "tests/bad/deck";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".dat") continue;
    const std::string name = entry.path().stem().string();
    fs::path expected_path = entry.path();
    expected_path.replace_extension(".expected");
    ASSERT_TRUE(fs::exists(expected_path)) << name;
    std::string expected = slurp(expected_path);
    while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r')) expected.pop_back();
    Diagnostics diags;
    try {
      parse_deck(slurp(entry.path()), "tests/bad/deck/" + name + ".dat", diags);
      ADD_FAILURE() << name << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.formatted(), expected) << name;
    }
    ++checked;
  }
  EXPECT_GE(checked, 18);
}

// The same kinds of mistake inline, so a reader sees input and message side by side.
std::string error_of(const std::string& text) {
  Diagnostics diags;
  try {
    parse_deck(text, "x.dat", diags);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "no error";
}

TEST(BadDecks, InlineCases) {
  EXPECT_EQ(error_of(" T\n $STRAT NTYPE=1,$END\n"), "x.dat:2:2: error: unknown namelist group $STRAT (expected $START)");
  EXPECT_EQ(error_of(" T\n $START NTYPE=0,$END\n"), "x.dat:2:15: error: NTYPE must be 1, 2, 3, 4 or 5, found 0");
  // NTYPE missing altogether: blamed on the $START token.
  EXPECT_EQ(error_of(" T\n $START IFOUT=1,$END\n"), "x.dat:2:2: error: NTYPE must be 1, 2, 3, 4 or 5, found 0");
  EXPECT_EQ(error_of(" T\n $START NTYPE=1,$END\n $COMPO IGEN=7,$END\n"),
            "x.dat:3:14: error: IGEN must be 0, 1, 2 or 3, found 7");
  EXPECT_EQ(error_of(" T\n $START NTYPE=1,$END\n"), "x.dat:2:21: error: deck ends after $START NTYPE=1 at card 2: expected $COMPO");
  EXPECT_EQ(error_of(" T\n $START NTYPE=1,$END\n $COMPO NEWDAT=1,$END\n $START NTYPE=5,$END\n"),
            "x.dat:4:2: error: expected $UPDATE after $COMPO NEWDAT=1 at card 3, found $START");
  EXPECT_EQ(error_of(" T\n $START NTYPE=4,$END\n $SHAKE NWHEEL=2,$END\n    4       5.0\n $START NTYPE=5,$END\n"),
            "x.dat:5:2: error: expected a SHAKE wheelset card, found namelist $START (1 more card needed)");
  EXPECT_EQ(error_of(""), "x.dat: error: deck is empty (0 bytes): card 1 must be the title");
  // Line ends of carriage returns only: one card holding the whole deck.
  EXPECT_EQ(error_of("\r\r\r"),
            "x.dat:1:1: error: the deck's lines end in carriage returns without line feeds (3 lines): it would be read "
            "as one card; convert the line ends to LF or CR LF");
  EXPECT_EQ(error_of(" T\r $START NTYPE=5,$END"),
            "x.dat:1:3: error: the deck's lines end in carriage returns without line feeds (2 lines): it would be read "
            "as one card; convert the line ends to LF or CR LF");
  // CR LF line ends are read as usual; so is a one-card deck ending in CR LF.
  EXPECT_EQ(error_of(" T\r\n $START NTYPE=5,$END\r\n"), "no error");
  // Blank cards only: no title and no case.
  EXPECT_EQ(error_of("\n\n"), "x.dat:2:1: error: deck holds only blank cards (2 cards): card 1 must be the title, then $START");
  EXPECT_EQ(error_of("   \t\r\n"), "x.dat:1:1: error: deck holds only blank cards (1 card): card 1 must be the title, then $START");
}

}  // namespace
}  // namespace dynalist::deck
