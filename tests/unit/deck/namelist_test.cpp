// The namelist reader against the manual's own examples and Fortran namelist rules.
#include <gtest/gtest.h>

#include "dynalist/deck/namelist.hpp"

namespace dynalist::deck {
namespace {

std::vector<GroupValues> read(const std::string& text, Diagnostics& diags) {
  return read_namelists(text, "t.dat", diags);
}
std::vector<GroupValues> read(const std::string& text) {
  Diagnostics diags;
  return read(text, diags);
}
// The formatted error of reading text, or "no error".
std::string message(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "no error";
}

TEST(Namelist, Section31EditExampleWithEditAlias) {
  Diagnostics diags;
  const auto g = read(" $START NTYPE=2, $END\n"
                      " $EDIT NMODE2(1)=6,0,MODES(1,1)=1,2,3,4,5,6,$END\n"
                      " $START NTYPE=5, $END\n",
                      diags);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].group(), "START");
  EXPECT_EQ(g[0].integer("NTYPE"), 2);
  EXPECT_EQ(g[1].group(), "EDITT");
  EXPECT_EQ(g[1].integer("NMODE2", 1), 6);
  EXPECT_EQ(g[1].integer("NMODE2", 2), 0);
  EXPECT_TRUE(g[1].has("NMODE2"));
  for (long i = 1; i <= 6; ++i) EXPECT_EQ(g[1].integer("MODES", i, 1), i);
  EXPECT_EQ(g[1].extent("MODES"), (std::pair<long, long>{6, 1}));
  EXPECT_EQ(g[2].integer("NTYPE"), 5);
  // The alias is friendly but said out loud.
  ASSERT_EQ(diags.warning_count(), 1u);
  EXPECT_EQ(format(diags.items()[0]), "t.dat:2:2: warning: namelist $EDIT read as $EDITT (the group's name in Section 3.2)");
}

// Sample Problem 4: three ways of entering column 2 of PHI give the same PHI.
TEST(Namelist, SampleProblem4ThreeWaysOfPhiColumn2) {
  const char* ways[] = {"PHI(2,2)=1, PHI(5,2)=1, PHI(6,2)=-1,.", "PHI(2,2)=1,0,0,1,-1,.",
                        "PHI(2,2)=1, PHI(5,2)=1,-1,."};
  std::vector<Mat> phis;
  for (const char* w : ways) {
    // The manual's listing ends the list with ",." -- a trailing null value; we write ",".
    std::string text = std::string(" $COMPO NU=7,NCON=0,NFREE=4,") + w;
    text.back() = ',';
    text += "$END\n";
    const auto g = read(text);
    phis.push_back(g.at(0).matrix("PHI", 7, 4));
  }
  Mat expected = Mat::Zero(7, 4);
  expected(1, 1) = 1;
  expected(4, 1) = 1;
  expected(5, 1) = -1;
  for (const Mat& p : phis) EXPECT_EQ(p, expected);
}

TEST(Namelist, SampleProblem5OverwriteKeepsTheLastValue) {
  const auto g = read(" $COMPO\n COMNAM=1.00,IGEN=0,\n NEWDAT=1,COMNAM=2.00,$END\n");
  EXPECT_DOUBLE_EQ(g.at(0).real("COMNAM"), 2.0);
  EXPECT_EQ(g.at(0).loc_of("COMNAM").card, 3);
  EXPECT_EQ(g.at(0).loc_of("COMNAM").column, 18);
}

TEST(Namelist, SequentialFillIsColumnMajorWithTheResolvedLeadingDimension) {
  // Leading dimension max(25, NCON+NFREE): with 30 coordinates, AMASS(30,1)=1,2 wraps to (1,2).
  // NCON comes after the assignment on purpose: sizes are resolved at the group's end.
  const auto g = read(" $COMPO AMASS(30,1)=1.,2.,NCON=10,NFREE=20,$END\n");
  EXPECT_DOUBLE_EQ(g.at(0).real("AMASS", 30, 1), 1.0);
  EXPECT_DOUBLE_EQ(g.at(0).real("AMASS", 1, 2), 2.0);
  EXPECT_EQ(g.at(0).arrays().at("AMASS").leading, 30);
  // With the 1976 size, element 26 of column 1 is (1,2).
  const auto h = read(" $COMPO AMASS(25,1)=1.,2.,NCON=4,$END\n");
  EXPECT_DOUBLE_EQ(h.at(0).real("AMASS", 1, 2), 2.0);
  EXPECT_EQ(h.at(0).arrays().at("AMASS").leading, 25);
}

