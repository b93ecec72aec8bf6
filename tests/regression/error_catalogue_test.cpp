// docs/errors.md is the catalogue of every diagnostic. These tests keep it honest:
// (a) every bad deck it names exists, (b) every message a bad deck expects (the run's, and --check's from a "check:" line) appears in it (as one of
// its patterns, `*` standing for the variable parts), (c) there are at least as many catalogued
// input diagnostics as `throw InputError(` sites in src/, so a new diagnostic without an entry fails,
// (d) per entry: every input diagnostic has a bad deck whose expected message is one of its
// messages, or says why no deck can reach it and names the unit test that shows it, (e) every
// "raised in" and "relays" location is a file and a function defined in it, never a line number,
// (f) an input entry's message text is in the string literals of a function it cites, (g) every
// `throw InputError(` lies in a function cited for its file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/golden.hpp"

namespace fs = std::filesystem;
using dynalist::testing::read_file;

namespace {

const fs::path source_dir{DYNALIST_SOURCE_DIR};

// One site named by a "raised in" or "relays" line: "`src/deck/deck.cpp` `DeckParser::run()`".
struct Citation {
  std::string file;      // "src/deck/deck.cpp"
  std::string function;  // "DeckParser::run" (without the "()"); empty when the line names none
  std::string line;      // the catalogue line, for messages
};

struct Entry {
  char kind = '?';      // I, D, N, W
  std::string id;       // "I-012"
  std::string pattern;  // the message with `*` for its variable parts
  std::vector<std::string> bad_decks;  // "- bad deck: `tests/bad/x/y.dat`" lines
  std::vector<std::string> no_deck;    // "- bad deck: none: why; tested in `file` (`Suite.Name`)" lines
  std::vector<Citation> raised_in;     // "- raised in: ..." lines (every `src/` citation on them)
};

struct Catalogue {
  std::vector<Entry> entries;
  std::vector<std::string> bad_decks;  // paths relative to the source folder
  std::vector<Citation> citations;     // every "raised in" and "relays" citation, of every kind
  // Source files named by input entries' "raised in" lines and by "relays" lines, once per
  // citation (one site each).
  std::map<std::string, std::size_t> input_sites;
};

// The citations of one line: each `src/...` in backquotes, with the `Function()` in backquotes
// that follows it after one blank (left empty when there is none, which a test reports).
std::vector<Citation> citations_of(const std::string& line) {
  std::vector<Citation> out;
  for (std::size_t open = line.find("`src/"); open != std::string::npos; open = line.find("`src/", open + 1)) {
    const auto close = line.find('`', open + 1);
    if (close == std::string::npos) break;
    Citation c{line.substr(open + 1, close - open - 1), {}, line};
    if (line.compare(close + 1, 2, " `") == 0) {
      const auto end = line.find("()`", close + 3);
      const auto next = line.find('`', close + 3);
      if (end != std::string::npos && end == next - 2) c.function = line.substr(close + 3, end - close - 3);
    }
    out.push_back(std::move(c));
  }
  return out;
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
        c.entries.push_back({line[5], line.substr(5, 5), line.substr(open + 1, close - open - 1), {}, {}, {}});
    } else if (line.rfind("- raised in: ", 0) == 0 || line.rfind("- relays: ", 0) == 0) {
      const bool relays = line.rfind("- relays: ", 0) == 0;
      for (const auto& cited : citations_of(line)) {
        c.citations.push_back(cited);
        if (!relays && !c.entries.empty()) c.entries.back().raised_in.push_back(cited);
        if (relays || (!c.entries.empty() && c.entries.back().kind == 'I')) ++c.input_sites[cited.file];
      }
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

// The message of --check from a .expected "check: MESSAGE" line ("" when absent).
std::string check_line(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("check: ", 0) == 0) return first_line(line.substr(7));
  return "";
}

// The messages a .expected file holds: the run's (line 1) and, when it differs, --check's.
std::vector<std::string> expected_messages(const std::string& text) {
  std::vector<std::string> out{first_line(text)};
  if (std::string check = check_line(text); !check.empty()) out.push_back(check);
  return out;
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
  for (const auto& file : expected_files)
    for (const std::string& line : expected_messages(read_file(file.string()))) {
      bool warning = false;
      const std::string message = bare_message(line, warning);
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
      // The run's message or, for a message only --check gives, the deck's "check:" line.
      const std::vector<std::string> lines = expected_messages(read_file(expected.string()));
      const bool shown = std::any_of(lines.begin(), lines.end(), [&](const std::string& line) {
        bool warning = false;
        return matches(e.pattern, bare_message(line, warning));
      });
      EXPECT_TRUE(shown) << deck << " expects '" << lines.front() << "', not this entry's message";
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

// --- Finding a cited function in its source file -------------------------------------------
// Kept simple because the code is laid out simply (clang-format, Google style, namespaces not
// indented): a function definition starts at column 0 (a free function, or `Class::member`
// defined outside its class), or at column 2 inside a class or struct whose head is at column 0
// (a member defined in its class). A definition is the line naming `name(` whose parameter list
// is followed by `{` before any `;`; its body is that brace block, matched with comments and
// the contents of string and character literals left out (the text of raw strings is not read
// as message text: no message is written as one). (A member initialiser written with
// braces, `a_{x}`, would be taken for the body: the code has none in a cited function, and the
// message check below would fail if one appeared.)

bool identifier_char(char ch) { return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_'; }

struct Source {
  std::string text;  // the file as read
  std::string code;  // the same length: comments and the contents of literals blanked
  std::vector<std::pair<std::size_t, std::size_t>> literals;  // "..." literals: opening, closing quote
};

Source scan_source(const std::string& text) {
  Source s{text, text, {}};
  std::string& code = s.code;
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    if (text.compare(i, 2, "//") == 0) {
      const std::size_t end = std::min(text.find('\n', i), n);
      std::fill(code.begin() + static_cast<std::ptrdiff_t>(i), code.begin() + static_cast<std::ptrdiff_t>(end), ' ');
      i = end;
    } else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t close = text.find("*/", i + 2);
      const std::size_t end = close == std::string::npos ? n : close + 2;
      for (std::size_t k = i; k < end; ++k)
        if (code[k] != '\n') code[k] = ' ';
      i = end;
    } else if (text.compare(i, 2, "R\"") == 0 && (i == 0 || !identifier_char(text[i - 1]))) {
      // R"delimiter( ... )delimiter": no escapes, ends only at its own closing sequence.
      const std::size_t paren = text.find('(', i + 2);
      const std::string end_mark = paren == std::string::npos ? "\"" : ")" + text.substr(i + 2, paren - i - 2) + "\"";
      const std::size_t close = text.find(end_mark, i + 2);
      const std::size_t end = close == std::string::npos ? n - 1 : close + end_mark.size() - 1;  // the closing quote
      for (std::size_t k = i + 2; k < end; ++k)
        if (code[k] != '\n') code[k] = ' ';
      i = end + 1;
    } else if (text[i] == '"' ||
               (text[i] == '\'' && (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1]))))) {
      // A digit separator (1'000) is not a character literal.
      const char quote = text[i];
      std::size_t k = i + 1;
      while (k < n && text[k] != quote) k += text[k] == '\\' ? 2 : 1;
      k = std::min(k, n - 1);
      for (std::size_t j = i + 1; j < k; ++j)
        if (code[j] != '\n') code[j] = ' ';
      if (quote == '"') s.literals.emplace_back(i, k);
      i = k + 1;
    } else {
      ++i;
    }
  }
  return s;
}

