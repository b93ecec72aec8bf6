// Every diagnostic of a run is in its listing where it arose: a deck error under its card in the
// card echo, which the error ends; a warning of the deck under its card; a run error after the
// printout of the segments before it; a case's warning after that case's printout. The listing of
// a deck or run error replaces the previous one; a run refused before it may write (an output
// over the deck) leaves the previous listing and the deck alone.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_support.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

const std::string kHeading =
    " DYNALIST II  -  PROGRAM CARD INPUT\n"
    " CARD   ----+----1----+----2----+----3----+----4----+----5----+----6----+----7----+----8\n";

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// The listing after the card echo (which ends with the first blank line).
std::string after_echo(const std::string& listing) {
  const auto end = listing.find("\n\n");
  return end == std::string::npos ? std::string() : listing.substr(end + 2);
}

TEST(ListingDiagnostics, ADeckErrorEndsTheEchoWithItsCardCaretAndMessageAndReplacesTheOldListing) {
  TempFolder dir("listing_deck_error");
  spit(dir / "unknown_variable.lst", "THE PREVIOUS LISTING\n");
  const DeckRun r = run_deck("tests/bad/deck/unknown_variable.dat", dir / "t", dir.path());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.listing, kHeading +
                           "    1    BAD DECK: UNKNOWN VARIABLE\n"
                           "    2    $START NTYPE=1,NTAPE=1,$END\n"
                           "                        ^\n"
                           " tests/bad/deck/unknown_variable.dat:2:17: error: unknown variable NTAPE in namelist $START\n");
  // Standard error and the JSON say it as before.
  EXPECT_NE(r.output.find("tests/bad/deck/unknown_variable.dat:2:17: error: unknown variable NTAPE"), std::string::npos);
  EXPECT_EQ(r.json.at("status"), 1);
  EXPECT_FALSE(fs::exists(dir / "t")) << "a deck error touches no tape";
}

TEST(ListingDiagnostics, ADeckErrorWithoutTheEchoIsItsCardCaretAndMessage) {
  TempFolder dir("listing_deck_error_no_echo");
  const DeckRun r = run_deck("tests/bad/deck/unknown_variable.dat", dir / "t", dir.path(), "--no-plots --no-echo");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.listing, "\n"
                       "    2    $START NTYPE=1,NTAPE=1,$END\n"
                       "                        ^\n"
                       " tests/bad/deck/unknown_variable.dat:2:17: error: unknown variable NTAPE in namelist $START\n");
}

TEST(ListingDiagnostics, ADeckErrorDoesNotWriteItsListingOverTheDeck) {
  TempFolder dir("listing_deck_error_over_deck");
  const std::string deck = " BAD DECK\n $START NTYPE=1,NTAPE=1,$END\n";
  spit(dir / "bad.dat", deck);
  std::string output;
  const int status = run_command("cd " + dir.str() + " && " + DYNALIST_BINARY + " --tapes t -o bad.dat bad.dat", output);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("bad.dat:2:17: error: unknown variable NTAPE"), std::string::npos) << output;
  EXPECT_EQ(read_file((dir / "bad.dat").string()), deck);
}

TEST(ListingDiagnostics, TheColumnOneWarningStandsUnderItsCardInTheEcho) {
  TempFolder dir("listing_column1");
  const fs::path deck = dir / "col1.dat";
  spit(deck, "XCOLUMN ONE\n $START NTYPE=5,$END\n");
  const DeckRun r = run_deck(deck.string(), dir / "t", dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.listing.substr(0, r.listing.find("    2 ")),
            kHeading + "    1   XCOLUMN ONE\n" + "        ^\n" + " " + deck.string() +
                ":1:1: warning: column 1 should be blank (the 1976 reader skipped it); read anyway\n");
  EXPECT_NE(r.output.find(deck.string() + ":1:1: warning: column 1 should be blank"), std::string::npos);
}