TEST(Namelist, RepeatCountsAndNullValues) {
  const auto g = read(" $SHAKE LAXLE=3*7,2*-1.5,9,FORC0(2)=2*,4.,$END\n");
  EXPECT_EQ(g.at(0).vector("LAXLE", 7), (Vec(7) << 7, 7, 7, -1, -1, 9, 0).finished());  // integer: -1.5 -> -1
  // `2*` skips FORC0(2) and FORC0(3).
  EXPECT_FALSE(g.at(0).arrays().at("FORC0").elements.count({2, 1}));
  EXPECT_DOUBLE_EQ(g.at(0).real("FORC0", 4), 4.0);
}

TEST(Namelist, GroupSpanningCardsWithCommentsAndBareDollar) {
  const auto g = read(" $START NTYPE=1,   ! a comment, ignored\n"
                      " IFOUT=1,\n"
                      " SIZE=8.0,\n"
                      " $\n");
  EXPECT_EQ(g.at(0).integer("NTYPE"), 1);
  EXPECT_EQ(g.at(0).integer("IFOUT"), 1);
  EXPECT_DOUBLE_EQ(g.at(0).real("SIZE"), 8.0);
  EXPECT_EQ(g.at(0).loc_of("SIZE").card, 3);
}

TEST(Namelist, AmpersandAndSlashTerminators) {
  const auto g = read(" &START NTYPE=3 &END\n &SYN NCOMP=2, PRENAM=1.,2. /\n");
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].integer("NTYPE"), 3);
  EXPECT_EQ(g[1].integer("NCOMP"), 2);
  EXPECT_DOUBLE_EQ(g[1].real("PRENAM", 2), 2.0);
}

TEST(Namelist, NumberForms) {
  const auto g = read(" $SHAKE OMIN=.02,OMAX=5E6,PERIOD=3.0E+06,AOVER2=-1.,A(1)=1.5D-3,2d2,+4,$END\n");
  const GroupValues& s = g.at(0);
  EXPECT_DOUBLE_EQ(s.real("OMIN"), 0.02);
  EXPECT_DOUBLE_EQ(s.real("OMAX"), 5e6);
  EXPECT_DOUBLE_EQ(s.real("PERIOD"), 3e6);
  EXPECT_DOUBLE_EQ(s.real("AOVER2"), -1.0);
  EXPECT_DOUBLE_EQ(s.real("A", 1), 1.5e-3);
  EXPECT_DOUBLE_EQ(s.real("A", 2), 200.0);
  EXPECT_DOUBLE_EQ(s.real("A", 3), 4.0);
}

TEST(Namelist, FortranTypeConversion) {
  Diagnostics diags;
  // Integer variable given a real: truncated toward zero (warned when digits are lost).
  const auto g = read(" $SHAKE NFREQ=150.,NFOUR=-2.7,OMAX=100,$END\n", diags);
  EXPECT_EQ(g.at(0).integer("NFREQ"), 150);
  EXPECT_DOUBLE_EQ(g.at(0).real("NFOUR"), -2.0);
  EXPECT_DOUBLE_EQ(g.at(0).real("OMAX"), 100.0);  // real given an integer
  ASSERT_EQ(diags.warning_count(), 1u);
  EXPECT_EQ(format(diags.items()[0]), "t.dat:1:26: warning: NFOUR is an integer: -2.7 truncated to -2");
}

TEST(Namelist, DefaultsComeFromTheTable) {
  const auto g = read(" $START NTYPE=4,$END\n $SHAKE NLOOK=1,$END\n");
  EXPECT_DOUBLE_EQ(g.at(0).real("SIZE"), 11.0);
  EXPECT_EQ(g.at(1).integer("KONVS"), 1);
  EXPECT_EQ(g.at(1).integer("KIND"), 0);
  EXPECT_FALSE(g.at(1).has("KONVS"));
}

TEST(Namelist, UpdateSizesFollowCompo) {
  Diagnostics diags;
  const auto compo = read(" $COMPO NCON=20,NFREE=10,$END\n").at(0);
  NamelistOptions opt;
  opt.sizes = &compo;
  const auto u = read_namelists(" $UPDATE AMASS(30,1)=1.,2.,$END\n", "t.dat", diags, opt);
  EXPECT_DOUBLE_EQ(u.at(0).real("AMASS", 1, 2), 2.0);
}

