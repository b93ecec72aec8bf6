// Sample Problem 1's components and SYN input, hand-built from the manual's Figure 9 and
// Section 6 (independent of COMGEN), shared by the synthesis and Segment 3 listing tests.
#pragma once
#include <initializer_list>
#include <utility>

#include "dynalist/solve/component_modes.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::solve::sp1 {

using model::ComponentModel;

// ---- Sample Problem 1 models, built by hand from the manual's cards ----

// Adds k * (a . p)^2 / 2 energy: k a a^T.
inline void add_element(Mat& m, const Vec& a, double k) { m += k * a * a.transpose(); }

inline ComponentModel truck(int ncon) {
  ComponentModel c;
  c.name = 2.0;
  c.nu = 8;
  c.ncon = ncon;
  c.nfree = 8 - ncon;
  c.mass = Mat::Zero(8, 8);
  c.damping = Mat::Zero(8, 8);
  c.stiffness = Mat::Zero(8, 8);
  c.phi = Mat::Identity(8, 8);
  // p: 1 y1, 2 thz1 (attachment), 3 y5, 4 thz5 (front wheelset), 5 y2, 6 thz2 (frame),
  // 7 y6, 8 thz6 (rear wheelset). Frame nodes 3 and 4 ride on node 2 at x = +-4.
  auto v = [](std::initializer_list<std::pair<int, double>> terms) {
    Vec a = Vec::Zero(8);
    for (auto [i, x] : terms) a[i - 1] += x;
    return a;
  };
  add_element(c.stiffness, v({{1, 1}, {5, -1}}), 1.75e4);
  add_element(c.damping, v({{1, 1}, {5, -1}}), 1.55e3);
  add_element(c.stiffness, v({{2, 1}, {6, -1}}), 5e6);
  add_element(c.stiffness, v({{5, 1}, {6, 4}, {3, -1}}), 5e5);
  add_element(c.stiffness, v({{6, 1}, {4, -1}}), 3e7);
  add_element(c.stiffness, v({{5, 1}, {6, -4}, {7, -1}}), 5e5);
  add_element(c.stiffness, v({{6, 1}, {8, -1}}), 3e7);
  c.mass(4, 4) = 250;
  c.mass(5, 5) = 2800;
  c.mass(2, 2) = c.mass(6, 6) = 60;
  c.mass(3, 3) = c.mass(7, 7) = 290;
  const double f = 3e6, vel = 450, l0 = 2.5, cone = .025, r0 = 1.33333333;
  for (int y : {2, 6}) {  // 0-based lateral p of each wheelset, yaw is y + 1
    c.damping(y, y) += 2 * f / vel;
    c.damping(y + 1, y + 1) += 2 * f * l0 * l0 / vel;
    c.stiffness(y, y + 1) += -2 * f;
    c.stiffness(y + 1, y) += 2 * f * cone * l0 / r0;
  }
  return c;
}

inline ComponentModel carbody() {
  ComponentModel c;
  c.name = 1.0;
  c.nu = 7;
  c.ncon = 4;
  c.nfree = 0;
  c.mass = Mat::Zero(4, 4);
  c.mass.diagonal() << 1700, 566.66667, 850, 850;
  c.mass(0, 2) = c.mass(2, 0) = 1082.25;
  c.mass(1, 3) = c.mass(3, 1) = 541.13;
  c.damping = Mat::Zero(4, 4);
  c.damping.diagonal() << 0, 0, 232.45, 929.79;
  c.stiffness = Mat::Zero(4, 4);
  c.stiffness.diagonal() << 0, 0, 158916.6, 2542665.6;
  c.phi.resize(7, 4);
  c.phi << 1, 1, 0, 0,             // u1 node 2 y
      1, 0, 1, 0,                  // u2 node 1 y
      1, -1, 0, 0,                 // u3 node 3 y
      1, .83, .26387, .509041,     // u4 node 4 y
      0, .02, -.030302, -.054082,  // u5 node 4 thz
      1, -.83, .26387, -.509041,   // u6 node 5 y
      0, .02, .030302, -.054082;   // u7 node 5 thz
  return c;
}

inline ComponentData without_modes(const ComponentModel& m) {
  ComponentData d;
  d.model = m;
  return d;
}

inline ComponentData with_all_modes(const ComponentModel& m) {
  ComponentData d;
  d.model = m;
  const ComponentModes cm = solve_component(m);
  d.modes = cm.eigen.modes;
  d.modes_computed = static_cast<int>(d.modes.eigenvalues.size());
  for (int k = 1; k <= d.modes_computed; ++k) d.mode_numbers.push_back(k);
  return d;
}

// C.D.F. holds car first (index 0), then the truck (index 1), as in Sample Problem 3.
inline SynthesisInput sp1_syn() {
  SynthesisInput in;
  in.components = {1, 0, 1};
  in.g = Mat::Zero(4, 23);
  in.g(0, 0) = 1, in.g(0, 11) = -1;
  in.g(1, 1) = 1, in.g(1, 12) = -1;
  in.g(2, 15) = 1, in.g(2, 13) = -1;
  in.g(3, 16) = 1, in.g(3, 14) = -1;
  in.kdep = {0, 1, 12, 13};
  return in;
}

}  // namespace dynalist::solve::sp1