// The offset of the bracket that closes the one at `open`, or npos.
std::size_t closing(const std::string& code, std::size_t open) {
  const char o = code[open], c = o == '(' ? ')' : '}';
  int depth = 0;
  for (std::size_t k = open; k < code.size(); ++k) {
    if (code[k] == o) ++depth;
    if (code[k] == c && --depth == 0) return k;
  }
  return std::string::npos;
}

// At `name` + "(" on a definition line: the body [open brace, closing brace], or nothing when
// the parameter list is followed by `;` first (a declaration or a call).
std::optional<std::pair<std::size_t, std::size_t>> body_after(const std::string& code, std::size_t paren) {
  const std::size_t params_end = closing(code, paren);
  if (params_end == std::string::npos) return std::nullopt;
  int depth = 0;
  for (std::size_t k = params_end + 1; k < code.size(); ++k) {
    if (code[k] == '(') ++depth;
    if (code[k] == ')') --depth;
    if (depth == 0 && code[k] == ';') return std::nullopt;
    if (depth == 0 && code[k] == '{') {
      const std::size_t end = closing(code, k);
      if (end == std::string::npos) return std::nullopt;
      return std::make_pair(k, end);
    }
  }
  return std::nullopt;
}

// The bodies of the definitions of `name` ("f", "Class::f") on lines starting at column `indent`
// within code[from, to): every overload.
std::vector<std::pair<std::size_t, std::size_t>> definitions_in(const std::string& code, const std::string& name,
                                                                std::size_t from, std::size_t to, std::size_t indent) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  const std::string call = name + "(";
  for (auto at = code.find(call, from); at != std::string::npos && at < to; at = code.find(call, at + 1)) {
    const auto newline = code.rfind('\n', at);
    const std::size_t line = newline == std::string::npos ? 0 : newline + 1;
    if (code.find_first_not_of(' ', line) != line + indent) continue;  // not a line at that column
    if (at > line + indent && (identifier_char(code[at - 1]) || code[at - 1] == ':' || code[at - 1] == '~')) continue;
    if (const auto body = body_after(code, at + name.size())) out.push_back(*body);
  }
  return out;
}

