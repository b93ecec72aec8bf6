// Walks tests/bad/**/NAME.dat: each bad deck must make the executable exit with the status of
// its error kind and print exactly the message in NAME.expected (one line, e.g.
// "tests/bad/deck/unknown_group.dat:2:2: error: unknown namelist group 'FOO'").
// The deck path in the message is the one given on the command line, relative to the source folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/golden.hpp"

namespace fs = std::filesystem;
using dynalist::testing::read_file;
using dynalist::testing::run_command;

namespace {

std::vector<fs::path> bad_decks() {
  std::vector<fs::path> out;
  fs::path root = fs::path(DYNALIST_SOURCE_DIR) / "tests" / "bad";
  if (!fs::exists(root)) return out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().extension() == ".dat") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// NAME.expected: line 1 the message; an optional line "status: N" (default 1, an input error).
struct Expectation {
  std::string message;
  int status = 1;
};

Expectation read_expectation(const fs::path& file) {
  Expectation e;
  std::string text = read_file(file.string());
  auto nl = text.find('\n');
  e.message = trim(text.substr(0, nl));
  if (nl != std::string::npos) {
    std::string rest = trim(text.substr(nl + 1));
    if (rest.rfind("status:", 0) == 0) e.status = std::stoi(rest.substr(7));
  }
  return e;
}

TEST(BadDecks, EveryBadDeckGivesItsExactMessageAndStatus) {
  auto decks = bad_decks();
  ASSERT_FALSE(decks.empty()) << "no bad decks found under tests/bad";
  for (const auto& deck : decks) {
    fs::path expected_file = deck;
    expected_file.replace_extension(".expected");
    ASSERT_TRUE(fs::exists(expected_file)) << deck << " has no .expected file";
    Expectation expected = read_expectation(expected_file);
    std::string rel = fs::relative(deck, DYNALIST_SOURCE_DIR).string();
    fs::path tapes = fs::temp_directory_path() / ("dynalist_bad_" + deck.stem().string());
    fs::remove_all(tapes);
    fs::create_directories(tapes);
    std::string output;
    int status = run_command("cd " + std::string(DYNALIST_SOURCE_DIR) + " && " + DYNALIST_BINARY + " --tapes " +
                                 tapes.string() + " -o /dev/null --no-plots " + rel,
                             output);
    fs::remove_all(tapes);
    EXPECT_NE(output.find(expected.message), std::string::npos)
        << rel << "\n  expected message: " << expected.message << "\n  got:\n" << output;
    EXPECT_EQ(status, expected.status) << rel << ": " << output;
  }
}

}  // namespace
