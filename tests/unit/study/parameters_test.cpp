// Study parameter names on Sample Problem 1, '*' selection, unknown names, setting values; the
// grid (spacing, order, fingerprint) and the plan file.
#include <gtest/gtest.h>

#include <algorithm>

#include "dynalist/core/error.hpp"
#include "dynalist/study/parameters.hpp"
#include "dynalist/study/plan.hpp"

namespace dynalist::study {
namespace {

deck::Deck sample1() {
  Diagnostics diags;
  return deck::read_deck(std::string(DYNALIST_SOURCE_DIR) + "/decks/sample1.dat", diags);
}

std::vector<std::string> names(const std::vector<Parameter>& ps) {
  std::vector<std::string> n;
  for (const auto& p : ps) n.push_back(p.name);
  return n;
}

TEST(StudyParameters, WildcardMatchesWholeNumbersOnly) {
  EXPECT_TRUE(matches("case 2 wheelset * cone", "case 2 wheelset 12 cone"));
  EXPECT_FALSE(matches("case 2 wheelset * cone", "case 2 wheelset  cone"));
  EXPECT_FALSE(matches("case 2 wheelset * cone", "case 2 wheelset 1 creep"));
  EXPECT_TRUE(matches("case 3 SYN G(*,1)", "case 3 SYN G(4,1)"));
  EXPECT_FALSE(matches("case 3 SYN G(*,1)", "case 3 SYN G(4,12)"));
  EXPECT_TRUE(matches("case 1 truck_mass", "case 1 truck_mass"));
}

TEST(StudyParameters, Sample1HasTheSweepNamesTheWheelsetFieldsAndTheNamelistElements) {
  const deck::Deck d = sample1();
  const std::vector<std::string> n = names(deck_parameters(d.cases));
  auto has = [&](const std::string& s) { return std::find(n.begin(), n.end(), s) != n.end(); };
  EXPECT_TRUE(has("case 2 spring 1 stiffness"));
  EXPECT_TRUE(has("case 2 spring 1 damping"));
  EXPECT_TRUE(has("case 2 node 2 mass Izz"));
  EXPECT_TRUE(has("case 2 wheelset 1 cone"));
  EXPECT_TRUE(has("case 2 wheelset 2 creep"));
  EXPECT_TRUE(has("case 1 COMPO AMASS(1,3)"));
  EXPECT_TRUE(has("case 3 SYN G(1,12)"));
  EXPECT_TRUE(has("case 4 SHAKE OMAX"));
  EXPECT_FALSE(has("case 1 COMPO COMNAM"));  // a component name, not a quantity
  EXPECT_FALSE(has("case 3 SYN PRENAM(1)"));
  EXPECT_FALSE(has("case 1 COMPO NU"));      // integers change the model's shape
}

TEST(StudyParameters, StarSelectsEveryWheelsetOfTheCase) {
  const deck::Deck d = sample1();
  const std::vector<Parameter> cone = resolve(d.cases, "case 2 wheelset * cone", {});
  ASSERT_EQ(cone.size(), 2u);
  std::vector<deck::Case> cases = d.cases;
  for (const auto& p : cone) apply(cases, p, 0.04);
  EXPECT_EQ(cases[1].comgen->wheelsets[0].cone_angle, 0.04);
  EXPECT_EQ(cases[1].comgen->wheelsets[1].cone_angle, 0.04);
  EXPECT_EQ(d.cases[1].comgen->wheelsets[0].cone_angle, 0.025);  // the deck itself is untouched
}

// The wheelset cards after SHAKE make the Segment 4 forces from the same four fields: a
// conicity study can move the trucks' cards and the force cards together.
TEST(StudyParameters, TheForceCardsAfterShakeAreWheelsetsToo) {
  const deck::Deck d = sample1();
  const std::vector<std::string> n = names(deck_parameters(d.cases));
  for (const char* name : {"case 4 wheelset 1 gauge", "case 4 wheelset 1 radius", "case 4 wheelset 4 cone", "case 4 wheelset 4 creep"})
    EXPECT_NE(std::find(n.begin(), n.end(), name), n.end()) << name;
  EXPECT_EQ(std::find(n.begin(), n.end(), "case 4 wheelset 5 cone"), n.end());
  const std::vector<Parameter> cone = resolve(d.cases, "case * wheelset * cone", {});
  ASSERT_EQ(cone.size(), 6u);  // the truck's two COMGEN cards and the four force cards
  std::vector<deck::Case> cases = d.cases;
  for (const auto& p : cone) apply(cases, p, 0.04);
  for (const auto& w : cases[1].comgen->wheelsets) EXPECT_EQ(w.cone_angle, 0.04);
  for (const auto& w : cases[3].wheelsets) EXPECT_EQ(w.cone_angle, 0.04);
  apply(cases, resolve(d.cases, "case 4 wheelset 2 creep", {}).at(0), 2e6);
  EXPECT_EQ(cases[3].wheelsets[1].creep, 2e6);
  EXPECT_EQ(cases[3].wheelsets[0].creep, 3e6);
  // A lag-only card (velocity and distance alone) makes no force and has nothing to vary.
  cases = d.cases;
  cases[3].wheelsets[0].lag_only = true;
  const std::vector<std::string> lagged = names(deck_parameters(cases));
  EXPECT_EQ(std::find(lagged.begin(), lagged.end(), "case 4 wheelset 1 cone"), lagged.end());
  EXPECT_NE(std::find(lagged.begin(), lagged.end(), "case 4 wheelset 2 cone"), lagged.end());
}

TEST(StudyParameters, RecordsAndNamelistElementsAreSet) {
  const deck::Deck d = sample1();
  std::vector<deck::Case> cases = d.cases;
  apply(cases, resolve(d.cases, "case 2 spring 1 stiffness", {}).at(0), 2.5e4);
  EXPECT_EQ(cases[1].comgen->springs[0].stiffness, 2.5e4);
  apply(cases, resolve(d.cases, "case 1 COMPO AMASS(1,3)", {}).at(0), 1000.0);
  EXPECT_EQ(cases[0].group->real("AMASS", 1, 3), 1000.0);
  // An element the deck does not assign, of a group the case has.
  const std::vector<Parameter> unassigned = resolve(d.cases, "case 1 COMPO STIFF(1,2)", {});
  ASSERT_EQ(unassigned.size(), 1u);
  EXPECT_EQ(unassigned[0].value, 0.0);
  apply(cases, unassigned[0], 7.0);
  EXPECT_EQ(cases[0].group->real("STIFF", 1, 2), 7.0);
}

TEST(StudyParameters, AnUnknownNameListsTheDecksNames) {
  const deck::Deck d = sample1();
  try {
    resolve(d.cases, "case 2 wheelset 3 cone", SourceLoc{"sample1.dat", 0, 0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.formatted();
    EXPECT_EQ(m.rfind("sample1.dat: error: the deck has no parameter 'case 2 wheelset 3 cone'; its parameters are:\n", 0), 0u) << m;
    EXPECT_NE(m.find("\n  case 2 wheelset 2 cone\n"), std::string::npos);
    EXPECT_NE(m.find("\n  case 2 spring 1 stiffness\n"), std::string::npos);
  }
  EXPECT_THROW(resolve(d.cases, "case 1 COMPO STIFF(1)", {}), InputError);  // STIFF is 2-D
  EXPECT_THROW(resolve(d.cases, "case 1 COMPO NU", {}), InputError);        // an integer
}

TEST(StudyGrid, AxesAreEvenOrGeometricWithBothEndsExact) {
  const Axis a = parse_axis("case 2 wheelset * cone=0.02:0.05:4");
  EXPECT_EQ(a.name, "case 2 wheelset * cone");
  const std::vector<double> v = a.values();
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0], 0.02);
  EXPECT_NEAR(v[1], 0.03, 1e-17);
  EXPECT_EQ(v[3], 0.05);
  const std::vector<double> g = parse_axis("k=1e4:1e6:3:log").values();
  EXPECT_EQ(g[0], 1e4);
  EXPECT_NEAR(g[1], 1e5, 1e-9);
  EXPECT_EQ(g[2], 1e6);
  EXPECT_EQ(parse_axis("case 3 COMPO STIFF(1,2)=1:1:1").values(), std::vector<double>{1.0});
}

TEST(StudyGrid, MalformedAxesAreInputErrors) {
  auto message = [](const std::string& text) {
    try {
      parse_axis(text);
    } catch (const InputError& e) {
      return e.formatted();
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("k=1:2"), "--vary: error: 'k=1:2' is not NAME=LO:HI:N (or NAME=LO:HI:N:log)");
  EXPECT_EQ(message("k=1:2:3:lin"), "--vary: error: 'k=1:2:3:lin' is not NAME=LO:HI:N (or NAME=LO:HI:N:log)");
  EXPECT_EQ(message("k=1:2:2.5"), "--vary: error: k: the number of points must be a whole number from 1 to 1000000");
  EXPECT_EQ(message("k=1:2:1"), "--vary: error: k: one point needs LO = HI");
  EXPECT_EQ(message("k=0:2:3:log"), "--vary: error: k: log spacing needs LO and HI of one sign, not 0");
}

TEST(StudyGrid, LastAxisFastestAndTheFingerprintFollowsTheResults) {
  Plan p;
  p.axes = {parse_axis("a=1:2:2"), parse_axis("b=10:30:3")};
  ASSERT_EQ(p.points(), 6u);
  EXPECT_EQ(p.values(0), (std::vector<double>{1, 10}));
  EXPECT_EQ(p.values(1), (std::vector<double>{1, 20}));
  EXPECT_EQ(p.values(3), (std::vector<double>{2, 10}));
  EXPECT_EQ(p.values(5), (std::vector<double>{2, 30}));
  p.chunk = 4;
  EXPECT_EQ(p.tasks(), 2u);
  const std::string f = p.fingerprint();
  Plan q = p;
  q.chunk = 1;
  EXPECT_EQ(q.fingerprint(), f);  // the chunking does not change any result
  q.tolerance = 1e-7;
  EXPECT_NE(q.fingerprint(), f);
  q = p;
  q.deck_text += " ";
  EXPECT_NE(q.fingerprint(), f);
}

TEST(StudyGrid, LookCoordinatesAreNumbersOrCommaListsInTheOrderGiven) {
  EXPECT_EQ(parse_look({"20", "10,11"}), (std::vector<int>{20, 10, 11}));
  EXPECT_EQ(parse_look({}), std::vector<int>{});
  auto message = [](const std::vector<std::string>& given) {
    try {
      parse_look(given);
    } catch (const InputError& e) {
      return e.formatted();
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({"10,x"}), "--look: error: 'x' is not a system u-coordinate number (1, 2, ... as in SHAKE's LOOK)");
  EXPECT_EQ(message({"0"}), "--look: error: '0' is not a system u-coordinate number (1, 2, ... as in SHAKE's LOOK)");
  EXPECT_EQ(message({"2.5"}), "--look: error: '2.5' is not a system u-coordinate number (1, 2, ... as in SHAKE's LOOK)");
  EXPECT_EQ(message({"10,"}), "--look: error: '' is not a system u-coordinate number (1, 2, ... as in SHAKE's LOOK)");
  EXPECT_EQ(message({"u10"}), "--look: error: 'u10' is not a system u-coordinate number (1, 2, ... as in SHAKE's LOOK)");
  EXPECT_EQ(message({"10", "11,10"}), "--look: error: u10 is given twice");
}

// A plan of one axis over a deck that ends at once.
Plan small_plan(const std::string& axis) {
  Plan p;
  p.deck_name = "d.dat";
  p.deck_text = "TITLE\n $START NTYPE=5,$END\n";
  p.axes = {parse_axis(axis)};
  p.from = 100;
  p.to = 3000;
  return p;
}

// A rerun with other RMS options must not reuse the points; a plan without them has no trace of
// them in its file or fingerprint, so study folders made without them still resume.
TEST(StudyPlan, TheFingerprintFollowsLookAndSpeed) {
  const Plan p = small_plan("a=1:2:2");
  const std::string bare = p.fingerprint();
  EXPECT_EQ(plan_json(p).find("look"), std::string::npos);
  Plan q = p;
  q.look = {10};
  q.at_speed = 300;
  const std::string with = q.fingerprint();
  EXPECT_NE(with, bare);
  q.look = {10, 11};
  const std::string two = q.fingerprint();
  EXPECT_NE(two, with);
  q.look = {11, 10};  // the column order is part of the results
  EXPECT_NE(q.fingerprint(), two);
  q.look = {10};
  q.at_speed = 310;
  EXPECT_NE(q.fingerprint(), with);
  q.at_speed = 300;
  EXPECT_EQ(q.fingerprint(), with);
  // The plan file carries them and reads back to the same plan.
  const Plan back = read_plan_json(plan_json(q), "plan.json");
  EXPECT_EQ(back.look, q.look);
  EXPECT_EQ(back.at_speed, 300);
  EXPECT_EQ(back.fingerprint(), with);
  std::string edited = plan_json(q);
  edited.replace(edited.find("300.0"), 5, "310.0");
  EXPECT_THROW(read_plan_json(edited, "plan.json"), DataFileError);
}

// The sparse system path and its mode count decide the results; a dense plan's file and
// fingerprint have no trace of them (folders made before the option existed still resume).
TEST(StudyPlan, TheFingerprintFollowsTheSystemMethod) {
  const Plan p = small_plan("a=1:2:2");
  EXPECT_EQ(plan_json(p).find("system_method"), std::string::npos);
  EXPECT_EQ(plan_json(p).find("least_damped"), std::string::npos);
  Plan q = p;
  q.least_damped = 10;
  const std::string ten = q.fingerprint();
  EXPECT_NE(ten, p.fingerprint());
  q.least_damped = 12;
  EXPECT_NE(q.fingerprint(), ten);
  q.least_damped = 10;
  const Plan back = read_plan_json(plan_json(q), "plan.json");
  EXPECT_EQ(back.least_damped, 10);
  EXPECT_EQ(back.fingerprint(), ten);
  std::string edited = plan_json(q);
  edited.replace(edited.find("\"sparse\""), 8, "\"dense\"");
  EXPECT_THROW(read_plan_json(edited, "plan.json"), DataFileError);
}

TEST(StudyPlan, TheFileReadsBackAndRejectsEdits) {
  Plan p = small_plan("a=1:2:2:log");
  p.steps = 20;
  p.chunk = 3;
  const std::string text = plan_json(p);
  const Plan back = read_plan_json(text, "plan.json");
  EXPECT_EQ(plan_json(back), text);
  std::string edited = text;
  edited.replace(edited.find("3000"), 4, "3001");
  EXPECT_THROW(read_plan_json(edited, "plan.json"), DataFileError);
  EXPECT_THROW(read_plan_json("{}", "plan.json"), DataFileError);
  EXPECT_THROW(read_plan_json("not json", "plan.json"), DataFileError);
}

}  // namespace
}  // namespace dynalist::study