// The bodies of the function the catalogue cites as `qualified` ("f" or "Class::f") in `s`.
std::vector<std::pair<std::size_t, std::size_t>> function_bodies(const Source& s, const std::string& qualified) {
  auto out = definitions_in(s.code, qualified, 0, s.code.size(), 0);
  const auto sep = qualified.rfind("::");
  if (sep == std::string::npos) return out;
  const std::string cls = qualified.substr(0, sep), member = qualified.substr(sep + 2);
  for (const std::string& head : {"class " + cls, "struct " + cls}) {
    for (std::size_t at = s.code.find(head); at != std::string::npos; at = s.code.find(head, at + 1)) {
      const bool whole = (at == 0 || s.code[at - 1] == '\n') &&
                         (at + head.size() == s.code.size() || !identifier_char(s.code[at + head.size()]));
      const std::size_t open = s.code.find_first_of("{;", at);
      if (!whole || open == std::string::npos || s.code[open] != '{') continue;  // a declaration
      const std::size_t close = closing(s.code, open);
      const auto in_class = definitions_in(s.code, member, open + 1, close, 2);
      out.insert(out.end(), in_class.begin(), in_class.end());
    }
  }
  return out;
}

// The text of the string literals within code[from, to]: adjacent literals ("ab" "cd", with
// only blanks and line ends between them) joined, as the compiler joins them; escapes read.
std::vector<std::string> literal_texts(const Source& s, std::size_t from, std::size_t to) {
  std::vector<std::string> out;
  std::size_t last_close = std::string::npos;
  for (const auto& [open, close] : s.literals) {
    if (open < from || close > to) continue;
    std::string text;
    for (std::size_t k = open + 1; k < close; ++k) {
      if (s.text[k] != '\\') {
        text += s.text[k];
        continue;
      }
      const char e = s.text[++k];
      text += e == 'n' ? '\n' : e == 't' ? '\t' : e;
    }
    const bool adjacent = last_close != std::string::npos && s.code.find_first_not_of(" \n", last_close + 1) == open;
    if (adjacent)
      out.back() += text;
    else
      out.push_back(text);
    last_close = close;
  }
  return out;
}

