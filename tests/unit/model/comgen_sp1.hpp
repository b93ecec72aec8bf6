// Sample Problem 1's COMGEN cards (decks/sample1.dat, the manual's Figure 9 with its scan
// repaired), built as decoded records, for the model and report tests. Card numbers follow the
// SP1 deck so error locations are realistic.
#pragma once
#include <array>

#include "dynalist/deck/fixed_inputs.hpp"
#include "dynalist/model/comgen.hpp"

namespace dynalist::testing {

inline SourceLoc card(int n) { return SourceLoc{"sp1.dat", n, 1}; }

inline deck::NodeDofs node_dofs(int node, std::array<int, 6> d, int line = 0) {
  return deck::NodeDofs{node, d, card(line)};
}

// Truck 2.00: control card "6 0 1 2 6 3".
inline deck::ComgenInput sp1_truck_cards() {
  deck::ComgenInput c;
  c.control = {6, 0, 1, 2, 6, 3, card(57)};
  const double xyz[6][3] = {{0, 0, 3}, {0, 0, 2}, {4, 0, 2}, {-4, 0, 2}, {4, 0, 0}, {-4, 0, 0}};
  for (int i = 0; i < 6; ++i) c.geometry.push_back({i + 1, xyz[i][0], xyz[i][1], xyz[i][2], card(58 + i)});
  for (int i = 0; i < 6; ++i) c.constraints.push_back(node_dofs(i + 1, {1, 0, 1, 1, 1, 0}, 64 + i));
  const std::array<int, 6> p[6] = {{0, 1, 0, 0, 0, 2}, {0, 5, 0, 0, 0, 6}, {}, {}, {0, 3, 0, 0, 0, 4}, {0, 7, 0, 0, 0, 8}};
  for (int i = 0; i < 6; ++i) c.p_coordinates.push_back(node_dofs(i + 1, p[i], 70 + i));
  c.rigid_bodies.push_back({1, 2, 2, {3, 4}, card(76)});
  for (int i = 0; i < 2; ++i) c.wheelsets.push_back({5 + i, 5.0, 1.33333333, .025, 3.0E+06, 4.5E+02, false, card(77 + i)});
  c.springs = {{1, 1, 2, 0, 2, 1.75E+04, 1.55E+03, false, card(79)}, {2, 1, 2, 0, 6, 5E6, 0, false, card(80)},
               {3, 3, 5, 0, 2, 5E5, 0, false, card(81)},           {4, 3, 5, 0, 6, 3E7, 0, false, card(82)},
               {5, 4, 6, 0, 2, 5E5, 0, false, card(83)},           {6, 4, 6, 0, 6, 3E7, 0, false, card(84)}};
  c.masses = {{2, {0, 250, 0, 0, 0, 2800}, false, card(85)},
              {5, {0, 60, 0, 0, 0, 290}, false, card(86)},
              {6, {0, 60, 0, 0, 0, 290}, false, card(87)}};
  for (int i = 0; i < 6; ++i) c.u_coordinates.push_back(node_dofs(i + 1, p[i], 88 + i));
  return c;
}

inline model::GeneratedBase sp1_truck_base() {
  model::GeneratedBase b;
  b.name = 2.0;
  b.nu = 8;
  b.ncon = 8;
  b.nfree = 0;
  b.loc = card(56);
  return b;
}

// Car 1.00: 5 nodes, 4 flexible modes, AMASS coupling from COMPO.
inline deck::ComgenInput sp1_car_cards() {
  deck::ComgenInput c;
  c.control = {5, 4, 0, 0, 0, 0, card(6)};
  const double x[5] = {0, 50, -50, 41.5, -41.5}, z[5] = {6, 6, 6, 3, 3};
  for (int i = 0; i < 5; ++i) c.geometry.push_back({i + 1, x[i], 0, z[i], card(7 + i)});
  for (int i = 0; i < 5; ++i) c.constraints.push_back(node_dofs(i + 1, {1, 0, 1, 1, 1, 0}, 12 + i));
  for (int i = 0; i < 5; ++i) c.p_coordinates.push_back(node_dofs(i + 1, {}, 17 + i));
  for (int m = 0; m < 4; ++m) c.modal_p.push_back({m + 1, m + 1, card(22 + m)});
  const double mass[4] = {1700, 566.66667, 850, 850}, damp[4] = {0, 0, 232.45, 929.79},
               stiff[4] = {0, 0, 158916.6, 2542665.6};
  const double y[4][5] = {{1, 1, 1, 1, 1}, {0, 1, -1, .83, -.83}, {1, 0, 0, .26387, .26387}, {0, 0, 0, .509041, -.509041}};
  const double tz[4][5] = {{0, 0, 0, 0, 0},
                           {.02, .02, .02, .02, .02},
                           {0, -.031416, .031416, -.030302, .030302},
                           {.062832, -.062832, -.062832, -.054082, -.054082}};
  int line = 26;
  for (int m = 0; m < 4; ++m) {
    deck::FlexibleMode fm{m + 1, 5, mass[m], damp[m], stiff[m], {}, card(line++)};
    for (int i = 0; i < 5; ++i) fm.shapes.push_back({i + 1, {0, y[m][i], 0, 0, 0, tz[m][i]}, card(line++)});
    c.modes.push_back(fm);
  }
  const std::array<int, 6> u[5] = {{0, 2, 0, 0, 0, 0}, {0, 1, 0, 0, 0, 0}, {0, 3, 0, 0, 0, 0}, {0, 4, 0, 0, 0, 5},
                                   {0, 6, 0, 0, 0, 7}};
  for (int i = 0; i < 5; ++i) c.u_coordinates.push_back(node_dofs(i + 1, u[i], line++));
  return c;
}

inline model::GeneratedBase sp1_car_base() {
  model::GeneratedBase b;
  b.name = 1.0;
  b.nu = 7;
  b.ncon = 4;
  b.nfree = 0;
  b.loc = card(3);
  b.mass = Mat::Zero(4, 4);
  b.mass(0, 2) = b.mass(2, 0) = 1082.25;
  b.mass(1, 3) = b.mass(3, 1) = 541.13;
  return b;
}

// TRAIN IGEN=2 cards with SP1's truck parameters.
inline deck::TrainInput sp1_train_truck() {
  deck::TrainInput t;
  int line = 4;
  auto par = [&line](double v) { return deck::TrainParameter{v, false, card(line++)}; };
  t.truck_wheel_base = par(8.0);
  t.truck_mass = par(250);
  t.truck_inertia = par(2800);
  t.wheelset_mass = par(60);
  t.wheelset_inertia = par(290);
  t.truck_lateral_stiffness = par(1.75E+04);
  t.truck_yaw_stiffness = par(5E6);
  t.truck_lateral_damping = par(1.55E+03);
  t.truck_yaw_damping = par(0);
  t.wheelset_lateral_stiffness = par(5E5);
  t.wheelset_yaw_stiffness = par(3E7);
  t.wheelset_lateral_damping = par(0);
  t.wheelset_yaw_damping = par(0);
  t.wheelset = {0, 5.0, 1.33333333, .025, 3.0E+06, 4.5E+02, false, card(line)};
  return t;
}

}  // namespace dynalist::testing
