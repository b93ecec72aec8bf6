// Progress of whole runs on standard error (not a terminal here, so plain lines): shown once the
// silent start (DYNALIST_PROGRESS_DELAY seconds, set to 0 to see it on a short run) is over, none
// with --quiet, and the listing, the JSON and the sweep summary are the same bytes either way.
#include <gtest/gtest.h>

#include <string>

#include "support/golden.hpp"
#include "support/temp_folder.hpp"

namespace dynalist::cli {
namespace {

using dynalist::testing::read_file;
using dynalist::testing::run_command;
using dynalist::testing::TempFolder;

const std::string kSample1 = std::string(DYNALIST_SOURCE_DIR) + "/decks/sample1.dat";

// One run of the program in its own tapes folder; standard error kept apart in err.txt.
struct RunResult {
  int status = 0;
  std::string err, listing, json;
};
RunResult run_sample1(const TempFolder& dir, const std::string& name, const std::string& env, const std::string& flags) {
  const std::string tapes = (dir / name).string();
  std::string output;
  RunResult r;
  r.status = run_command("mkdir -p '" + tapes + "' && (" + env + " " + DYNALIST_BINARY + " " + flags + " --no-plots --tapes '" +
                             tapes + "' -o '" + tapes + "/out.lst' --json '" + tapes + "/out.json' '" + kSample1 +
                             "' 2>'" + tapes + "/err.txt')",
                         output);
  r.err = read_file(tapes + "/err.txt");
  r.listing = read_file(tapes + "/out.lst");
  r.json = read_file(tapes + "/out.json");
  return r;
}

TEST(ProgressRun, PlainLinesOnStandardErrorOnlyAndNoneWhenQuiet) {
  const TempFolder dir("dynalist_progress_run");
  const RunResult shown = run_sample1(dir, "shown", "DYNALIST_PROGRESS_DELAY=0", "");
  const RunResult quiet = run_sample1(dir, "quiet", "DYNALIST_PROGRESS_DELAY=0", "--quiet");
  const RunResult silent = run_sample1(dir, "silent", "DYNALIST_PROGRESS_DELAY=100", "");
  ASSERT_EQ(shown.status, 0) << shown.err;
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  ASSERT_EQ(silent.status, 0) << silent.err;
  // Sample Problem 1: Segment 1 first, at once; then (within the 5 s between plain lines) the
  // last of each piece of work: its 151 frequencies and 25 harmonics in case 4.
  EXPECT_EQ(shown.err,
            "dynalist: Segment 1, case 1\n"
            "dynalist: Segment 4, case 4: frequency 151 of 151\n"
            "dynalist: Segment 4, case 4: harmonic 25 of 25\n");
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(silent.err, "");  // a run shorter than the silent start draws nothing
  ASSERT_FALSE(shown.listing.empty());
  EXPECT_EQ(shown.listing, quiet.listing);
  EXPECT_EQ(shown.json, quiet.json);
  EXPECT_EQ(shown.listing, silent.listing);
  EXPECT_EQ(shown.json, silent.json);
}

TEST(ProgressRun, SweepShowsSpeedsBisectionAndSensitivitiesUnlessQuiet) {
  const TempFolder dir("dynalist_progress_sweep");
  auto sweep = [&](const std::string& name, const std::string& flags, std::string& err, std::string& json) {
    std::string output;
    const std::string base = (dir / name).string();
    const int status = run_command("(DYNALIST_PROGRESS_DELAY=0 " + std::string(DYNALIST_BINARY) + " sweep --steps 8 " + flags +
                                       " --json '" + base + ".json' '" + kSample1 + "' 2>'" + base + ".err')",
                                   output);
    err = read_file(base + ".err");
    json = read_file(base + ".json");
    return std::make_pair(status, output);
  };
  std::string err, json, quiet_err, quiet_json;
  const auto shown = sweep("shown", "", err, json);
  const auto quiet = sweep("quiet", "--quiet", quiet_err, quiet_json);
  ASSERT_EQ(shown.first, 0) << err;
  ASSERT_EQ(quiet.first, 0) << quiet_err;
  EXPECT_NE(err.find("dynalist: sweep speed 1 of 9\n"), std::string::npos) << err;
  EXPECT_NE(err.find("dynalist: sweep speed 9 of 9\n"), std::string::npos) << err;
  EXPECT_NE(err.find("dynalist: bisection "), std::string::npos) << err;
  EXPECT_NE(err.find("dynalist: sensitivity 13 of 13\n"), std::string::npos) << err;
  EXPECT_EQ(quiet_err, "");
  EXPECT_NE(shown.second.find("CRITICAL SPEED"), std::string::npos) << shown.second;
  EXPECT_EQ(shown.second, quiet.second);  // the summary on standard output
  EXPECT_EQ(json, quiet_json);
}

}  // namespace
}  // namespace dynalist::cli
