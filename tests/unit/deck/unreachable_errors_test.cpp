// Deck-reader errors no bad deck can show (docs/errors.md says why for each): shown here
// through the library, each with its message and location.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dynalist/deck/deck.hpp"
#include "dynalist/deck/namelist.hpp"

namespace dynalist::deck {
namespace {

std::string read_error(const std::string& path) {
  Diagnostics diags;
  try {
    read_deck(path, diags);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "no error";
}

// read_namelists (namelist-only text, used by tools and tests) has no case driver to say which
// group was expected.
TEST(UnreachableDeck, StrayCardInNamelistOnlyText) {
  Diagnostics diags;
  try {
    read_namelists(" $START NTYPE=1,$END\n   1 2\n", "t.dat", diags);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "t.dat:2:4: error: card 2 is not the start of a namelist group");
  }
}

// A deck longer than the guard (256 MB by default) is not kept for a bad deck: the same rule
// with a lowered limit, for a file (refused by its size) and for /dev/zero (which never ends:
// refused after the guard's bytes, not read until memory runs out).
TEST(UnreachableDeck, ADeckLargerThanTheGuardIsRefused) {
  SizeLimits limits;
  limits.max_array_elements = 1000;  // 64,000 bytes
  const std::string message = ": error: the deck file is larger than 64000 bytes, the size guard (--max-size raises it): is it a card deck?";
  const std::string path = (std::filesystem::temp_directory_path() / ("dynalist_long_deck_" + std::to_string(::getpid()))).string();
  std::ofstream(path) << " TITLE\n" << std::string(64000, ' ') << '\n';
  for (const std::string& deck : {path, std::string("/dev/zero")}) {
    if (!std::filesystem::exists(deck)) continue;
    try {
      read_deck_text(deck, limits);
      ADD_FAILURE() << deck << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.formatted(), deck + message);
    }
  }
  std::ofstream(path) << " TITLE\n $START NTYPE=5,$END\n";
  EXPECT_EQ(read_deck_text(path, limits), " TITLE\n $START NTYPE=5,$END\n");  // a deck within the guard is read
  std::filesystem::remove(path);
}

// A deck reaches this only with more than 4,000,000 values (half a gigabyte of elements): the
// same rule with a lowered limit.
TEST(UnreachableDeck, TooManyElementsWithALoweredLimit) {
  Diagnostics diags;
  NamelistOptions opt;
  opt.limits.max_array_elements = 5;
  try {
    read_namelists(" $COMPO NU=2,NFREE=3,PHI=3*1.,3*2.,$END\n", "t.dat", diags, opt);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "t.dat:1:31: error: too many elements for PHI (size limit 5)");
  }
  opt.limits.max_array_elements = 6;
  EXPECT_EQ(read_namelists(" $COMPO NU=2,NFREE=3,PHI=3*1.,3*2.,$END\n", "t.dat", diags, opt).at(0).arrays().at("PHI").elements.size(),
            6U);
}

// Each says why, with the system's reason.
TEST(UnreachableDeck, MissingDeckFile) {
  EXPECT_EQ(read_error("/nonexistent/deck.dat"), "/nonexistent/deck.dat: error: cannot read the deck file: No such file or directory");
}

// A folder opens but is not a deck: said at once, not taken for an empty deck.
TEST(UnreachableDeck, DeckThatIsAFolder) {
  const std::string folder = std::filesystem::temp_directory_path().string();
  EXPECT_EQ(read_error(folder), folder + ": error: cannot read the deck file: Is a directory");
}

// A file that opens but whose read fails (a failing disk): /proc/self/mem opens as a regular file
// and its first bytes, at address 0, are never mapped, so read() fails with EIO.
TEST(UnreachableDeck, UnreadableDeckFile) {
  if (!std::filesystem::exists("/proc/self/mem")) GTEST_SKIP() << "no /proc/self/mem";
  EXPECT_EQ(read_error("/proc/self/mem"), "/proc/self/mem: error: error while reading the deck file: Input/output error");
}

}  // namespace
}  // namespace dynalist::deck
