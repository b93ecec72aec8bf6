// docs/errors.md is the catalogue of every diagnostic. These tests keep it honest:
// (a) every bad deck it names exists, (b) every message a bad deck expects appears in it (as one of
// its patterns, `*` standing for the variable parts), (c) there are at least as many catalogued
// input diagnostics as `throw InputError(` sites in src/, so a new diagnostic without an entry fails,
// (d) per entry: every input diagnostic has a bad deck whose expected message is one of its
// messages, or says why no deck can reach it and names the unit test that shows it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/golden.hpp"

namespace fs = std::filesystem;
using dynalist::testing::read_file;

namespace {

const fs::path source_dir{DYNALIST_SOURCE_DIR};

struct Entry {
  char kind = '?';      // I, D, N, W
  std::string id;       // "I-012"
  std::string pattern;  // the message with `*` for its variable parts
  std::vector<std::string> bad_decks;  // "- bad deck: `tests/bad/x/y.dat`" lines
  std::vector<std::string> no_deck;    // "- bad deck: none: why; tested in `file` (`Suite.Name`)" lines
};

struct Catalogue {
  std::vector<Entry> entries;
  std::vector<std::string> bad_decks;  // paths relative to the source folder
  // Source files named by input entries ("- raised in: `src/x.cpp:12`, ...") and relaying sites
  // ("- relays: `src/x.cpp:5`"), once per site: the file part only, as lines drift.
  std::map<std::string, std::size_t> input_sites;
};

void add_sites(const std::string& line, std::map<std::string, std::size_t>& sites) {
  for (std::size_t open = line.find("`src/"); open != std::string::npos; open = line.find("`src/", open + 1)) {
    const auto close = line.find('`', open + 1);
    const auto colon = line.rfind(':', close);
    if (close == std::string::npos || colon == std::string::npos || colon < open) break;
    ++sites[line.substr(open + 1, colon - open - 1)];
  }
}

// "#### I-012 `pattern`" and "- bad deck: `tests/bad/x/y.dat`".
Catalogue read_catalogue() {
  Catalogue c;
  std::istringstream in(read_file((source_dir / "docs" / "errors.md").string()));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#### ", 0) == 0 && line.size() > 7 && line[6] == '-') {
      const auto open = line.find('`'), close = line.rfind('`');
      if (open != std::string::npos && close > open)
        c.entries.push_back({line[5], line.substr(5, 5), line.substr(open + 1, close - open - 1), {}, {}});
    } else if ((line.rfind("- raised in: ", 0) == 0 && !c.entries.empty() && c.entries.back().kind == 'I') ||
               line.rfind("- relays: ", 0) == 0) {
      add_sites(line, c.input_sites);
    } else if (line.rfind("- bad deck: `", 0) == 0) {
      const auto open = line.find('`'), close = line.rfind('`');
      if (close > open) {
        c.bad_decks.push_back(line.substr(open + 1, close - open - 1));
        if (!c.entries.empty()) c.entries.back().bad_decks.push_back(c.bad_decks.back());
      }
    } else if (line.rfind("- bad deck: ", 0) == 0 && !c.entries.empty()) {
      c.entries.back().no_deck.push_back(line.substr(12));
    }
  }
  return c;
}

// Glob match with `*` only (any run of characters, possibly empty). With `prefix`, text need only
// be the beginning of a match (a warning's .expected may stop before a value that varies).
bool matches(const std::string& pattern, const std::string& text, bool prefix = false) {
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  if (prefix) return true;
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::vector<fs::path> files_under(const fs::path& root, const std::vector<std::string>& extensions) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() &&
        std::find(extensions.begin(), extensions.end(), e.path().extension().string()) != extensions.end())
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t count_occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + what.size())) ++n;
  return n;
}

// The bare message of a .expected line: what follows "error: " or "warning: " (after deck:card:col:,
// TAPE10:, component 1.00:).
std::string bare_message(const std::string& expected_line, bool& warning) {
  for (const std::string tag : {": error: ", ": warning: "}) {
    const auto at = expected_line.find(tag);
    if (at != std::string::npos) {
      warning = tag == ": warning: ";
      return expected_line.substr(at + tag.size());
    }
  }
  warning = false;
  return expected_line;
}

