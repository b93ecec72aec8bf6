// `dynalist compare` through the real executable: the report line, the summary, --json and the
// exit statuses (0 equal, 1 different, 2 unreadable file or usage error).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "dynalist/cli/compare_command.hpp"
#include "support/golden.hpp"
#include "support/temp_folder.hpp"

namespace dynalist::cli {
namespace {

using testing::TempFolder;

std::string write(const TempFolder& dir, const std::string& name, const std::string& text) {
  const auto path = (dir.path() / name).string();
  std::ofstream(path) << text;
  return path;
}

int run_compare(const std::string& args, std::string& output) {
  return testing::run_command(std::string(DYNALIST_BINARY) + " compare " + args, output);
}

TEST(CompareCommand, ReportsEachDifferenceWithBothLinesAndASummary) {
  TempFolder dir("compare_cli");
  const auto old_path = write(dir, "old.lst", " *** SYSTEM EIGENVALUES ***\n\n MODE MAGNITUDE RATIO\n    1  4.443E+00  .184\n    2  6.898D+00  2.43-01\n");
  const auto new_path = write(dir, "new.lst",
                              "\n *** SYSTEM EIGENVALUES ***\n\n MODE MAGNITUDE RATIO\n    1  4.4430E+00  0.184\n    2  6.8982E+00  0.253\n");
  std::string out;
  EXPECT_EQ(run_compare("'" + old_path + "' '" + new_path + "'", out), 1);
  EXPECT_NE(out.find(old_path + ":5: " + new_path + ":6: SYSTEM EIGENVALUES, row 2/column 2 (RATIO): 2.43-01 vs 0.253\n"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("4 numbers compared: 3 equal, 1 different;"), std::string::npos) << out;

  EXPECT_EQ(run_compare("--json '" + old_path + "' '" + new_path + "'", out), 1);
  const auto j = nlohmann::json::parse(out);
  EXPECT_FALSE(j["equal"].get<bool>());
  ASSERT_EQ(j["findings"].size(), 1u);
  EXPECT_EQ(j["findings"][0]["kind"], "number");
  EXPECT_EQ(j["findings"][0]["old_line"], 5);
  EXPECT_EQ(j["findings"][0]["new_line"], 6);
  EXPECT_EQ(j["summary"]["compared"], 4);

  EXPECT_EQ(run_compare("--rtol 0.05 '" + old_path + "' '" + new_path + "'", out), 0) << out;
  EXPECT_EQ(run_compare("--digits 1 '" + old_path + "' '" + new_path + "'", out), 0) << out;
}

// A Latin-1 file name (or any invalid UTF-8 in what the JSON holds) is shown as U+FFFD, never an
// abort of the JSON writer.
TEST(CompareCommand, JsonOfALatinOneFileNameIsValid) {
  TempFolder dir("compare_cli_latin1");
  const auto listing = write(dir, "caf\xC9.lst", " X = 1.0\n");
  std::string out;
  EXPECT_EQ(run_compare("--json '" + listing + "' '" + listing + "'", out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["old"].get<std::string>(), (dir.path() / "caf\xEF\xBF\xBD.lst").string());
}

TEST(CompareCommand, UnreadableFileAndUsageErrorsExitTwo) {
  TempFolder dir("compare_cli_errors");
  const auto listing = write(dir, "a.lst", " X = 1.0\n");
  std::string out;
  EXPECT_EQ(run_compare("'" + listing + "' '" + listing + "'", out), 0) << out;
  EXPECT_EQ(run_compare("'" + listing + "' '" + (dir.path() / "missing.lst").string() + "'", out), 2);
  EXPECT_NE(out.find("missing.lst: error: cannot read the listing"), std::string::npos) << out;
  EXPECT_EQ(run_compare("'" + listing + "'", out), 2);
  EXPECT_NE(out.find("dynalist compare: error: expected two listings, OLD and NEW (found 1)"), std::string::npos) << out;
  EXPECT_EQ(run_compare("--digits 0 a b", out), 2);
  EXPECT_EQ(run_compare("--digits 3 --rtol 1e-3 a b", out), 2);
  // A report that cannot be written is trouble (2), not "different" (1).
  const auto other = write(dir, "b.lst", " X = 2.0\n");
  EXPECT_EQ(run_compare("'" + listing + "' '" + other + "'", out), 1) << out;
  if (std::filesystem::exists("/dev/full")) {
    // In a subshell: run_command adds its own 2>&1 after the command.
    EXPECT_EQ(testing::run_command("(" + std::string(DYNALIST_BINARY) + " compare '" + listing + "' '" + other +
                                       "' 2>&1 >/dev/full)",
                                   out),
              2)
        << out;
    EXPECT_NE(out.find("standard output: error: cannot write (write standard output): No space left on device"),
              std::string::npos)
        << out;
  }
  // A folder is not an empty listing (equal to any other empty one).
  EXPECT_EQ(run_compare("'" + dir.str() + "' '" + dir.str() + "'", out), 2) << out;
  EXPECT_NE(out.find(dir.str() + ": error: cannot read the listing: Is a directory"), std::string::npos) << out;
}

TEST(CompareCommand, AListingLongerThanTheGuardIsRefused) {
  TempFolder dir("compare_cli_guard");
  const auto listing = write(dir, "a.lst", " X = 1.0\n");
  std::string text;
  EXPECT_EQ(read_listing_text(listing, text, 8), "longer than 8 bytes (is it a listing?)");
  EXPECT_TRUE(text.empty());
  EXPECT_EQ(read_listing_text("/dev/zero", text, 100000), "longer than 100000 bytes (is it a listing?)");
  EXPECT_EQ(read_listing_text(listing, text), "");
  EXPECT_EQ(text, " X = 1.0\n");
}

TEST(CompareCommand, ParsesItsOptions) {
  const auto p = parse_compare_options({"--digits=4", "--complete", "--ulps", "2", "old", "new"});
  EXPECT_TRUE(p.error.empty()) << p.error;
  EXPECT_EQ(p.options.digits, 4);
  EXPECT_TRUE(p.options.complete);
  EXPECT_EQ(p.options.ulps, 2.0);
  EXPECT_EQ(p.old_path, "old");
  EXPECT_EQ(p.new_path, "new");
  EXPECT_EQ(parse_compare_options({"--frobnicate", "a", "b"}).error, "unknown compare option '--frobnicate'");
}

}  // namespace
}  // namespace dynalist::cli