TEST(Namelist, ModesWidensToTheLargestNmode2) {
  const auto g = read(" $EDITT NMODE2=60,2,MODES(60,1)=60,1,$END\n");
  EXPECT_EQ(g.at(0).integer("MODES", 60, 1), 60);
  EXPECT_EQ(g.at(0).integer("MODES", 1, 2), 1);
}

TEST(Namelist, ErrorsCarryDeckCardColumn) {
  EXPECT_EQ(message(" $START NTYPE=1,NTAPE=1,$END\n"), "t.dat:1:17: error: unknown variable NTAPE in namelist $START");
  EXPECT_EQ(message(" $START SIZE=5E,$END\n"), "t.dat:1:14: error: malformed number '5E'");
  EXPECT_EQ(message(" $START SIZE=ABC,$END\n"), "t.dat:1:14: error: no value given for SIZE, found 'ABC'");
  EXPECT_EQ(message(" $START NTYPE 1,$END\n"), "t.dat:1:15: error: expected '=' after NTYPE, found '1'");
  EXPECT_EQ(message(" $SHAKE LAXLE(1.5)=1,$END\n"),
            "t.dat:1:15: error: subscript of LAXLE must be an integer, found '1.5'");
  EXPECT_EQ(message(" $COMPO AMASS(3)=1.,$END\n"), "t.dat:1:15: error: too few subscripts for AMASS (declared AMASS(25,25))");
  EXPECT_EQ(message(" $SHAKE LAXLE(0)=1,$END\n"),
            "t.dat:1:15: error: subscript 0 of LAXLE is out of range (subscripts start at 1)");
  EXPECT_EQ(message(" $START FREQSC(3,1)=1.,$END\n"),
            "t.dat:1:16: error: row subscript 3 of FREQSC is beyond its leading dimension 2 (the declared 2)");
  EXPECT_EQ(message(" $SHAKE LAXLE(999999)=1,2,3,$END\n"),
            "t.dat:1:27: error: values for LAXLE run past element LAXLE(1000001), beyond the size limit 1000000");
  EXPECT_EQ(message(" $SHAKE LAXLE=0*1,$END\n"), "t.dat:1:15: error: repeat count must be a positive integer, found '0'");
  EXPECT_EQ(message(" $START NTYPE=1,\n"), "t.dat:1:17: error: deck ends inside namelist $START started at card 1 (no $END)");
}

// NAN, INF and INFINITY, signed or not, in any case, wherever a value may stand: after '=', after
// a comma and after a repeat count. A too-large number keeps its own message.
TEST(Namelist, NonFiniteSpellingsAreNotNumbers) {
  EXPECT_EQ(message(" $START SIZE=NAN,$END\n"), "t.dat:1:14: error: 'NAN' is not a finite number");
  EXPECT_EQ(message(" $START SIZE=nan,$END\n"), "t.dat:1:14: error: 'NAN' is not a finite number");
  EXPECT_EQ(message(" $START SIZE=Infinity,$END\n"), "t.dat:1:14: error: 'INFINITY' is not a finite number");
  EXPECT_EQ(message(" $START SIZE=-inf,$END\n"), "t.dat:1:14: error: '-inf' is not a finite number");
  EXPECT_EQ(message(" $START SIZE=+NaN,$END\n"), "t.dat:1:14: error: '+NaN' is not a finite number");
  EXPECT_EQ(message(" $SHAKE LAXLE=1,INF,$END\n"), "t.dat:1:17: error: 'INF' is not a finite number");
  EXPECT_EQ(message(" $SHAKE LAXLE=2*NAN,$END\n"), "t.dat:1:17: error: 'NAN' is not a finite number");
  EXPECT_EQ(message(" $SHAKE LAXLE=2*-INF,$END\n"), "t.dat:1:17: error: '-INF' is not a finite number");
  EXPECT_EQ(message(" $START SIZE=1E999,$END\n"), "t.dat:1:14: error: number '1E999' is too large (beyond 1.8E308)");
  EXPECT_EQ(message(" $START SIZE=NANO,$END\n"), "t.dat:1:14: error: no value given for SIZE, found 'NANO'");
}

TEST(Namelist, TextAfterTheTerminatorIsWarnedAndIgnored) {
  Diagnostics diags;
  const auto g = read(" $START NTYPE=1,$END  IFOUT=1\n", diags);
  EXPECT_FALSE(g.at(0).has("IFOUT"));
  ASSERT_EQ(diags.warning_count(), 1u);
  EXPECT_EQ(format(diags.items()[0]), "t.dat:1:23: warning: text after the end of namelist $START ignored");
}

}  // namespace
}  // namespace dynalist::deck