TEST(ListingDiagnostics, AFixedFormatCardWarningStandsUnderItsCardInTheEcho) {
  TempFolder dir("listing_fixed_card");
  const DeckRun r = run_deck("tests/bad/shake/spring_card_as_wheelset.dat", dir / "t", dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string block =
      "    9   "
      "    1    1    2    0    6        17500.0         1550.0\n"
      "                 ^\n"
      " tests/bad/shake/spring_card_as_wheelset.dat:9:10: warning: SHAKE wheelset card: field GAUGE '    1    2' "
      "(columns 6-15) has blanks inside the number: read as 12 (blanks ignored); the 1976 reader read it as 100002 "
      "(blanks as zeros)\n"
      "   10    $START NTYPE=5,$END\n";
  EXPECT_NE(r.listing.find(block), std::string::npos) << r.listing;
}

// Segment 1 runs, Segment 4's periodic input overflows: the listing holds Segment 1's printout as
// a deck of that case alone prints it, then the error.
TEST(ListingDiagnostics, ANumericalErrorMidRunLeavesTheEarlierSegmentsAndEndsWithTheError) {
  TempFolder dir("listing_numerical");
  const std::string bad = "tests/bad/numerical/periodic_not_finite.dat";
  const DeckRun r = run_deck(bad, dir / "t", dir.path());
  EXPECT_EQ(r.status, 3) << r.output;
  const std::string text = read_file(std::string(DYNALIST_SOURCE_DIR) + "/" + bad);
  const fs::path alone = dir / "segment1_alone.dat";
  spit(alone, text.substr(0, text.find(" $START NTYPE=4")) + " $START NTYPE=5,$END\n");
  const DeckRun ok = run_deck(alone.string(), dir / "t1", dir.path());
  ASSERT_EQ(ok.status, 0) << ok.output;
  const std::string segment1 = after_echo(ok.listing);
  ASSERT_NE(segment1.find("EIGENVALUES"), std::string::npos) << ok.listing;
  EXPECT_EQ(after_echo(r.listing), segment1 + "\n case 2: error: the periodic input waveform is not finite\n");
}

TEST(ListingDiagnostics, ACaseWarningFollowsThatCasePrintout) {
  TempFolder dir("listing_case_warning");
  const DeckRun r = run_deck("tests/bad/numerical/ill_conditioned_modes.dat", dir / "t", dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string warning = "component 1.00: warning: the eigenvector matrix is ill-conditioned (condition estimate";
  const auto at = r.listing.rfind("\n\n " + warning);
  ASSERT_NE(at, std::string::npos) << r.listing;
  EXPECT_EQ(r.listing.find('\n', at + 2), r.listing.size() - 1) << "the warning is the listing's last line";
  EXPECT_NE(r.output.find(warning), std::string::npos);
}

TEST(ListingDiagnostics, ADataFileErrorIsListedInTheSegmentThatMetIt) {
  TempFolder dir("listing_datafile");
  const fs::path deck = dir / "seg3.dat";
  spit(deck, " NO C.D.F.\n $START NTYPE=3,$END\n $SYN NCOMP=1,PRENAM(1)=1.,$END\n $START NTYPE=5,$END\n");
  fs::create_directories(dir / "t");
  const DeckRun r = run_deck(deck.string(), dir / "t", dir.path());
  EXPECT_EQ(r.status, 2) << r.output;
  const std::string error = (dir / "t" / "TAPE10").string() + ": error: TAPE10 not found in ";
  const auto echo_end = r.listing.find("\n\n");
  ASSERT_NE(echo_end, std::string::npos) << r.listing;
  EXPECT_EQ(r.listing.substr(echo_end, error.size() + 4), "\n\n\n " + error) << r.listing;
  EXPECT_TRUE(ends_with(r.listing, "\n")) << r.listing;
}

}  // namespace
}  // namespace dynalist::testing
