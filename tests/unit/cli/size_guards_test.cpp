// Size guards: a count beyond SizeLimits is an input error at the count, before anything is sized
// from it; --max-size raises every guard.
#include <gtest/gtest.h>

#include <string>

#include "dynalist/cli/options.hpp"
#include "dynalist/cli/size_guards.hpp"
#include "dynalist/deck/deck.hpp"

namespace dynalist::cli {
namespace {

deck::Deck shake_deck(const std::string& counts) {
  const std::string text = " GUARDS\n $START NTYPE=4,$END\n $SHAKE " + counts + ",$END\n $START NTYPE=5,$END\n";
  Diagnostics diags;
  return deck::parse_deck(text, "g.dat", diags);
}

std::string guard_message(const std::string& counts, const SizeLimits& limits = {}) {
  const deck::Deck d = shake_deck(counts);
  try {
    check_size_limits(d.cases.at(0), limits);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "";
}

TEST(SizeGuards, EachCountIsGuardedAtItsValue) {
  EXPECT_EQ(guard_message("NFREQ=2000000000"),
            "g.dat:3:15: error: NFREQ = 2000000000 exceeds the size limit 1000000 (raise it with --max-size)");
  EXPECT_NE(guard_message("NFOUR=100001").find("NFOUR = 100001 exceeds the size limit 100000"), std::string::npos);
  EXPECT_NE(guard_message("NTIME=1000001").find("NTIME = 1000001 exceeds the size limit 1000000"), std::string::npos);
  EXPECT_NE(guard_message("NLOOK=100001").find("NLOOK = 100001 exceeds"), std::string::npos);
  EXPECT_NE(guard_message("NAXLE=100001").find("NAXLE = 100001 exceeds"), std::string::npos);
  // NWHEEL sizes the wheelset cards the deck reader collects, so the reader guards it itself.
  EXPECT_THROW(shake_deck("NWHEEL=100001"), InputError);
}

TEST(SizeGuards, LimitsThemselvesAreAccepted) {
  EXPECT_EQ(guard_message("NFREQ=1000000"), "");
  EXPECT_EQ(guard_message("NFOUR=100000,NTIME=1000000,NLOOK=4"), "");
}

TEST(SizeGuards, ResponsePointsAreBoundedAsAProduct) {
  // 1e6 frequencies x 100 coordinates would hold 1e8 complex values.
  EXPECT_NE(guard_message("NFREQ=1000000,NLOOK=100").find("NFREQ x NLOOK = 1000000 x 100 response points exceed"),
            std::string::npos);
  EXPECT_EQ(guard_message("NFREQ=1000000,NLOOK=4"), "");
}

TEST(SizeGuards, MaxSizeRaisesEveryGuard) {
  const auto parsed = parse_options({"--max-size", "3000000", "d.dat"});
  ASSERT_TRUE(parsed.error.empty());
  const SizeLimits& l = parsed.options.limits;
  EXPECT_GE(l.max_frequencies, 3000000);
  EXPECT_GE(l.max_fourier_terms, 3000000);
  EXPECT_GE(l.max_time_points, 3000000);
  EXPECT_EQ(guard_message("NFREQ=2000000", l), "");
  EXPECT_NE(guard_message("NFREQ=2000000"), "");
}

TEST(SizeGuards, ComponentAndSynthesisCounts) {
  Diagnostics diags;
  const deck::Deck d = deck::parse_deck(" G\n $START NTYPE=3,$END\n $SYN NCOMP=200000,$END\n $START NTYPE=5,$END\n",
                                        "s.dat", diags);
  EXPECT_THROW(check_size_limits(d.cases.at(0), SizeLimits{}), InputError);
  const deck::Deck c = deck::parse_deck(
      " G\n $START NTYPE=1,$END\n $COMPO COMNAM=1.,NU=100001,NCON=0,NFREE=1,$END\n $START NTYPE=5,$END\n", "c.dat", diags);
  EXPECT_THROW(check_size_limits(c.cases.at(0), SizeLimits{}), InputError);
}

}  // namespace
}  // namespace dynalist::cli
