// Golden ("blessed") listings of the five sample decks, compared number by number to their
// printed precision by the comparison `dynalist compare` runs (tests/support/golden.hpp). After a reviewed change of the listing,
// re-bless with scripts/bless.sh and commit the new files with the change.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_support.hpp"

namespace fs = std::filesystem;

namespace dynalist::testing {
namespace {

void expect_golden(const std::string& stem, const std::string& listing) {
  fs::path golden = fs::path(DYNALIST_SOURCE_DIR) / "tests" / "regression" / "golden" / (stem + ".lst");
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run scripts/bless.sh";
  auto mismatches = compare_listings(read_file(golden.string()), listing);
  for (const auto& m : mismatches)
    ADD_FAILURE() << stem << ".lst line " << m.line << " (new listing line " << m.new_line << "): " << m.reason;
}

TEST(Golden, SampleProblemsOneToThreeInOneTapesFolder) {
  TempFolder tapes("golden123");
  for (const char* stem : {"sample1", "sample2", "sample3"}) {
    DeckRun r = run_deck(std::string("decks/") + stem + ".dat", tapes.path(), tapes.path());
    ASSERT_EQ(r.status, 0) << r.output;
    expect_golden(stem, r.listing);
  }
}

TEST(Golden, SampleProblemsFourAndFive) {
  for (const char* stem : {"sample4", "sample5"}) {
    TempFolder tapes(std::string("golden_") + stem);
    DeckRun r = run_deck(std::string("decks/") + stem + ".dat", tapes.path(), tapes.path());
    ASSERT_EQ(r.status, 0) << r.output;
    expect_golden(stem, r.listing);
  }
}

TEST(Golden, ComparisonCatchesAChangedDigit) {
  // The comparison itself must be able to fail.
  EXPECT_TRUE(compare_listings(" X = 1.021E+00\n", " X = 1.021E+00\n").empty());
  EXPECT_TRUE(compare_listings(" X = 1.021E+00\n", " X = 1.022E+00\n").empty());  // within 2 units
  EXPECT_FALSE(compare_listings(" X = 1.021E+00\n", " X = 1.031E+00\n").empty());
  EXPECT_FALSE(compare_listings(" TAPE 10\n", " TAPE 11\n").empty());
  EXPECT_FALSE(compare_listings(" A\n", " A\n B\n").empty());
  EXPECT_FALSE(compare_listings(" A\n ROW 1 .0\n ROW 2 .0\n", " A\n ROW 1 .0\n").empty());
  EXPECT_FALSE(compare_listings(" DYNALIST II  -  PROGRAM CARD INPUT\n    1 TITLE\n\n A\n",
                                " DYNALIST II  -  PROGRAM CARD INPUT\n    1 TITLF\n\n A\n").empty());
}

}  // namespace
}  // namespace dynalist::testing
