// The --check echo: one line per namelist element, one per fixed-format card.
#include <gtest/gtest.h>

#include <sstream>

#include "dynalist/report/check_echo.hpp"

namespace dynalist::report {
namespace {

std::vector<std::string> echo_lines(const std::string& deck_file) {
  Diagnostics diags;
  const deck::Deck d = deck::read_deck(std::string(DYNALIST_SOURCE_DIR) + "/decks/" + deck_file, diags);
  std::ostringstream out;
  print_check(d, out);
  std::vector<std::string> lines;
  std::istringstream in(out.str());
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

bool contains(const std::vector<std::string>& lines, const std::string& l) {
  return std::find(lines.begin(), lines.end(), l) != lines.end();
}

TEST(CheckEcho, SampleProblem1Lines) {
  const auto lines = echo_lines("sample1.dat");
  EXPECT_EQ(lines.at(0), "TITLE 4-DOF FLEXIBLE CAR COUPLED WITH TWO TRUCKS");
  EXPECT_EQ(lines.at(1), "CASE 1 NTYPE=1   [card 2]");
  EXPECT_EQ(lines.at(2), "START NTYPE = 1   [card 2]");
  EXPECT_TRUE(contains(lines, "COMPO COMNAM = 1   [card 3]"));
  EXPECT_TRUE(contains(lines, "COMPO AMASS(1,3) = 1082.25   [card 4]"));
  EXPECT_TRUE(contains(lines, "COMPO AMASS(4,2) = 541.13   [card 5]"));
  EXPECT_TRUE(contains(lines, "COMGEN spring-damper  card 79: element=1 N1=1 N2=2 NR=0 NDIR=2 SP=17500 DA=1550 update=0"));
  EXPECT_TRUE(contains(lines, "COMGEN spring-damper  card 84: element=6 N1=4 N2=6 NR=0 NDIR=6 SP=30000000 DA=0 update=0"));
  EXPECT_TRUE(contains(lines, "COMGEN mode           card 38: M=3 NENOD=5 mass=850 damping=232.45 stiffness=158916.6"));
  EXPECT_TRUE(contains(lines, "COMGEN nodal-mass     card 85: N=2 Mx=0 My=250 Mz=0 Ixx=0 Iyy=0 Izz=2800 update=0"));
  EXPECT_TRUE(contains(lines, "COMGEN rigid-body     card 76: body=1 master=2 NENOD=2 slaves=3,4"));
  EXPECT_TRUE(contains(lines, "SYN PRENAM(3) = 2   [card 95]"));
  EXPECT_TRUE(contains(lines, "SHAKE LAXLE(4) = 23   [card 99]"));
  EXPECT_TRUE(contains(lines, "SHAKE wheelset       card 104: u=19 gauge=5 radius=1.33333333 cone=0.025 creep=3000000 "
                              "velocity=450 distance=83"));
  EXPECT_EQ(lines.back(), "START NTYPE = 5   [card 106]");
  // Every fixed-format card of the deck appears exactly once: 49 car + 37 truck + 4 wheelset cards.
  long cards = std::count_if(lines.begin(), lines.end(), [](const std::string& l) {
    return l.rfind("COMGEN ", 0) == 0 || l.rfind("SHAKE wheelset", 0) == 0;
  });
  EXPECT_EQ(cards, 49 + 37 + 4);
}

TEST(CheckEcho, ElementsInColumnMajorOrderOncePerElement) {
  const auto lines = echo_lines("sample4.dat");
  std::vector<std::string> phi;
  for (const auto& l : lines)
    if (l.rfind("COMPO PHI(", 0) == 0) phi.push_back(l.substr(6, l.find(' ', 6) - 6));
  const std::vector<std::string> expected = {"PHI(1,1)", "PHI(5,1)", "PHI(2,2)", "PHI(5,2)", "PHI(6,2)",
                                             "PHI(3,3)", "PHI(6,3)", "PHI(7,3)", "PHI(4,4)", "PHI(7,4)"};
  EXPECT_EQ(phi, expected);
  EXPECT_TRUE(contains(lines, "COMPO PHI(6,2) = -1   [card 10]"));
  EXPECT_TRUE(contains(lines, "COMPO ISYMK = 1   [card 11]"));
  EXPECT_TRUE(contains(lines, "START INOVEC = 1   [card 3]"));
}

TEST(CheckEcho, Numbers) {
  EXPECT_EQ(check_number(3.0e7, false), "30000000");
  EXPECT_EQ(check_number(1.0 / 3.0, false), "0.3333333333");
  EXPECT_EQ(check_number(-0.0, false), "0");
  EXPECT_EQ(check_number(-2.0, true), "-2");
}

}  // namespace
}  // namespace dynalist::report
