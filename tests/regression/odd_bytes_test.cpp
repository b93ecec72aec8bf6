// Decks that are not UTF-8 (a Latin-1 title, stray high bytes in a comment card): the listing
// prints the deck's bytes as they are, the JSON and the plots show each invalid sequence as
// U+FFFD, and the run succeeds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_support.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

const std::string kReplacement = "\xEF\xBF\xBD";

// Sample Problem 1 (two Segment 1 cases, Segment 3, a Segment 4 case with IPLOT=1) with a
// Latin-1 title.
fs::path latin1_sample1(const fs::path& folder) {
  std::string deck = read_file(std::string(DYNALIST_SOURCE_DIR) + "/decks/sample1.dat");
  deck.replace(0, deck.find('\n'), " CAF\xC9 TITLE \xFF\xFE");
  const fs::path path = folder / "latin1.dat";
  std::ofstream(path, std::ios::binary) << deck;
  return path;
}

TEST(OddBytes, ALatinOneTitleIsPrintedAsIsAndDrawnAndWrittenAsReplacementCharacters) {
  TempFolder tmp("odd_bytes");
  const fs::path deck = latin1_sample1(tmp.path());
  fs::create_directories(tmp / "tapes");
  DeckRun r = run_deck(deck.string(), tmp / "tapes", tmp.path(), "--quiet --plots " + (tmp / "plots.pdf").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.listing.find("CAF\xC9 TITLE \xFF\xFE"), std::string::npos);
  EXPECT_EQ(r.listing.find(kReplacement), std::string::npos);
  EXPECT_EQ(r.json.at("title").get<std::string>(), "CAF" + kReplacement + " TITLE " + kReplacement + kReplacement);
  const std::string pdf = read_file((tmp / "plots.pdf").string());
  ASSERT_GT(pdf.size(), 1000u);
  EXPECT_EQ(pdf.substr(pdf.size() - 6), "%%EOF\n");

  fs::create_directories(tmp / "png");
  r = run_deck(deck.string(), tmp / "tapes", tmp.path(), "--quiet --plots " + (tmp / "png").string() + "/");
  ASSERT_EQ(r.status, 0) << r.output;
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(tmp / "png")) pngs += e.path().extension() == ".png" && fs::file_size(e.path()) > 0;
  EXPECT_GT(pngs, 0);
}

}  // namespace
}  // namespace dynalist::testing
