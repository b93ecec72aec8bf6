// A tape that cannot be written stops the whole run with a data-file error naming it, even though
// the tapes are committed in the background (datafile::write_behind), and leaves on disk only
// the tapes written before it.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_support.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

// Sample Problem 1 with a non-empty folder where `tape` should go, so that tape's write fails.
DeckRun run_blocking(const TempFolder& dir, const std::string& tape) {
  fs::create_directories(dir / "tapes" / tape / "occupied");
  return run_deck("decks/sample1.dat", dir / "tapes", dir.path());
}

TEST(TapeWriteFailure, FirstComponentTapeStopsTheRun) {
  TempFolder dir("tape_failure_cdf");
  const fs::path tapes = dir / "tapes";
  const DeckRun r = run_blocking(dir, "TAPE11");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((tapes / "TAPE11").string() + ": error: cannot write: Is a directory"), std::string::npos)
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
  const DeckRun r = run_blocking(dir, "TAPE12");
  EXPECT_EQ(r.status, 2) << r.output;
  const std::string message = (tapes / "TAPE12").string() + ": error: cannot write: Is a directory";
  const auto first = r.output.find(message);
  EXPECT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(message, first + 1), std::string::npos) << "reported twice:\n" << r.output;
  EXPECT_TRUE(fs::is_regular_file(tapes / "TAPE10"));
  EXPECT_TRUE(fs::is_regular_file(tapes / "TAPE11"));
  EXPECT_TRUE(fs::is_directory(tapes / "TAPE12" / "occupied"));
}

}  // namespace
}  // namespace dynalist::testing
