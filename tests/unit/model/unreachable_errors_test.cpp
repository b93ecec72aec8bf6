// Model errors no bad deck can show: the deck reader (or an earlier check) guarantees what these
// guard, so docs/errors.md names this file for them. Each is forced through the builders here,
// with its message and card.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "dynalist/deck/variables.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/model/comgen.hpp"
#include "unit/model/comgen_sp1.hpp"

namespace dynalist::model {
namespace {

using testing::card;

template <class F>
std::string error_of(F&& build) {
  try {
    build();
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "no error";
}

std::string comgen_error(void (*mutate)(deck::ComgenInput&, GeneratedBase&), bool car = false) {
  deck::ComgenInput cards = car ? testing::sp1_car_cards() : testing::sp1_truck_cards();
  GeneratedBase base = car ? testing::sp1_car_base() : testing::sp1_truck_base();
  mutate(cards, base);
  Diagnostics d;
  return error_of([&] { build_comgen(base, cards, d); });
}

// ---- COMGEN: the card reader reads exactly the counts of the control card ----

TEST(UnreachableModel, ComgenCardCountsMustMatchTheControlCard) {
  EXPECT_EQ(comgen_error([](deck::ComgenInput& c, GeneratedBase&) { c.u_coordinates.pop_back(); }),
            "sp1.dat:57:1: error: expected 6 nodal u-coordinate cards (NNOD), found 5");
}

TEST(UnreachableModel, ComgenNegativeElementCount) {
  EXPECT_EQ(comgen_error([](deck::ComgenInput& c, GeneratedBase&) { c.control.nmod = -1; }),
            "sp1.dat:57:6: error: NMOD must not be negative");
}

TEST(UnreachableModel, RigidBodySlaveCount) {
  EXPECT_EQ(comgen_error([](deck::ComgenInput& c, GeneratedBase&) { c.rigid_bodies[0].nenod += 1; }),
            "sp1.dat:76:11: error: rigid body 1 has NENOD = 3 but 2 slave nodes");
}

TEST(UnreachableModel, ModeShapeCount) {
  const std::string e = comgen_error([](deck::ComgenInput& c, GeneratedBase&) { c.modes[0].nenod += 1; }, true);
  EXPECT_NE(e.find(":6: error: mode 1 has NENOD = "), std::string::npos) << e;
  EXPECT_NE(e.find(" mode shape cards"), std::string::npos) << e;
}

// generated_base always gives NCON+NFREE square matrices.
TEST(UnreachableModel, GivenMatrixOfAnotherOrder) {
  EXPECT_EQ(comgen_error([](deck::ComgenInput&, GeneratedBase& b) { b.mass = Mat::Zero(3, 3); }),
            "sp1.dat:56:1: error: AMASS is 3 x 3 but NCON+NFREE = 8");
}

// ---- TRAIN: the card reader reads the car cards whenever IGEN=3 ----

GeneratedBase train_base(int n) {
  GeneratedBase b;
  b.name = 4.0;
  b.nu = n;
  b.ncon = n;
  b.loc = card(3);
  return b;
}

TEST(UnreachableModel, CarParameterCardMissing) {
  deck::TrainInput t = testing::sp1_train_truck();
  t.car = true;
  t.car_wheel_base = deck::TrainParameter{83.0, false, card(40)};
  t.car_mass = deck::TrainParameter{1700.0, false, card(41)};
  Diagnostics d;
  EXPECT_EQ(error_of([&] { build_train(train_base(14), t, d); }), "sp1.dat:3:1: error: IGEN=3 needs the car inertia card");
}

TEST(UnreachableModel, TrainCompoMatricesOfAnotherOrder) {
  GeneratedBase b = train_base(8);
  b.stiffness = Mat::Zero(3, 3);
  Diagnostics d;
  EXPECT_EQ(error_of([&] { build_train(b, testing::sp1_train_truck(), d); }),
            "sp1.dat:3:1: error: COMPO matrices must be 8 x 8 for the IGEN=2 truck model");
}

// ---- IGEN=0: values the namelist reader never produces ----

class Compo {
 public:
  Compo() : g_("COMPO", SourceLoc{"d.dat", 2, 2}) {
    set("COMNAM", 1.0).set("NU", 1).set("NFREE", 1).set("AMASS", 1.0, 1, 1).set("STIFF", 1.0, 1, 1).set("PHI", 1.0, 1, 1);
  }
  Compo& set(const std::string& name, double v, long i = 1, long j = 1) {
    const deck::VarSpec* spec = deck::find_variable(g_.group(), name);
    EXPECT_NE(spec, nullptr) << name;
    auto& arr = g_.array(*spec);
    SourceLoc loc{"d.dat", ++card_, 7};
    if (arr.elements.empty()) arr.first = loc;
    arr.elements[{i, j}] = deck::Element{v, loc};
    return *this;
  }
  std::string error(const SizeLimits& limits = {}) const {
    Diagnostics d;
    return error_of([&] { build_direct(g_, nullptr, d, limits); });
  }

 private:
  deck::GroupValues g_;
  int card_ = 2;
};

// The lexer refuses numbers beyond 1.8E308 and has no NaN or Inf literal.
TEST(UnreachableModel, NonFiniteMatrixTermAndName) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Compo().set("AMASS", nan, 1, 1).error(), "d.dat:9:7: error: AMASS(1,1) is not a finite number");
  EXPECT_EQ(Compo().set("COMNAM", nan).error(), "d.dat:9:7: error: COMNAM is not a finite number");
}

// The namelist reader truncates a real given for an integer (with a warning).
TEST(UnreachableModel, CountThatIsNotWhole) {
  EXPECT_EQ(Compo().set("NU", 1.5).error(), "d.dat:9:7: error: NU = 1.5 is not a whole number");
}

// Segment 1's check_size_limits applies the same limits first; this is the builder's own guard,
// and it follows the limits it is given (the --max-size value), not the defaults.
TEST(UnreachableModel, SizeGuardFollowsTheGivenLimits) {
  SizeLimits small;
  small.max_dimension = 3;
  EXPECT_EQ(Compo().set("NU", 4).error(small), "d.dat:9:7: error: NU = 4 exceeds the size guard of 3");
  EXPECT_EQ(Compo().set("NCON", 2).set("NFREE", 2).error(small),
            "d.dat:10:7: error: NCON+NFREE = 4 exceeds the size guard of 3");
  SizeLimits raised;
  raised.max_dimension = 4;
  EXPECT_EQ(Compo().set("NU", 4).set("NCON", 2).set("NFREE", 2).set("AMASS", 1.0, 2, 2).error(raised), "no error");
  SizeLimits defaults;
  EXPECT_EQ(Compo().set("NU", static_cast<double>(defaults.max_dimension + 1)).error(), "d.dat:9:7: error: NU = 100001 exceeds the size guard of 100000");
}

// The case driver reads $UPDATE whenever NEWDAT=1.
TEST(UnreachableModel, NewdatWithoutUpdate) {
  EXPECT_EQ(Compo().set("NEWDAT", 1).error(), "d.dat:9:7: error: NEWDAT=1 but no namelist UPDATE follows COMPO");
}

}  // namespace
}  // namespace dynalist::model
