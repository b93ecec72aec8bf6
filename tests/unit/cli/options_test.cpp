#include "dynalist/cli/options.hpp"

#include <gtest/gtest.h>

namespace dynalist::cli {
namespace {

TEST(Options, DefaultsAndDeck) {
  auto p = parse_options({"decks/sample1.dat"});
  ASSERT_TRUE(p.error.empty()) << p.error;
  EXPECT_EQ(p.options.deck, "decks/sample1.dat");
  EXPECT_EQ(p.options.tapes, ".");
  EXPECT_TRUE(p.options.output.empty());
  EXPECT_EQ(p.options.response_method, solve::ResponseMethod::modal);
}

TEST(Options, ValuesWithSpaceOrEquals) {
  auto p = parse_options({"-o", "x.lst", "--tapes=t", "--json", "r.json", "--plots=p/", "--response-method", "direct",
                          "--strict-limits", "--check", "--quiet", "d.dat"});
  ASSERT_TRUE(p.error.empty()) << p.error;
  EXPECT_EQ(p.options.output, "x.lst");
  EXPECT_EQ(p.options.tapes, "t");
  EXPECT_EQ(p.options.json, "r.json");
  EXPECT_EQ(p.options.plots, "p/");
  EXPECT_EQ(p.options.response_method, solve::ResponseMethod::direct);
  EXPECT_TRUE(p.options.strict_limits);
  EXPECT_TRUE(p.options.check);
  EXPECT_TRUE(p.options.quiet);
  EXPECT_FALSE(parse_options({"d.dat"}).options.quiet);
}

TEST(Options, DoubleDashEndsTheOptions) {
  auto p = parse_options({"-o", "x.lst", "--", "-deck.dat"});
  ASSERT_TRUE(p.error.empty()) << p.error;
  EXPECT_EQ(p.options.deck, "-deck.dat");
  EXPECT_EQ(p.options.output, "x.lst");
  EXPECT_EQ(parse_options({"--", "--quiet"}).options.deck, "--quiet");
  EXPECT_FALSE(parse_options({"--", "--quiet"}).options.quiet);
  EXPECT_EQ(parse_options({"--"}).error, "no deck given (see --help)");
  EXPECT_EQ(parse_options({"--", "d.dat", "e.dat"}).error, "only one deck may be given ('d.dat' and 'e.dat')");
}

TEST(Options, UsageErrorsAreReported) {
  EXPECT_EQ(parse_options({}).error, "no deck given (see --help)");
  EXPECT_EQ(parse_options({"--frobnicate", "d.dat"}).error, "unknown option '--frobnicate' (see --help)");
  EXPECT_EQ(parse_options({"d.dat", "e.dat"}).error, "only one deck may be given ('d.dat' and 'e.dat')");
  EXPECT_EQ(parse_options({"d.dat", "-o"}).error, "option --output needs a value");
  EXPECT_EQ(parse_options({"--response-method=fast", "d.dat"}).error,
            "--response-method must be 'modal' or 'direct', not 'fast'");
  EXPECT_EQ(parse_options({"--max-size", "0", "d.dat"}).error, "--max-size needs a positive whole number, not '0'");
}

TEST(Options, SystemMethodAndLeastDamped) {
  auto d = parse_options({"d.dat"});
  EXPECT_EQ(d.options.system_method, SystemMethod::dense);
  EXPECT_EQ(d.options.least_damped, kDefaultLeastDamped);
  auto s = parse_options({"--system-method=sparse", "--least-damped", "4", "d.dat"});
  ASSERT_TRUE(s.error.empty()) << s.error;
  EXPECT_EQ(s.options.system_method, SystemMethod::sparse);
  EXPECT_EQ(s.options.least_damped, 4);
  EXPECT_EQ(parse_options({"--least-damped=0", "--system-method", "sparse", "d.dat"}).options.least_damped, 0);
  EXPECT_EQ(parse_options({"--system-method=fast", "d.dat"}).error,
            "--system-method must be 'dense' or 'sparse', not 'fast'");
  EXPECT_EQ(parse_options({"--system-method=sparse", "--least-damped=-1", "d.dat"}).error,
            "--least-damped needs a whole number >= 0, not '-1'");
  EXPECT_EQ(parse_options({"--least-damped=3", "d.dat"}).error,
            "--least-damped applies to --system-method sparse only (the dense method finds every mode)");
  EXPECT_NE(usage_text().find("--system-method M"), std::string::npos);
}

// One table drives every command line: flags take no value, short names take no '='.
TEST(Options, FlagsAndShortNamesAreMatchedExactly) {
  EXPECT_EQ(parse_options({"--check=1", "d.dat"}).error, "unknown option '--check=1' (see --help)");
  EXPECT_EQ(parse_options({"-o=x.lst", "d.dat"}).error, "unknown option '-o=x.lst' (see --help)");
  EXPECT_EQ(parse_options({"--outputs=x", "d.dat"}).error, "unknown option '--outputs=x' (see --help)");
  EXPECT_EQ(parse_options({"--tapes", "d.dat"}).error, "no deck given (see --help)");  // d.dat is --tapes' value
  EXPECT_EQ(parse_options({"--max-size=1e6", "d.dat"}).options.limits.max_dimension, 1000000);
  EXPECT_EQ(parse_options({"--max-size=1.5", "d.dat"}).error, "--max-size needs a positive whole number, not '1.5'");
}

TEST(Options, HelpAndVersionNeedNoDeck) {
  EXPECT_TRUE(parse_options({"--help"}).error.empty());
  EXPECT_TRUE(parse_options({"--version"}).options.show_version);
}

TEST(Options, MaxSizeRaisesGuards) {
  auto p = parse_options({"--max-size", "5000000", "d.dat"});
  ASSERT_TRUE(p.error.empty());
  EXPECT_EQ(p.options.limits.max_dimension, 5000000);
  EXPECT_GE(p.options.limits.max_subscript, 5000000);
}

TEST(Options, DefaultPlotPathIsBesideTheListing) {
  Options o;
  o.deck = "decks/sample1.dat";
  EXPECT_EQ(default_plot_path(o), "sample1.pdf");
  o.output = "out/run.lst";
  EXPECT_EQ(default_plot_path(o), "out/run.pdf");
}

}  // namespace
}  // namespace dynalist::cli
