// IGEN=0 builder: COMPO values -> matrices, symmetry mirroring, UPDATE, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynalist/deck/variables.hpp"
#include "dynalist/model/builders.hpp"

using namespace dynalist;
using deck::GroupValues;

namespace {

// Builds a group the way the parser would: each element with its own card number.
class GroupBuilder {
 public:
  explicit GroupBuilder(const std::string& group) : g_(group, SourceLoc{"deck", 1, 2}) {}
  GroupBuilder& set(const std::string& name, double v, long i = 1, long j = 1) {
    const deck::VarSpec* spec = deck::find_variable(g_.group(), name);
    EXPECT_NE(spec, nullptr) << name;
    auto& arr = g_.array(*spec);
    SourceLoc loc{"deck", ++card_, 3};
    if (arr.elements.empty()) arr.first = loc;
    arr.elements[{i, j}] = deck::Element{v, loc};
    return *this;
  }
  const GroupValues& get() const { return g_; }

 private:
  GroupValues g_;
  int card_ = 1;
};

// Sample Problem 4 (Figure 9), exactly as its cards give it.
GroupBuilder sample_problem_4() {
  GroupBuilder b("COMPO");
  b.set("COMNAM", 1.0).set("IGEN", 0).set("NU", 7).set("NCON", 0).set("NFREE", 4);
  b.set("PHI", 1, 1, 1).set("PHI", 1, 2, 2).set("PHI", 1, 3, 3).set("PHI", 1, 4, 4);
  b.set("PHI", -1, 5, 1).set("PHI", 1, 5, 2).set("PHI", -1, 6, 2).set("PHI", 1, 6, 3).set("PHI", -1, 7, 3);
  b.set("PHI", 1, 7, 4);
  b.set("ISYMC", 1).set("ISYMK", 1);
  b.set("AMASS", 1, 1, 1).set("AMASS", 1, 2, 2).set("AMASS", .5, 3, 3).set("AMASS", .3, 4, 4);
  b.set("DAMP", .03, 1, 1).set("DAMP", -.01, 1, 2).set("DAMP", .02, 2, 2).set("DAMP", -.01, 2, 3);
  b.set("DAMP", .02, 3, 3).set("DAMP", -.01, 3, 4).set("DAMP", .01, 4, 4);
  b.set("STIFF", 2, 1, 1).set("STIFF", -1, 1, 2).set("STIFF", 2, 2, 2).set("STIFF", -1, 2, 3);
  b.set("STIFF", 2, 3, 3).set("STIFF", -1, 3, 4).set("STIFF", 1, 4, 4);
  return b;
}

}  // namespace

TEST(BuildDirect, SampleProblem4MatchesFigure9) {
  Diagnostics diags;
  model::ComponentModel c = model::build_direct(sample_problem_4().get(), nullptr, diags);
  EXPECT_EQ(diags.warning_count(), 0u);
  EXPECT_DOUBLE_EQ(c.name, 1.0);
  EXPECT_EQ(c.nu, 7);
  EXPECT_EQ(c.ncon, 0);
  EXPECT_EQ(c.nfree, 4);
  // K = tridiag(-1, 2, -1) with K(4,4) = 1: the unit spring chain fixed at one end.
  Mat k_expected(4, 4);
  k_expected << 2, -1, 0, 0, -1, 2, -1, 0, 0, -1, 2, -1, 0, 0, -1, 1;
  EXPECT_EQ(c.stiffness, k_expected);
  EXPECT_EQ(c.damping, c.damping.transpose());
  EXPECT_DOUBLE_EQ(c.damping(1, 0), -.01);
  EXPECT_DOUBLE_EQ(c.damping(3, 2), -.01);
  Mat m_expected = Vec((Vec(4) << 1, 1, .5, .3).finished()).asDiagonal();
  EXPECT_EQ(c.mass, m_expected);
  // Figure 9: rows 5-7 are relative displacements p2-p1, p3-p2, p4-p3.
  Mat phi(7, 4);
  phi << 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -1, 1, 0, 0, 0, -1, 1, 0, 0, 0, -1, 1;
  EXPECT_EQ(c.phi, phi);
  EXPECT_TRUE(c.updates.empty());
}

