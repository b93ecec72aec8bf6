// --check's checks that need no tape (dynalist/cli/deck_check.hpp): the components a deck names
// against the names on a TAPE10 in the tapes folder and those its cases make, the order of the
// segments, and that --check writes nothing. The bad-deck walk (tests/regression/bad_decks_test.cpp)
// runs --check on every bad deck; these are the cases that need a tape in the folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dynalist/cli/deck_check.hpp"
#include "dynalist/core/error.hpp"
#include "support/golden.hpp"
#include "support/temp_folder.hpp"

namespace dynalist::cli {
namespace {

namespace fs = std::filesystem;

// The message check_deck throws for the deck text, or "" when the deck passes.
std::string check_error(const std::string& text, const std::string& tapes, bool strict = false) {
  Diagnostics diags;
  const deck::Deck deck = deck::parse_deck(text, "deck.dat", diags);
  Options options;
  options.tapes = tapes;
  options.strict_limits = strict;
  const auto files = datafile::real_file_system();
  try {
    check_deck(deck, options, *files);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "";
}

const std::string kTitle = " CHECK\n";
const std::string kOneDof =  // component 1.00, one free coordinate: Segment 1 writes an M.D.F.
    " $START NTYPE=1,NEWTAP=1,$END\n $COMPO COMNAM=1.00,NU=1,NCON=0,NFREE=1,\n"
    " AMASS(1,1)=1.,STIFF(1,1)=4.,PHI(1,1)=1.,$END\n";
const std::string kEnd = " $START NTYPE=5,$END\n";
std::string syn(const std::string& name) { return " $START NTYPE=3,$END\n $SYN NCOMP=1,PRENAM(1)=" + name + ",$END\n"; }

// A tapes folder whose TAPE10 holds component 1.00, written by a real run (and the M.D.F. of
// its two modes as TAPE12 when `with_mdf`).
void make_tape(const dynalist::testing::TempFolder& folder, bool with_mdf = false) {
  // NEWTAP=0: a new C.D.F. (NEWTAP=1 adds to the one on TAPE10, which a fresh folder lacks).
  std::string first = kOneDof;
  first.replace(first.find("NEWTAP=1"), 8, "NEWTAP=0");
  { std::ofstream(folder / "one.dat") << kTitle << first << kEnd; }
  std::string output;
  ASSERT_EQ(dynalist::testing::run_command(std::string(DYNALIST_BINARY) + " --no-plots -o /dev/null --tapes '" + folder.str() +
                                               "' '" + (folder / "one.dat").string() + "'",
                                           output),
            0)
      << output;
  ASSERT_TRUE(fs::exists(folder / "TAPE11"));  // the latest C.D.F. after one Segment 1 case
  fs::rename(folder / "TAPE11", folder / "TAPE10");
  if (!with_mdf) fs::remove(folder / "TAPE12");
}

TEST(DeckCheck, ComponentsNamedAreLookedUpOnTape10) {
  const dynalist::testing::TempFolder folder("dynalist_check");
  make_tape(folder);
  EXPECT_EQ(check_error(kTitle + syn("1.00") + kEnd, folder.str()), "");
  EXPECT_EQ(check_error(kTitle + syn("2.00") + kEnd, folder.str()),
            "deck.dat:3:25: error: PRENAM(1) = 2.00 is not on the component data file (it holds 1.00)");
  EXPECT_EQ(check_error(kTitle + " $START NTYPE=2,$END\n $EDITT DELETE=3.00,$END\n" + kEnd, folder.str()),
            "deck.dat:3:16: error: DELETE = 3.00 names no component on the component data file (it holds 1.00)");
  // NEWTAP=1 adds to the C.D.F. on TAPE10, which holds 1.00 already.
  EXPECT_EQ(check_error(kTitle + kOneDof + kEnd, folder.str()),
            "deck.dat:3:16: error: component 1.00 is already on the component data file (tape 10); delete it first "
            "with $EDITT DELETE=1.00 (Section 3.7)");
  // A component read from the tape has its model: the system it makes has one u-coordinate.
  EXPECT_EQ(check_error(kTitle + syn("1.00") +
                            " $START NTYPE=4,$END\n $SHAKE NAXLE=1,LAXLE(1)=2,NLOOK=1,LOOK(1)=1,$END\n" + kEnd,
                        folder.str()),
            "deck.dat:5:26: error: LAXLE(1) = 2 is not a system u-coordinate (1..1)");
  // ... and its modes: NFREE = 1 gives two on the C.D.F.
  EXPECT_EQ(
      check_error(kTitle + " $START NTYPE=2,$END\n $EDITT NMODE2(1)=3,MODES(1,1)=1,2,3,$END\n" + kEnd, folder.str()),
      "deck.dat:3:19: error: NMODE2(1) = 3 but component 1.00 has only 2 modes on the component data file");
  // An EDITT keeps one of them: a second EDITT may keep that one only.
  const std::string keep_one = " $START NTYPE=2,$END\n $EDITT NMODE2(1)=1,MODES(1,1)=2,$END\n";
  EXPECT_EQ(
      check_error(kTitle + keep_one + keep_one + kEnd, folder.str()),
      "deck.dat:5:32: error: MODES(1,1) = 2 is not a mode of component 1.00 (modes 1 to 1 are on the component data "
      "file)");
}

// Segment 4 alone reads TAPE12 of the tapes folder: LAXLE and LOOK are checked against its NUNCOT.
TEST(DeckCheck, Segment4AloneIsCheckedAgainstTape12) {
  const dynalist::testing::TempFolder folder("dynalist_check");
  make_tape(folder, true);
  const std::string shake = " $START NTYPE=4,$END\n $SHAKE NAXLE=1,LAXLE(1)=1,NLOOK=1,LOOK(1)=2,";
  EXPECT_EQ(check_error(kTitle + shake + "$END\n" + kEnd, folder.str()),
            "deck.dat:3:44: error: LOOK(1) = 2 is not a system u-coordinate (1..1)");
  // Until the deck writes an M.D.F. of its own: a component of two u-coordinates has u2.
  const std::string two_u =
      " $START NTYPE=1,NEWTAP=1,$END\n $COMPO COMNAM=2.00,NU=2,NCON=0,NFREE=1,\n"
      " AMASS(1,1)=1.,STIFF(1,1)=4.,PHI(1,1)=1.,PHI(2,1)=1.,$END\n";
  EXPECT_EQ(check_error(kTitle + two_u + shake + "$END\n" + kEnd, folder.str()), "");
}

TEST(DeckCheck, WithoutATapeTheCasesMustMakeTheFiles) {
  const dynalist::testing::TempFolder folder("dynalist_check");
  const std::string missing = (folder / "no such folder").string();
  EXPECT_EQ(check_error(kTitle + syn("1.00") + kEnd, missing),
            "deck.dat:2:2: error: Segment 3 (case 1) needs a component data file: no Segment 1 case comes before it and "
            "the tapes folder holds no TAPE10");
  EXPECT_EQ(check_error(kTitle + kOneDof + syn("1.00") + kEnd, missing), "");
  // The system the deck synthesises has one u-coordinate: LAXLE(1) = 2 is beyond it.
  EXPECT_EQ(check_error(kTitle + kOneDof + syn("1.00") + " $START NTYPE=4,$END\n $SHAKE NAXLE=1,LAXLE(1)=2,NLOOK=1,LOOK(1)=1,$END\n" +
                            kEnd,
                        missing),
            "deck.dat:8:26: error: LAXLE(1) = 2 is not a system u-coordinate (1..1)");
  // Deleting the only component leaves nothing to synthesise.
  EXPECT_EQ(check_error(kTitle + kOneDof + " $START NTYPE=2,$END\n $EDITT DELETE=1.00,$END\n" + syn("1.00") + kEnd, missing),
            "deck.dat:8:25: error: PRENAM(1) = 1.00 is not on the component data file (the file is empty)");
  EXPECT_FALSE(fs::exists(missing)) << "--check created the tapes folder";
}

TEST(DeckCheck, WritesNoTape) {
  const dynalist::testing::TempFolder folder("dynalist_check");
  make_tape(folder);
  std::string fresh = kOneDof;
  fresh.replace(fresh.find("NEWTAP=1"), 8, "NEWTAP=0");  // a new C.D.F.: passes beside the TAPE10
  { std::ofstream(folder / "deck.dat") << kTitle << fresh << syn("1.00") << kEnd; }
  auto listing = [&] {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder.path()))
      names.push_back(e.path().filename().string() + " " + std::to_string(fs::file_size(e.path())));
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> before = listing();
  std::string output;
  EXPECT_EQ(dynalist::testing::run_command(std::string(DYNALIST_BINARY) + " --check --tapes '" + folder.str() + "' '" +
                                               (folder / "deck.dat").string() + "' >/dev/null",
                                           output),
            0)
      << output;
  EXPECT_EQ(listing(), before);
}

}  // namespace
}  // namespace dynalist::cli