TEST(ErrorCatalogue, FunctionBodiesAreFoundFromTheirDefinitionLines) {
  const Source s = scan_source(
      "namespace n {\n"
      "// void commented() { \"not this\" }\n"
      "int helper(int a);\n"
      "int helper(int a) {\n"
      "  if (a) { return 1; }\n"
      "  const char* s = \"a } brace\";\n"
      "  return '}' == s[0];\n"
      "}\n"
      "std::string Reader::name() const { return \"member \" \"defined outside\"; }\n"
      "class Parser {\n"
      " public:\n"
      "  explicit Parser(int x) : x_(x) {}\n"
      "  void run() {\n"
      "    throw InputError(loc, \"split \\\"across\\\" \" + std::string(\"two\") + \" literals \"\n"
      "                          \"joined\");\n"
      "  }\n"
      "  void declared_only();\n"
      "  int x_;\n"
      "};\n"
      "const char* usage() { return R\"(say \"hi {\" to\n)\"; }\n"
      "}  // namespace n\n");
  const auto literals = [&](const std::string& name) {
    std::vector<std::string> all;
    for (const auto& [open, close] : function_bodies(s, name)) {
      const auto texts = literal_texts(s, open, close);
      all.insert(all.end(), texts.begin(), texts.end());
    }
    return all;
  };
  ASSERT_EQ(function_bodies(s, "helper").size(), 1U);  // the definition, not the declaration
  const auto [open, close] = function_bodies(s, "helper")[0];
  EXPECT_EQ(s.text.substr(open, close + 1 - open),
            "{\n  if (a) { return 1; }\n  const char* s = \"a } brace\";\n  return '}' == s[0];\n}");
  EXPECT_EQ(literals("helper"), std::vector<std::string>{"a } brace"});
  EXPECT_EQ(literals("Reader::name"), std::vector<std::string>{"member defined outside"});
  EXPECT_EQ(literals("Parser::run"), (std::vector<std::string>{"split \"across\" ", "two", " literals joined"}));
  EXPECT_EQ(function_bodies(s, "Parser::Parser").size(), 1U);
  ASSERT_EQ(function_bodies(s, "usage").size(), 1U);  // the raw string's quote and braces are not code
  EXPECT_EQ(s.text[function_bodies(s, "usage")[0].second + 1], '\n');
  EXPECT_TRUE(function_bodies(s, "commented").empty());
  EXPECT_TRUE(function_bodies(s, "name").empty()) << "a member is not a free function";
  EXPECT_TRUE(function_bodies(s, "run").empty()) << "a member defined in its class is cited as Parser::run";
  EXPECT_TRUE(function_bodies(s, "Parser::declared_only").empty());
  EXPECT_TRUE(function_bodies(s, "Parser::helper").empty());
}

const Source& source(const std::string& rel) {
  static std::map<std::string, Source> cache;
  auto it = cache.find(rel);
  if (it == cache.end()) it = cache.emplace(rel, scan_source(read_file((source_dir / rel).string()))).first;
  return it->second;
}

// Locations are functions, not lines: a `src/x.cpp:123` anywhere in the catalogue fails.
TEST(ErrorCatalogue, NoLocationIsALineNumber) {
  std::istringstream in(read_file((source_dir / "docs" / "errors.md").string()));
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    for (std::size_t at = line.find("src/"); at != std::string::npos; at = line.find("src/", at + 1)) {
      std::size_t end = at;
      while (end < line.size() &&
             (identifier_char(line[end]) || line[end] == '/' || line[end] == '.' || line[end] == '-'))
        ++end;
      EXPECT_FALSE(end + 1 < line.size() && line[end] == ':' && std::isdigit(static_cast<unsigned char>(line[end + 1])))
          << "docs/errors.md:" << number << " cites "
          << line.substr(at, line.find_first_not_of("0123456789", end + 1) - at) << ": cite the function instead, `"
          << line.substr(at, end - at) << "` `Function()`";
    }
  }
}