TEST(BuildDirect, SampleProblem5UpdateRecordsTheChangedMass) {
  GroupBuilder compo = sample_problem_4();
  compo.set("NEWDAT", 1).set("COMNAM", 2.0);
  GroupBuilder update("UPDATE");
  update.set("AMASS", 0.5, 4, 4);
  Diagnostics diags;
  model::ComponentModel c = model::build_direct(compo.get(), &update.get(), diags);
  EXPECT_DOUBLE_EQ(c.name, 2.0);
  EXPECT_DOUBLE_EQ(c.mass(3, 3), 0.5);
  ASSERT_EQ(c.updates.size(), 1u);
  EXPECT_EQ(c.updates[0].matrix, 'M');
  EXPECT_EQ(c.updates[0].row, 4);
  EXPECT_EQ(c.updates[0].col, 4);
  EXPECT_DOUBLE_EQ(c.updates[0].old_value, 0.3);
  EXPECT_DOUBLE_EQ(c.updates[0].new_value, 0.5);
}

TEST(BuildDirect, SymmetricUpdateIsMirroredAndBothTermsRecorded) {
  GroupBuilder compo = sample_problem_4();
  compo.set("NEWDAT", 1);
  GroupBuilder update("UPDATE");
  update.set("STIFF", -3, 1, 2);
  Diagnostics diags;
  model::ComponentModel c = model::build_direct(compo.get(), &update.get(), diags);
  EXPECT_DOUBLE_EQ(c.stiffness(0, 1), -3);
  EXPECT_DOUBLE_EQ(c.stiffness(1, 0), -3);
  ASSERT_EQ(c.updates.size(), 2u);
  EXPECT_DOUBLE_EQ(c.updates[1].old_value, -1);
}

TEST(BuildDirect, LowerTriangleTermWithSymmetryFlagWarnsAndIsIgnored) {
  GroupBuilder compo = sample_problem_4();
  compo.set("STIFF", -7, 2, 1);  // lower triangle, ISYMK=1
  Diagnostics diags;
  model::ComponentModel c = model::build_direct(compo.get(), nullptr, diags);
  ASSERT_EQ(diags.warning_count(), 1u);
  EXPECT_NE(diags.items()[0].message.find("STIFF(2,1)"), std::string::npos);
  EXPECT_GT(diags.items()[0].loc.card, 1);
  EXPECT_DOUBLE_EQ(c.stiffness(1, 0), -1);
}

TEST(BuildDirect, NonSymmetricMatrixIsKeptAsGiven) {
  GroupBuilder compo("COMPO");
  compo.set("NU", 2).set("NFREE", 2).set("STIFF", 5, 1, 2).set("STIFF", -4, 2, 1);
  Diagnostics diags;
  model::ComponentModel c = model::build_direct(compo.get(), nullptr, diags);
  EXPECT_DOUBLE_EQ(c.stiffness(0, 1), 5);
  EXPECT_DOUBLE_EQ(c.stiffness(1, 0), -4);
}

TEST(BuildDirect, ElementBeyondOrderIsAnErrorAtItsCard) {
  GroupBuilder compo = sample_problem_4();
  compo.set("AMASS", 1, 5, 1);
  Diagnostics diags;
  try {
    model::build_direct(compo.get(), nullptr, diags);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("AMASS(5,1)"), std::string::npos) << e.what();
    EXPECT_EQ(e.loc().card, 1 + 36);  // the 36th element set
  }
}

TEST(BuildDirect, PhiRowBeyondNuIsAnError) {
  GroupBuilder compo = sample_problem_4();
  compo.set("PHI", 1, 8, 1);
  Diagnostics diags;
  EXPECT_THROW(model::build_direct(compo.get(), nullptr, diags), InputError);
}

TEST(BuildDirect, UpdateOutsideTheMatrixIsAnError) {
  GroupBuilder compo = sample_problem_4();
  compo.set("NEWDAT", 1);
  GroupBuilder update("UPDATE");
  update.set("DAMP", 1, 1, 9);
  Diagnostics diags;
  EXPECT_THROW(model::build_direct(compo.get(), &update.get(), diags), InputError);
}

