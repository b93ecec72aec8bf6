// Walks tests/bad/**/NAME.dat: each bad deck must make the executable exit with the status of
// its error kind and print exactly the message in NAME.expected (one line, e.g.
// "tests/bad/deck/unknown_group.dat:2:2: error: unknown namelist group 'FOO'").
// The deck path in the message is the one given on the command line, relative to the source folder.
// Each bad deck is also run with --check (which needs no tape): a deck a run refuses as an input
// error is refused by --check with the same message, unless NAME.expected says otherwise.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dynalist/cli/run.hpp"
#include "support/golden.hpp"
#include "support/temp_folder.hpp"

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

// NAME.expected: line 1 the message; then optional lines
//   "status: N"        the run's exit status (default 1, an input error);
//   "options: ..."     options the deck is run with (and checked with), e.g. --strict-limits;
//   "check: MESSAGE"   what --check says instead (it knows more than a run at that point: the
//                      order of the segments before any tape is read).
// Without a check line, --check refuses an input-error deck with the run's message and passes
// any other (data-file and numerical errors are the run's).
struct Expectation {
  std::string message;
  int status = 1;
  std::string options;
  std::optional<std::string> check;  // --check's message
};

Expectation read_expectation(const fs::path& file) {
  Expectation e;
  const std::vector<std::string> lines = dynalist::testing::text_lines(read_file(file.string()));
  if (!lines.empty()) e.message = trim(lines.front());
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string line = trim(lines[i]);
    if (line.rfind("status:", 0) == 0) e.status = std::stoi(line.substr(7));
    if (line.rfind("options:", 0) == 0) e.options = trim(line.substr(8));
    if (line.rfind("check:", 0) == 0) e.check = line.substr(line.find_first_not_of(' ', 6));
  }
  return e;
}

// Runs the executable from the source folder on a fresh, empty tapes folder; output holds standard
// output and standard error.
int run_bad_deck(const fs::path& deck, const std::string& options, std::string& output) {
  const std::string rel = fs::relative(deck, DYNALIST_SOURCE_DIR).string();
  const fs::path tapes = fs::temp_directory_path() / ("dynalist_bad_" + deck.parent_path().filename().string() + "_" +
                                                      deck.stem().string() + "_" + std::to_string(::getpid()));
  fs::remove_all(tapes);
  fs::create_directories(tapes);
  const int status = run_command("cd " + std::string(DYNALIST_SOURCE_DIR) + " && (" + DYNALIST_BINARY + " --tapes " +
                                     tapes.string() + " " + options + " " + rel + ")",
                                 output);
  fs::remove_all(tapes);
  return status;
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
    std::string output;
    int status = run_bad_deck(deck, "-o /dev/null --no-plots " + expected.options, output);
    EXPECT_NE(output.find(expected.message), std::string::npos)
        << rel << "\n  expected message: " << expected.message << "\n  got:\n" << output;
    EXPECT_EQ(status, expected.status) << rel << ": " << output;
  }
}

// --check in this process (cli::run, as main calls it), from the source folder so that messages
// name the deck as the command line gives it: standard error's text and the exit status.
int check_in_process(const std::string& rel, const fs::path& tapes, const std::string& options, std::string& err_text) {
  std::vector<std::string> args = {"dynalist", "--check", "--tapes", tapes.string()};
  std::istringstream words(options);
  for (std::string w; words >> w;) args.push_back(w);
  args.push_back(rel);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  const fs::path before = fs::current_path();
  fs::current_path(DYNALIST_SOURCE_DIR);
  const int status = dynalist::cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  fs::current_path(before);
  err_text = err.str();
  return status;
}

// A deck that passes --check fails a run only for numerical or data-file reasons: every bad deck
// a run refuses as input (exit status 1) is refused by --check too, with the run's message or its
// .expected's check line. In process (no executable started per deck): --check only reads.
TEST(BadDecks, CheckRefusesWhatARunRefusesAsInput) {
  const auto decks = bad_decks();
  ASSERT_FALSE(decks.empty());
  const dynalist::testing::TempFolder tapes("dynalist_bad_check");  // empty: --check writes nothing
  int refused = 0;
  for (const auto& deck : decks) {
    fs::path expected_file = deck;
    expected_file.replace_extension(".expected");
    if (!fs::exists(expected_file)) continue;  // the walk above reports it
    const Expectation expected = read_expectation(expected_file);
    const std::string rel = fs::relative(deck, DYNALIST_SOURCE_DIR).string();
    std::string output;
    const int status = check_in_process(rel, tapes.path(), expected.options, output);
    const std::string message = expected.check ? *expected.check : expected.status == 1 ? expected.message : "";
    if (expected.status == 1 && message.empty()) ADD_FAILURE() << rel << ": a check line cannot let --check pass it";
    if (message.empty()) {
      EXPECT_EQ(status, 0) << rel << ": --check should pass (the run's error is not an input error the deck shows):\n"
                           << output;
      continue;
    }
    ++refused;
    EXPECT_EQ(status, 1) << rel << " passes --check but a run refuses it: " << message << "\n" << output;
    EXPECT_NE(output.find(message), std::string::npos) << rel << "\n  expected from --check: " << message << "\n  got:\n"
                                                       << output;
  }
  EXPECT_GT(refused, 100);
}

}  // namespace
