// build_component: the one deck-case -> component builder of Segment 1 and the sweep.
#include <gtest/gtest.h>

#include <string>

#include "dynalist/deck/deck.hpp"
#include "dynalist/model/builders.hpp"

namespace dynalist::model {
namespace {

deck::Case first_case(const std::string& text) {
  Diagnostics diags;
  return deck::parse_deck(text, "t.dat", diags).cases.at(0);
}

const std::string kTwoDof =
    " T\n $START NTYPE=1,$END\n $COMPO COMNAM=1.00,NU=2,NCON=0,NFREE=2,\n"
    " AMASS(1,1)=2.,AMASS(2,2)=3.,STIFF(1,1)=4.,STIFF(2,2)=5.,\n PHI(1,1)=1.,PHI(2,2)=1.,$END\n $START NTYPE=5,$END\n";

TEST(BuildComponent, MatricesAreTheDirectBuildersForIgen0) {
  const deck::Case c = first_case(kTwoDof);
  Diagnostics diags;
  const CaseComponent built = build_component(c, diags);
  const ComponentModel direct = build_direct(*c.group, nullptr, diags);
  EXPECT_EQ(built.model.mass, direct.mass);
  EXPECT_EQ(built.model.stiffness, direct.stiffness);
  EXPECT_EQ(built.model.phi, direct.phi);
  EXPECT_EQ(built.model.mass(1, 1), 3.0);
  EXPECT_FALSE(built.comgen.has_value());
}

// The sweep calls the same builder, so it is held to the same size guard as Segment 1.
TEST(BuildComponent, SizeGuardApplies) {
  const deck::Case c = first_case(kTwoDof);
  Diagnostics diags;
  SizeLimits small;
  small.max_dimension = 1;
  try {
    build_component(c, diags, small);
    FAIL() << "NU = 2 passed a guard of 1";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "NU = 2 exceeds the size guard of 1");
  }
}

}  // namespace
}  // namespace dynalist::model