TEST(BuildDirect, InvalidSizesAreErrors) {
  Diagnostics diags;
  GroupBuilder no_dof("COMPO");
  no_dof.set("NU", 1);
  EXPECT_THROW(model::build_direct(no_dof.get(), nullptr, diags), InputError);
  GroupBuilder no_u("COMPO");
  no_u.set("NFREE", 1);
  EXPECT_THROW(model::build_direct(no_u.get(), nullptr, diags), InputError);
  GroupBuilder negative("COMPO");
  negative.set("NU", 1).set("NFREE", 2).set("NCON", -1);
  EXPECT_THROW(model::build_direct(negative.get(), nullptr, diags), InputError);
}

TEST(BuildDirect, NonFiniteValueIsAnErrorAtItsCard) {
  GroupBuilder compo = sample_problem_4();
  compo.set("DAMP", std::numeric_limits<double>::infinity(), 2, 2);
  Diagnostics diags;
  try {
    model::build_direct(compo.get(), nullptr, diags);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("DAMP(2,2)"), std::string::npos) << e.what();
  }
}

// COMNAM must fit F6.2 (-99.99 .. 999.99) with at most two decimals; its edges and names typed
// with two decimals (whose binary values are not exact) pass.
TEST(ReadComponentName, F62RangeAndTwoDecimals) {
  auto error_of = [](double name) -> std::string {
    GroupBuilder compo("COMPO");
    compo.set("COMNAM", name);
    try {
      model::read_component_name(compo.get());
    } catch (const InputError& e) {
      return e.formatted();
    }
    return "no error";
  };
  for (double ok : {1.0, 2.0, 0.0, -0.0, 999.99, -99.99, 0.07, 1.23, 12.35, 0.01, -0.01, 100.1})
    EXPECT_EQ(error_of(ok), "no error") << ok;
  EXPECT_EQ(error_of(1e300),
            "deck:2:3: error: COMNAM = 1e+300 is outside the component name format F6.2 (-99.99 to 999.99): it would print "
            "as ******");
  EXPECT_EQ(error_of(999.995),
            "deck:2:3: error: COMNAM = 999.995 is outside the component name format F6.2 (-99.99 to 999.99): it would print "
            "as ******");
  EXPECT_EQ(error_of(-99.996),
            "deck:2:3: error: COMNAM = -99.996 is outside the component name format F6.2 (-99.99 to 999.99): it would print "
            "as ******");
  EXPECT_EQ(error_of(1000), "deck:2:3: error: COMNAM = 1000 is outside the component name format F6.2 (-99.99 to 999.99): it would print as ******");
  EXPECT_EQ(error_of(1.004),
            "deck:2:3: error: COMNAM = 1.004 has more than two decimals: it prints as 1.00 (F6.2), and names are told apart "
            "by those two decimals");
  EXPECT_EQ(error_of(1e-300),
            "deck:2:3: error: COMNAM = 1e-300 has more than two decimals: it prints as 0.00 (F6.2), and names are told apart "
            "by those two decimals");
  // One unit in the last place off a two-decimal value is the rounding of reading it: the name 1.00.
  EXPECT_EQ(error_of(std::nextafter(1.0, 2.0)), "no error");
  EXPECT_EQ(error_of(1.0 + 1e-12),
            "deck:2:3: error: COMNAM = 1.000000000001 has more than two decimals: it prints as 1.00 (F6.2), and names are "
            "told apart by those two decimals");
  EXPECT_EQ(error_of(std::numeric_limits<double>::quiet_NaN()), "deck:2:3: error: COMNAM is not a finite number");
}

TEST(BuildDirect, NewdatWithoutUpdateIsAnError) {
  GroupBuilder compo = sample_problem_4();
  compo.set("NEWDAT", 1);
  Diagnostics diags;
  EXPECT_THROW(model::build_direct(compo.get(), nullptr, diags), InputError);
}
