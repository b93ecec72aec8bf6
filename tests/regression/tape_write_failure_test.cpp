// A tape that cannot be written stops the whole run with a data-file error naming it, even though
// the tapes are committed in the background (datafile::write_behind), and leaves on disk only
// the tapes written before it.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_support.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

// A non-empty folder where a tape should go: its rename fails.
void block(const fs::path& tape) { fs::create_directories(tape / "occupied"); }

TEST(TapeWriteFailure, FirstComponentTapeStopsTheRun) {
  TempFolder dir("tape_failure_cdf");
  const fs::path tapes = dir / "tapes";
  block(tapes / "TAPE11");
  const DeckRun r = run_deck("decks/sample1.dat", tapes, dir.path());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((tapes / "TAPE11").string() + ": error: cannot write (rename"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.json.at("status"), 2);
  // The next write (TAPE10) met the failure and was never made; nor was the M.D.F.
  EXPECT_FALSE(fs::exists(tapes / "TAPE10"));
  EXPECT_FALSE(fs::exists(tapes / "TAPE12"));
  EXPECT_FALSE(fs::exists(tapes / "TAPE11.tmp"));
}

TEST(TapeWriteFailure, ModalTapeFailsAfterTheComponentTapesLanded) {
  TempFolder dir("tape_failure_mdf");
  const fs::path tapes = dir / "tapes";
  block(tapes / "TAPE12");
  const DeckRun r = run_deck("decks/sample1.dat", tapes, dir.path());
  EXPECT_EQ(r.status, 2) << r.output;
  const std::string message = (tapes / "TAPE12").string() + ": error: cannot write (rename";
  const auto first = r.output.find(message);
  EXPECT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(message, first + 1), std::string::npos) << "reported twice:\n" << r.output;
  EXPECT_TRUE(fs::is_regular_file(tapes / "TAPE10"));
  EXPECT_TRUE(fs::is_regular_file(tapes / "TAPE11"));
  EXPECT_TRUE(fs::is_directory(tapes / "TAPE12" / "occupied"));
}

}  // namespace
}  // namespace dynalist::testing