TEST(ErrorCatalogue, EveryCitedFunctionIsDefinedInItsFile) {
  const Catalogue c = read_catalogue();
  ASSERT_GT(c.citations.size(), 200U);
  for (const auto& cited : c.citations) {
    SCOPED_TRACE(cited.line);
    if (cited.function.empty()) {
      ADD_FAILURE() << "`" << cited.file << "` names no function: write `" << cited.file.substr(0, cited.file.find(':'))
                    << "` `Function()`";
      continue;
    }
    if (!fs::is_regular_file(source_dir / cited.file)) {
      ADD_FAILURE() << cited.file << " does not exist";
      continue;
    }
    EXPECT_FALSE(function_bodies(source(cited.file), cited.function).empty())
        << cited.file << " defines no " << cited.function << "() (at column 0, or at column 2 in its class)";
  }
}

// The function an input entry cites holds its message: the entry's longest text without `*` is
// in the string literals of one of them.
TEST(ErrorCatalogue, EveryInputMessageIsInACitedFunction) {
  const Catalogue c = read_catalogue();
  std::size_t checked = 0;
  for (const auto& e : c.entries) {
    if (e.kind != 'I') continue;
    SCOPED_TRACE(e.id + " `" + e.pattern + "`");
    ASSERT_FALSE(e.raised_in.empty()) << "no \"- raised in:\" line";
    const std::string text = longest_literal(e.pattern);
    bool found = false;
    std::string cited;
    for (const auto& site : e.raised_in) {
      cited += " `" + site.file + "` `" + site.function + "()`";
      if (site.function.empty() || !fs::is_regular_file(source_dir / site.file)) continue;
      const Source& s = source(site.file);
      for (const auto& [open, close] : function_bodies(s, site.function))
        for (const auto& literal : literal_texts(s, open, close))
          found = found || literal.find(text) != std::string::npos;
    }
    EXPECT_TRUE(found) << "'" << text << "' is in none of the functions cited:" << cited;
    ++checked;
  }
  EXPECT_GT(checked, 100U);
}

// Each `throw InputError(` in src/ lies in the body of a function that an input entry's "raised
// in" line or a "relays" line cites in that file: a new site in an uncited function fails here,
// even where the file's count of citations would still cover it.
TEST(ErrorCatalogue, EveryInputErrorSiteLiesInACitedFunction) {
  const Catalogue c = read_catalogue();
  std::map<std::string, std::vector<std::string>> cited;  // file -> functions cited for input sites
  for (const auto& e : c.entries)
    if (e.kind == 'I')
      for (const auto& site : e.raised_in) cited[site.file].push_back(site.function);
  for (const auto& site : c.citations)
    if (site.line.rfind("- relays: ", 0) == 0) cited[site.file].push_back(site.function);
  std::size_t sites = 0;
  for (const auto& f : files_under(source_dir / "src", {".cpp", ".hpp"})) {
    const std::string rel = fs::relative(f, source_dir).string();
    const Source& s = source(rel);
    std::vector<std::pair<std::size_t, std::size_t>> bodies;
    for (const auto& function : cited[rel]) {
      const auto found = function_bodies(s, function);
      bodies.insert(bodies.end(), found.begin(), found.end());
    }
    for (auto at = s.code.find("throw InputError("); at != std::string::npos;
         at = s.code.find("throw InputError(", at + 1)) {
      ++sites;
      const bool inside = std::any_of(bodies.begin(), bodies.end(),
                                      [at](const auto& body) { return body.first < at && at < body.second; });
      EXPECT_TRUE(inside) << rel << ":"
                          << std::count(s.text.begin(), s.text.begin() + static_cast<std::ptrdiff_t>(at), '\n') + 1
                          << ": this `throw InputError(` is in no function docs/errors.md cites in " << rel;
    }
  }
  EXPECT_GT(sites, 100U);
}

}  // namespace