std::string first_line(const std::string& text) {
  std::string s = text.substr(0, text.find('\n'));
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

TEST(ErrorCatalogue, MatcherTreatsStarAsAnyText) {
  EXPECT_TRUE(matches("NNOD must be at least 1 (found *)", "NNOD must be at least 1 (found 0)"));
  EXPECT_TRUE(matches("* is not defined", "node 7 is not defined"));
  EXPECT_TRUE(matches("a*b*c", "abc"));
  EXPECT_FALSE(matches("NNOD must be at least 1 (found *)", "NNOD must be at least 2 (found 0)"));
  EXPECT_FALSE(matches("exact", "exact but longer"));
  EXPECT_FALSE(matches("ill-conditioned (estimate *): nearly dependent", "ill-conditioned (estimate"));
  EXPECT_TRUE(matches("ill-conditioned (estimate *): nearly dependent", "ill-conditioned (estimate", true));
  EXPECT_FALSE(matches("ill-conditioned (estimate *)", "well-conditioned", true));
}

TEST(ErrorCatalogue, EveryNamedBadDeckExists) {
  const Catalogue c = read_catalogue();
  ASSERT_FALSE(c.bad_decks.empty()) << "docs/errors.md names no bad decks";
  for (const auto& deck : c.bad_decks) {
    EXPECT_TRUE(fs::is_regular_file(source_dir / deck)) << "docs/errors.md names " << deck << ", which does not exist";
    fs::path expected = source_dir / deck;
    expected.replace_extension(".expected");
    EXPECT_TRUE(fs::is_regular_file(expected)) << deck << " has no .expected file";
  }
}

TEST(ErrorCatalogue, EveryExpectedMessageIsCatalogued) {
  const Catalogue c = read_catalogue();
  const auto expected_files = files_under(source_dir / "tests" / "bad", {".expected"});
  ASSERT_FALSE(expected_files.empty());
  for (const auto& file : expected_files) {
    bool warning = false;
    const std::string message = bare_message(first_line(read_file(file.string())), warning);
    const bool found = std::any_of(c.entries.begin(), c.entries.end(), [&](const Entry& e) {
      return (e.kind == 'W') == warning && matches(e.pattern, message, warning);
    });
    EXPECT_TRUE(found) << fs::relative(file, source_dir).string() << ": message '" << message
                       << "' has no entry in docs/errors.md";
  }
}

TEST(ErrorCatalogue, EveryInputErrorSiteHasAnEntry) {
  const Catalogue c = read_catalogue();
  std::size_t sites = 0;
  for (const auto& f : files_under(source_dir / "src", {".cpp", ".hpp"}))
    sites += count_occurrences(read_file(f.string()), "throw InputError(");
  const auto input_entries =
      static_cast<std::size_t>(std::count_if(c.entries.begin(), c.entries.end(), [](const Entry& e) { return e.kind == 'I'; }));
  ASSERT_GT(sites, 0U);
  EXPECT_GE(input_entries, sites) << "src/ has " << sites << " `throw InputError(` sites but docs/errors.md catalogues only "
                                  << input_entries << " input diagnostics: add an entry (and a bad deck) for the new one";
}

// Per file, so a new `throw InputError(` in a file is caught even when other files' entries
// outnumber their sites (one relaying site stands for many messages).
TEST(ErrorCatalogue, EveryInputErrorSiteOfEachFileIsNamed) {
  const Catalogue c = read_catalogue();
  ASSERT_FALSE(c.input_sites.empty());
  for (const auto& f : files_under(source_dir / "src", {".cpp", ".hpp"})) {
    const std::size_t sites = count_occurrences(read_file(f.string()), "throw InputError(");
    if (sites == 0) continue;
    const std::string rel = fs::relative(f, source_dir).string();
    const auto it = c.input_sites.find(rel);
    const std::size_t named = it == c.input_sites.end() ? 0 : it->second;
    EXPECT_GE(named, sites) << rel << " has " << sites << " `throw InputError(` sites but docs/errors.md names only "
                            << named << " input sites in it: catalogue the new diagnostic (with a bad deck)";
  }
}

TEST(ErrorCatalogue, EveryEntryHasAKindAndAPattern) {
  const Catalogue c = read_catalogue();
  ASSERT_FALSE(c.entries.empty());
  for (const auto& e : c.entries) {
    EXPECT_NE(std::string("IDNW").find(e.kind), std::string::npos) << e.pattern;
    EXPECT_FALSE(e.pattern.empty());
    EXPECT_NE(e.pattern, "*") << "a pattern that matches everything proves nothing";
  }
}

// The longest run of pattern text between `*`s: what a test showing the message must contain.
std::string longest_literal(const std::string& pattern) {
  std::string best, run;
  for (char ch : pattern + "*") {
    if (ch == '*') {
      if (run.size() > best.size()) best = run;
      run.clear();
    } else {
      run += ch;
    }
  }
  return best;
}

// "`tests/unit/x_test.cpp` (`Suite.Name`)" -> file and TEST(Suite, Name); empty when absent.
bool named_test(const std::string& text, std::string& file, std::string& test) {
  const auto at = text.find("tested in `");
  if (at == std::string::npos) return false;
  const auto open = at + 10, close = text.find('`', open + 1);
  const auto name_open = text.find("(`", close), name_close = text.find("`)", name_open);
  if (close == std::string::npos || name_open == std::string::npos || name_close == std::string::npos) return false;
  file = text.substr(open + 1, close - open - 1);
  const std::string dotted = text.substr(name_open + 2, name_close - name_open - 2);
  const auto dot = dotted.find('.');
  if (dot == std::string::npos) return false;
  test = "TEST(" + dotted.substr(0, dot) + ", " + dotted.substr(dot + 1) + ")";
  return true;
}

TEST(ErrorCatalogue, LongestLiteralAndNamedTestAreRead) {
  EXPECT_EQ(longest_literal("* is beyond NCON+NFREE = *"), " is beyond NCON+NFREE = ");
  EXPECT_EQ(longest_literal("exact"), "exact");
  std::string file, test;
  ASSERT_TRUE(named_test("none: why; tested in `tests/unit/a_test.cpp` (`Suite.Name`)", file, test));
  EXPECT_EQ(file, "tests/unit/a_test.cpp");
  EXPECT_EQ(test, "TEST(Suite, Name)");
  EXPECT_FALSE(named_test("none yet", file, test));
}

// Each input diagnostic is shown: by a bad deck whose .expected message it is, or, when no deck
// can reach it, by a unit test that exists and holds the message text.
TEST(ErrorCatalogue, EveryInputEntryHasABadDeckOrANamedUnitTest) {
  const Catalogue c = read_catalogue();
  std::size_t input = 0;
  for (const auto& e : c.entries) {
    if (e.kind != 'I') continue;
    ++input;
    SCOPED_TRACE(e.id + " `" + e.pattern + "`");
    for (const auto& deck : e.bad_decks) {
      fs::path expected = source_dir / deck;
      expected.replace_extension(".expected");
      if (!fs::is_regular_file(expected)) continue;  // EveryNamedBadDeckExists reports it
      bool warning = false;
      const std::string message = bare_message(first_line(read_file(expected.string())), warning);
      EXPECT_TRUE(matches(e.pattern, message)) << deck << " expects '" << message << "', not this entry's message";
    }
    if (!e.bad_decks.empty()) continue;
    ASSERT_FALSE(e.no_deck.empty()) << "no bad deck and no reason why none can reach it";
    for (const auto& why : e.no_deck) {
      EXPECT_EQ(why.rfind("none: ", 0), 0U) << "'" << why << "': give a bad deck or 'none: <why>; tested in ...'";
      std::string file, test;
      if (!named_test(why, file, test)) {
        ADD_FAILURE() << "'" << why << "' names no unit test (`tests/unit/...` (`Suite.Name`))";
        continue;
      }
      ASSERT_TRUE(fs::is_regular_file(source_dir / file)) << file << " does not exist";
      const std::string text = read_file((source_dir / file).string());
      EXPECT_NE(text.find(test), std::string::npos) << file << " has no " << test;
      EXPECT_NE(text.find(longest_literal(e.pattern)), std::string::npos)
          << file << " never mentions '" << longest_literal(e.pattern) << "'";
    }
  }
  EXPECT_GT(input, 100U);
}

// Input errors name deck:card:column; only a deck with no card at all has nothing to point at.
TEST(ErrorCatalogue, EveryBadDeckInputErrorIsLocated) {
  for (const auto& file : files_under(source_dir / "tests" / "bad", {".expected"})) {
    const std::string line = first_line(read_file(file.string()));
    fs::path deck = file;
    deck.replace_extension(".dat");
    const std::string rel = fs::relative(deck, source_dir).string();
    if (line.rfind(rel + ":", 0) != 0) continue;  // a tape or component subject, not the deck
    const std::string rest = line.substr(rel.size());
    const bool empty_deck = fs::is_regular_file(deck) && fs::file_size(deck) == 0;
    std::size_t card = 0, column = 0;
    const int read = std::sscanf(rest.c_str(), ":%zu:%zu: ", &card, &column);
    EXPECT_TRUE(empty_deck || (read == 2 && card > 0 && column > 0)) << line << ": no card and column";
  }
}

}  // namespace
