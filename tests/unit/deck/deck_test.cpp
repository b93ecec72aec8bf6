// The case driver: START persistence, group pairing, TRAIN and COMGEN card consumption.
#include <gtest/gtest.h>

#include <cstdio>

#include "dynalist/deck/deck.hpp"

namespace dynalist::deck {
namespace {

std::string f15(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%15g", v);
  return b;
}

TEST(Deck, StartPersistsOtherGroupsStartFromDefaults) {
  Diagnostics diags;
  const Deck d = parse_deck(" T\n $START NTYPE=3,IFOUT=1,$END\n $SYN NCOMP=1,$END\n"
                            " $START NTYPE=3,$END\n $SYN NROWG=2,$END\n $START NTYPE=5,$END\n",
                            "x.dat", diags);
  ASSERT_EQ(d.cases.size(), 3u);
  EXPECT_EQ(d.cases[1].start.integer("IFOUT"), 1);
  EXPECT_FALSE(d.cases[1].start_given.has("IFOUT"));
  EXPECT_EQ(d.cases[1].start.loc_of("IFOUT").card, 2);
  EXPECT_EQ(d.cases[1].group->integer("NCOMP"), 0);
  EXPECT_EQ(d.cases[1].group->integer("NROWG"), 2);
  EXPECT_EQ(d.cases[1].cards, (std::vector<int>{4, 5}));
  EXPECT_EQ(diags.warning_count(), 0u);
}

TEST(Deck, NoNtype5IsAWarningAndBlankCardsAreSkipped) {
  Diagnostics diags;
  const Deck d = parse_deck("TITLE IN COLUMN 1\n\n $START NTYPE=2,$END\n $EDIT DELETE=1.00,$END\n", "x.dat", diags);
  EXPECT_FALSE(d.ended);
  EXPECT_EQ(d.title, "TITLE IN COLUMN 1");
  std::vector<std::string> w;
  for (const auto& i : diags.items()) w.push_back(format(i));
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0], "x.dat:1:1: warning: column 1 should be blank (the 1976 reader skipped it); read anyway");
  EXPECT_EQ(w[1], "x.dat:2: warning: blank card ignored");
  EXPECT_EQ(w[2], "x.dat:4:2: warning: namelist $EDIT read as $EDITT (the group's name in Section 3.2)");
  EXPECT_EQ(w[3], "x.dat:4: warning: deck ends without $START NTYPE=5,$END");
  EXPECT_DOUBLE_EQ(d.cases.at(0).group->real("DELETE"), 1.0);
}

// A TRAIN deck (IGEN=2 or 3): parameter card k holds 10 k, the second an update code in
// `update_column` (80 is the card's update field).
std::string train_deck(int igen, int update_column) {
  std::string text = " T\n $START NTYPE=1,$END\n $COMPO COMNAM=3.00,IGEN=" + std::to_string(igen) + ",$END\n";
  const int params = igen == 3 ? 16 : 13;
  for (int k = 1; k <= params; ++k) {
    std::string c = f15(k * 10.0);
    c.resize(static_cast<std::size_t>(update_column - 1), ' ');
    c += k == 2 ? "1" : " ";
    text += c + "\n";
  }
  return text + "            5.01.33333333      .025   3.0E+06   4.5E+02\n $START NTYPE=5,$END\n";
}

TEST(Deck, TrainTruckAndCarCardOrder) {
  for (int igen = 2; igen <= 3; ++igen) {
    const std::string text = train_deck(igen, 80);
    const int params = igen == 3 ? 16 : 13;
    Diagnostics diags;
    const Deck d = parse_deck(text, "x.dat", diags);
    const TrainInput& t = *d.cases.at(0).train;
    EXPECT_EQ(t.car, igen == 3);
    if (igen == 3) {
      EXPECT_DOUBLE_EQ(t.car_wheel_base->value, 10);
      EXPECT_DOUBLE_EQ(t.truck_wheel_base.value, 20);
      EXPECT_TRUE(t.truck_wheel_base.update);
      EXPECT_DOUBLE_EQ(t.car_inertia->value, 40);
      EXPECT_DOUBLE_EQ(t.truck_mass.value, 50);
    } else {
      EXPECT_FALSE(t.car_mass.has_value());
      EXPECT_DOUBLE_EQ(t.truck_wheel_base.value, 10);
      EXPECT_DOUBLE_EQ(t.truck_mass.value, 20);
      EXPECT_TRUE(t.truck_mass.update);
    }
    EXPECT_DOUBLE_EQ(t.wheelset_yaw_damping.value, params * 10.0);
    EXPECT_DOUBLE_EQ(t.wheelset.radius, 1.33333333);
    EXPECT_DOUBLE_EQ(t.wheelset.velocity, 450.0);
    EXPECT_EQ(t.wheelset.loc.card, 4 + params);
    EXPECT_TRUE(d.ended);
  }
}

// The readers of the fixed-format cards give their cards' warnings: an update code punched in
// column 79 of a TRAIN parameter card is outside its fields (F15.0,64X,I1) and is no update.
TEST(Deck, FixedFormatCardsWarnOfTextOutsideTheirFields) {
  Diagnostics diags;
  const Deck d = parse_deck(train_deck(2, 79), "x.dat", diags);
  EXPECT_FALSE(d.cases.at(0).train->truck_mass.update);
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(format(diags.items()[0]),
            "x.dat:5:79: warning: TRAIN truck mass card: '1' in column 79 is ignored: columns 16-79 are not read");
}

TEST(Deck, RigidBodyWithMoreThan13SlavesContinues) {
  std::string text = " T\n $START NTYPE=1,$END\n $COMPO COMNAM=1.00,IGEN=1,$END\n";
  text += "    0    0    1    0    0    0\n";
  text += "    1    1   15";
  for (int s = 2; s <= 14; ++s) text += (s < 10 ? "    " : "   ") + std::to_string(s);
  text += "\n   15   16\n $START NTYPE=5,$END\n";
  Diagnostics diags;
  const Deck d = parse_deck(text, "x.dat", diags);
  const RigidBody& r = d.cases.at(0).comgen->rigid_bodies.at(0);
  ASSERT_EQ(r.slaves.size(), 15u);
  EXPECT_EQ(r.slaves.front(), 2);
  EXPECT_EQ(r.slaves[12], 14);
  EXPECT_EQ(r.slaves[13], 15);
  EXPECT_EQ(r.slaves[14], 16);
  EXPECT_TRUE(d.ended);
}

TEST(Deck, LagOnlyWheelsetCard) {
  Diagnostics diags;
  const Deck d = parse_deck(" T\n $START NTYPE=4,$END\n $SHAKE NWHEEL=1,$END\n"
                            "   12" + std::string(40, ' ') + "      450.       20.\n $START NTYPE=5,$END\n",
                            "x.dat", diags);
  const WheelsetForceCard& w = d.cases.at(0).wheelsets.at(0);
  EXPECT_TRUE(w.lag_only);
  EXPECT_EQ(w.u, 12);
  EXPECT_DOUBLE_EQ(w.velocity, 450.0);
  EXPECT_DOUBLE_EQ(w.distance, 20.0);
}

}  // namespace
}  // namespace dynalist::deck
