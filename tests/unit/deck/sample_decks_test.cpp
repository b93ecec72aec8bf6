// The five sample decks parse, and the values they give are the manual's (Section 6,
// Figure 9, with the scan's damage repaired as decks/ holds it).
#include <gtest/gtest.h>

#include "dynalist/deck/deck.hpp"

namespace dynalist::deck {
namespace {

Deck sample(int n, Diagnostics& diags) {
  return read_deck(std::string(DYNALIST_SOURCE_DIR) + "/decks/sample" + std::to_string(n) + ".dat", diags);
}

TEST(SampleDecks, AllFiveParseCleanly) {
  const std::vector<std::vector<int>> ntypes = {
      {1, 1, 3, 4, 5}, {2, 1, 3, 4, 5}, {2, 1, 2, 3, 4, 5}, {1, 5}, {1, 5}};
  for (int n = 1; n <= 5; ++n) {
    Diagnostics diags;
    const Deck d = sample(n, diags);
    EXPECT_TRUE(d.ended) << n;
    EXPECT_EQ(diags.warning_count(), 0u) << n << ": " << (diags.items().empty() ? "" : format(diags.items()[0]));
    std::vector<int> got;
    for (const Case& c : d.cases) got.push_back(c.ntype);
    EXPECT_EQ(got, ntypes[static_cast<std::size_t>(n - 1)]) << n;
    // Every card is consumed by exactly one case (the title aside).
    std::size_t consumed = 0;
    for (const Case& c : d.cases) consumed += c.cards.size();
    EXPECT_EQ(consumed + 1, d.cards.size()) << n;
  }
}

TEST(SampleDecks, SampleProblem1CarComponent) {
  Diagnostics diags;
  const Deck d = sample(1, diags);
  ASSERT_EQ(d.cases.size(), 5u);
  EXPECT_EQ(d.title, "4-DOF FLEXIBLE CAR COUPLED WITH TWO TRUCKS");
  const Case& car = d.cases[0];
  ASSERT_TRUE(car.group && car.comgen);
  EXPECT_DOUBLE_EQ(car.group->real("COMNAM"), 1.0);
  EXPECT_EQ(car.group->integer("NU"), 7);
  EXPECT_DOUBLE_EQ(car.group->real("AMASS", 1, 3), 1082.25);
  EXPECT_DOUBLE_EQ(car.group->real("AMASS", 4, 2), 541.13);
  EXPECT_EQ(car.group->loc_of("AMASS", 2, 4).card, 4);  // "Sample Problem 1, Cards 4,5"
  const ComgenInput& g = *car.comgen;
  EXPECT_EQ(g.control.nnod, 5);
  EXPECT_EQ(g.control.nmod, 4);
  ASSERT_EQ(g.geometry.size(), 5u);
  EXPECT_DOUBLE_EQ(g.geometry[3].x, 41.5);
  EXPECT_DOUBLE_EQ(g.geometry[4].z, 3.0);
  ASSERT_EQ(g.modes.size(), 4u);
  EXPECT_DOUBLE_EQ(g.modes[1].mass, 566.66667);
  EXPECT_DOUBLE_EQ(g.modes[2].stiffness, 158916.6);
  EXPECT_DOUBLE_EQ(g.modes[3].damping, 929.79);
  for (const FlexibleMode& m : g.modes) EXPECT_EQ(m.shapes.size(), 5u);
  EXPECT_DOUBLE_EQ(g.modes[3].shapes[4].value[1], -0.509041);
  EXPECT_DOUBLE_EQ(g.modes[3].shapes[4].value[5], -0.054082);
  EXPECT_DOUBLE_EQ(g.modes[2].shapes[1].value[5], -0.031416);
  ASSERT_EQ(g.u_coordinates.size(), 5u);
  EXPECT_EQ(g.u_coordinates[0].dof[1], 2);  // node 1 y -> u2
  EXPECT_EQ(g.u_coordinates[4].dof[5], 7);  // node 5 theta-z -> u7
  EXPECT_EQ(g.u_coordinates[4].loc.card, 54);
}

TEST(SampleDecks, SampleProblem1TruckSystemAndResponse) {
  Diagnostics diags;
  const Deck d = sample(1, diags);
  const Case& truck = d.cases[1];
  EXPECT_EQ(truck.loc.card, 55);  // Section 6.1.2 card numbers
  EXPECT_EQ(truck.start.integer("NEWTAP"), 1);
  ASSERT_TRUE(truck.comgen);
  const ComgenInput& g = *truck.comgen;
  EXPECT_EQ(g.control.loc.card, 57);
  EXPECT_DOUBLE_EQ(g.geometry[5].x, -4.0);
  ASSERT_EQ(g.rigid_bodies.size(), 1u);
  EXPECT_EQ(g.rigid_bodies[0].master, 2);
  EXPECT_EQ(g.rigid_bodies[0].slaves, (std::vector<int>{3, 4}));
  ASSERT_EQ(g.wheelsets.size(), 2u);
  EXPECT_EQ(g.wheelsets[1].node, 6);
  EXPECT_DOUBLE_EQ(g.wheelsets[0].radius, 1.33333333);
  EXPECT_DOUBLE_EQ(g.wheelsets[0].cone_angle, 0.025);
  EXPECT_DOUBLE_EQ(g.wheelsets[0].creep, 3.0e6);
  EXPECT_DOUBLE_EQ(g.wheelsets[0].velocity, 450.0);
  ASSERT_EQ(g.springs.size(), 6u);
  EXPECT_EQ(g.springs[0].loc.card, 79);
  EXPECT_DOUBLE_EQ(g.springs[0].stiffness, 1.75e4);
  EXPECT_DOUBLE_EQ(g.springs[0].damping, 1.55e3);
  EXPECT_DOUBLE_EQ(g.springs[1].stiffness, 5e6);
  EXPECT_DOUBLE_EQ(g.springs[2].stiffness, 5e5);
  EXPECT_DOUBLE_EQ(g.springs[5].stiffness, 3e7);
  EXPECT_EQ(g.springs[4].n1, 4);
  EXPECT_EQ(g.springs[4].n2, 6);
  EXPECT_EQ(g.springs[5].ndir, 6);
  for (const SpringDamper& s : g.springs) EXPECT_FALSE(s.update);
  ASSERT_EQ(g.masses.size(), 3u);
  EXPECT_DOUBLE_EQ(g.masses[0].value[1], 250.0);
  EXPECT_DOUBLE_EQ(g.masses[0].value[5], 2800.0);
  EXPECT_DOUBLE_EQ(g.masses[1].value[1], 60.0);
  EXPECT_DOUBLE_EQ(g.masses[2].value[5], 290.0);
  EXPECT_EQ(g.p_coordinates[5].dof[5], 8);
  EXPECT_EQ(g.u_coordinates[5].loc.card, 93);

  const Case& syn = d.cases[2];
  EXPECT_EQ(syn.loc.card, 94);
  EXPECT_EQ(syn.group->vector("PRENAM", 3), (Vec(3) << 2, 1, 2).finished());
  Mat gm = syn.group->matrix("G", 4, 23);
  EXPECT_EQ(gm.sum(), 0.0);
  EXPECT_EQ(gm(0, 11), -1.0);
  EXPECT_EQ(gm(3, 16), 1.0);
  EXPECT_EQ(syn.group->vector("KDEP", 4), (Vec(4) << 1, 2, 13, 14).finished());

  const Case& shake = d.cases[3];
  EXPECT_EQ(shake.start.integer("IPLOT"), 1);
  EXPECT_DOUBLE_EQ(shake.start.real("SIZE"), 10.0);
  EXPECT_EQ(shake.start.integer("NEWTAP"), 1);  // START persists
  EXPECT_EQ(shake.group->vector("LOOK", 3), (Vec(3) << 10, 11, 20).finished());
  EXPECT_DOUBLE_EQ(shake.group->real("WAVE", 2), 0.02);
  EXPECT_DOUBLE_EQ(shake.group->real("TIME", 3), 0.2);
  ASSERT_EQ(shake.wheelsets.size(), 4u);
  const int u[] = {4, 8, 19, 23};
  const double dist[] = {0, 8, 83, 91};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(shake.wheelsets[k].u, u[k]);
    EXPECT_DOUBLE_EQ(shake.wheelsets[k].distance, dist[k]);
    EXPECT_DOUBLE_EQ(shake.wheelsets[k].gauge, 5.0);
    EXPECT_FALSE(shake.wheelsets[k].lag_only);
    EXPECT_EQ(shake.wheelsets[k].loc.card, 102 + static_cast<int>(k));
  }
  EXPECT_EQ(d.cases[4].loc.card, 106);
  EXPECT_EQ(d.cards.size(), 106u);
}

TEST(SampleDecks, SampleProblem4Figure9) {
  Diagnostics diags;
  const Deck d = sample(4, diags);
  const GroupValues& c = *d.cases.at(0).group;
  EXPECT_EQ(d.cases[0].start.integer("INOVEC"), 1);
  EXPECT_EQ(d.cases[0].start.integer("IMATX"), 1);
  Mat phi(7, 4);
  phi << 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -1, 1, 0, 0, 0, -1, 1, 0, 0, 0, -1, 1;
  EXPECT_EQ(c.matrix("PHI", 7, 4), phi);
  // Upper triangles (ISYMC=ISYMK=1); mirrored they give K = tridiag(-1,2,-1) with K(4,4)=1.
  Mat k = c.matrix("STIFF", 4, 4);
  Mat upper(4, 4);
  upper << 2, -1, 0, 0, 0, 2, -1, 0, 0, 0, 2, -1, 0, 0, 0, 1;
  EXPECT_EQ(k, upper);
  Mat full = k + k.transpose();
  full.diagonal() = k.diagonal();
  // A chain of unit springs: every row sums to zero except the grounded first one.
  EXPECT_EQ(full.rowwise().sum(), (Vec(4) << 1, 0, 0, 0).finished());
  Mat cm = c.matrix("DAMP", 4, 4);
  EXPECT_DOUBLE_EQ(cm(0, 1), -0.01);
  EXPECT_DOUBLE_EQ(cm(1, 1), 0.02);
  EXPECT_DOUBLE_EQ(cm(3, 3), 0.01);
  EXPECT_EQ(c.matrix("AMASS", 4, 4).diagonal(), (Vec(4) << 1, 1, 0.5, 0.3).finished());
  EXPECT_FALSE(d.cases[0].update);
}

TEST(SampleDecks, SampleProblem5UpdateAndOverwrite) {
  Diagnostics diags;
  const Deck d = sample(5, diags);
  const Case& c = d.cases.at(0);
  EXPECT_DOUBLE_EQ(c.group->real("COMNAM"), 2.0);
  EXPECT_DOUBLE_EQ(c.group->real("AMASS", 4, 4), 0.3);
  ASSERT_TRUE(c.update);
  EXPECT_DOUBLE_EQ(c.update->real("AMASS", 4, 4), 0.5);
  EXPECT_EQ(c.update->arrays().size(), 1u);
}

TEST(SampleDecks, SampleProblems2And3) {
  Diagnostics diags;
  const Deck d2 = sample(2, diags);
  EXPECT_DOUBLE_EQ(d2.cases.at(0).group->real("DELETE"), 2.0);
  const ComgenInput& t = *d2.cases.at(1).comgen;
  EXPECT_TRUE(t.springs[0].update);
  EXPECT_DOUBLE_EQ(t.springs[0].stiffness, 2.75e4);
  EXPECT_FALSE(t.springs[3].update);
  EXPECT_TRUE(t.masses[0].update);
  EXPECT_DOUBLE_EQ(t.masses[0].value[5], 2000.0);
  const Deck d3 = sample(3, diags);
  EXPECT_EQ(d3.cases.at(1).group->integer("NFREE"), 6);
  const GroupValues& e = *d3.cases.at(2).group;
  EXPECT_EQ(e.vector("NMODE2", 2), (Vec(2) << 0, 8).finished());
  EXPECT_EQ(e.integer("MODES", 8, 2), 8);
  const GroupValues& s = *d3.cases.at(4).group;
  EXPECT_DOUBLE_EQ(s.real("AMP", 2), 9e-9);
  EXPECT_DOUBLE_EQ(s.real("FLIM"), 10.0);
  EXPECT_EQ(s.integer("NFOUR"), 0);
}

}  // namespace
}  // namespace dynalist::deck
