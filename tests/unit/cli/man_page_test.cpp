// The manual page is built from the --help text: its option list parser and roff escaping.
#include <gtest/gtest.h>

#include <string>

#include "dynalist/cli/man_page.hpp"
#include "dynalist/cli/options.hpp"

namespace dynalist::cli {
namespace {

TEST(ManPage, HelpOptionsJoinContinuationLinesAndStopAtTheBlankLine) {
  const std::string help =
      "usage: x [options] DECK\n\noptions:\n"
      "  -o, --output FILE   write the listing\n"
      "                      to FILE\n"
      "  --quiet             no progress\n"
      "\n"
      "  --not-an-option     after the list\n";
  const auto options = help_options(help);
  ASSERT_EQ(options.size(), 2u);
  EXPECT_EQ(options[0].term, "-o, --output FILE");
  EXPECT_EQ(options[0].text, "write the listing to FILE");
  EXPECT_EQ(options[1].term, "--quiet");
  EXPECT_EQ(options[1].text, "no progress");
}

TEST(ManPage, RoffEscapesBackslashesDashesAndALeadingDot) {
  EXPECT_EQ(roff_escape("a-b\\c"), "a\\-b\\ec");
  EXPECT_EQ(roff_escape(".TH"), "\\&.TH");
  EXPECT_EQ(roff_escape("'quoted"), "\\&'quoted");
}

TEST(ManPage, EveryOptionOfHelpIsOnThePageWithItsDescription) {
  const std::string page = man_page("share/doc/dynalist");
  const auto options = help_options(usage_text());
  ASSERT_GE(options.size(), 10u);
  for (const HelpOption& o : options) {
    EXPECT_NE(page.find(".TP\n.B " + roff_escape(o.term) + "\n" + roff_escape(o.text) + "\n"), std::string::npos)
        << o.term;
    EXPECT_FALSE(o.text.empty()) << o.term;
  }
  EXPECT_NE(page.find("share/doc/dynalist"), std::string::npos);
  EXPECT_EQ(page.rfind(".TH DYNALIST 1 ", 0), 0u);
}

}  // namespace
}  // namespace dynalist::cli
