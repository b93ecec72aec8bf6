// COMGEN against Appendix C (Sample Problem 1) and element closed forms (Figure 5 situations).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "dynalist/deck/variables.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/model/comgen.hpp"
#include "unit/model/comgen_sp1.hpp"

namespace dynalist::model {
namespace {

using testing::card;
using testing::node_dofs;

// The value as Appendix C's 1PE10.3 shows it, e.g. "1.550E+03".
std::string printed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3E", v);
  return buf;
}

ComgenResult truck() {
  Diagnostics d;
  return build_comgen(testing::sp1_truck_base(), testing::sp1_truck_cards(), d);
}

TEST(ComgenSp1Truck, AppendixCDampingAndStiffness) {
  const ComponentModel m = truck().model;
  ASSERT_EQ(m.damping.rows(), 8);
  EXPECT_EQ(printed(m.damping(0, 0)), "1.550E+03");
  EXPECT_EQ(printed(m.damping(0, 4)), "-1.550E+03");
  EXPECT_EQ(printed(m.damping(2, 2)), "1.333E+04");
  EXPECT_EQ(printed(m.damping(6, 6)), "1.333E+04");
  EXPECT_EQ(printed(m.damping(3, 3)), "8.333E+04");
  EXPECT_EQ(printed(m.damping(7, 7)), "8.333E+04");
  EXPECT_EQ(printed(m.stiffness(2, 3)), "-6.000E+06");
  EXPECT_EQ(printed(m.stiffness(3, 2)), "2.813E+05");
  EXPECT_EQ(printed(m.stiffness(2, 4)), "-5.000E+05");
  EXPECT_EQ(printed(m.stiffness(2, 5)), "-2.000E+06");
}

TEST(ComgenSp1Truck, FrameTermsFromRigidBodyLeverArms) {
  const ComponentModel m = truck().model;
  // Frame lateral: secondary 1.75E4 + two primaries 5E5. Frame yaw: secondary 5E6, two primary
  // yaw 3E7 and the primary laterals at 4 ft: 2 * 5E5 * 16.
  EXPECT_DOUBLE_EQ(m.stiffness(4, 4), 1.75E4 + 2 * 5E5);
  EXPECT_DOUBLE_EQ(m.stiffness(5, 5), 5E6 + 2 * 3E7 + 2 * 5E5 * 16);
  EXPECT_DOUBLE_EQ(m.stiffness(4, 5), 0.0);  // the two lever arms cancel
  EXPECT_DOUBLE_EQ(m.stiffness(6, 5), 5E5 * 4);  // rear wheelset y against frame yaw: -k * (-4)
  // The symmetric part (springs only) is symmetric; the creep part is not.
  const Mat creep_free = m.stiffness - m.stiffness.transpose();
  EXPECT_NEAR(creep_free(2, 3), -6E6 - 281250.0, 1e-3);
  EXPECT_DOUBLE_EQ(m.mass(4, 4), 250);
  EXPECT_DOUBLE_EQ(m.mass(5, 5), 2800);
  EXPECT_DOUBLE_EQ(m.mass(2, 2), 60);
  EXPECT_DOUBLE_EQ(m.mass(7, 7), 290);
  EXPECT_DOUBLE_EQ(m.mass(0, 0), 0.0);  // the attachment point is massless
  EXPECT_TRUE(m.phi.isApprox(Mat::Identity(8, 8)));
}

TEST(ComgenSp1Truck, SpringFramesAreGlobalAxes) {
  const ComgenResult r = truck();
  ASSERT_EQ(r.spring_frames.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_FALSE(r.spring_frames[i].local);
    EXPECT_EQ(r.spring_frames[i].element, static_cast<int>(i) + 1);
    // Odd elements act in global y, even ones about global z.
    EXPECT_DOUBLE_EQ(r.spring_frames[i].cosines[i % 2 == 0 ? 1 : 2], 1.0);
  }
}

TEST(ComgenSp1Car, ModalMatricesAndCoupling) {
  Diagnostics d;
  const ComponentModel m = build_comgen(testing::sp1_car_base(), testing::sp1_car_cards(), d).model;
  ASSERT_EQ(m.n(), 4);
  EXPECT_EQ(printed(m.mass(0, 0)), "1.700E+03");
  EXPECT_EQ(printed(m.mass(1, 1)), "5.667E+02");
  EXPECT_EQ(printed(m.mass(0, 2)), "1.082E+03");
  EXPECT_EQ(printed(m.mass(3, 1)), "5.411E+02");
  EXPECT_DOUBLE_EQ(m.mass(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(m.damping(2, 2), 232.45);
  EXPECT_DOUBLE_EQ(m.damping(3, 3), 929.79);
  EXPECT_DOUBLE_EQ(m.stiffness(2, 2), 158916.6);
  EXPECT_DOUBLE_EQ(m.stiffness(3, 3), 2542665.6);
  EXPECT_EQ(d.warning_count(), 0u);  // every free DOF is on the flexible body
}

TEST(ComgenSp1Car, PhiRowsAreModeShapes) {
  Diagnostics d;
  const Mat phi = build_comgen(testing::sp1_car_base(), testing::sp1_car_cards(), d).model.phi;
  ASSERT_EQ(phi.rows(), 7);
  // Appendix C's PHI: u1 = node 2 y, u4/u5 = node 4 y/theta-z, u7 = node 5 theta-z.
  Eigen::RowVector4d u1(1, 1, 0, 0), u4(1, .83, .26387, .509041), u5(0, .02, -.030302, -.054082),
      u7(0, .02, .030302, -.054082), u2(1, 0, 1, 0);
  EXPECT_TRUE(phi.row(0).isApprox(u1));
  EXPECT_TRUE(phi.row(1).isApprox(u2));
  EXPECT_TRUE(phi.row(3).isApprox(u4));
  EXPECT_TRUE(phi.row(4).isApprox(u5));
  EXPECT_TRUE(phi.row(6).isApprox(u7));
}

// ---- element closed forms on small hand-made models ----

deck::ComgenInput empty_model(int nnod) {
  deck::ComgenInput c;
  c.control = {nnod, 0, 0, 0, 0, 0, card(4)};
  return c;
}
GeneratedBase base(int nu, int ncon, int nfree) {
  GeneratedBase b;
  b.name = 3.0;
  b.nu = nu;
  b.ncon = ncon;
  b.nfree = nfree;
  b.loc = card(3);
  return b;
}
void add_node(deck::ComgenInput& c, int node, double x, double y, double z, std::array<int, 6> fixed,
              std::array<int, 6> p, std::array<int, 6> u = {}) {
  c.geometry.push_back({node, x, y, z, card(10 + node)});
  c.constraints.push_back(node_dofs(node, fixed, 20 + node));
  c.p_coordinates.push_back(node_dofs(node, p, 30 + node));
  c.u_coordinates.push_back(node_dofs(node, u, 40 + node));
}

TEST(ComgenSpring, LocalFrameAtAnAngleGivesCosineSquaredTerms) {
  const double ang = 0.5, c = std::cos(ang), s = std::sin(ang), k = 1000.0, cd = 7.0;
  for (int ndir = 1; ndir <= 3; ++ndir) {
    deck::ComgenInput in = empty_model(3);
    in.control.nsprn = 1;
    add_node(in, 1, 2 * c, 2 * s, 0, {0, 0, 1, 1, 1, 1}, {1, 2, 0, 0, 0, 0});
    add_node(in, 2, 0, 0, 0, {1, 1, 1, 1, 1, 1}, {});
    add_node(in, 3, -s, c, 0, {1, 1, 1, 1, 1, 1}, {});  // NR on the +y_l side
    in.springs.push_back({1, 1, 2, 3, ndir, k, cd, false, card(50)});
    Diagnostics d;
    const ComgenResult r = build_comgen(base(0, 0, 2), in, d);
    const Mat& K = r.model.stiffness;
    const auto& e = r.spring_frames.at(0).cosines;
    EXPECT_TRUE(r.spring_frames[0].local);
    if (ndir == 1) {  // axial, from N2 to N1
      EXPECT_NEAR(e[0], c, 1e-15);
      EXPECT_NEAR(e[1], s, 1e-15);
      EXPECT_NEAR(K(0, 0), k * c * c, 1e-9);
      EXPECT_NEAR(K(0, 1), k * c * s, 1e-9);
      EXPECT_NEAR(K(1, 1), k * s * s, 1e-9);
      EXPECT_NEAR(r.model.damping(0, 1), cd * c * s, 1e-12);
    } else if (ndir == 2) {  // lateral in the plane, toward NR
      EXPECT_NEAR(e[0], -s, 1e-15);
      EXPECT_NEAR(e[1], c, 1e-15);
      EXPECT_NEAR(K(0, 0), k * s * s, 1e-9);
      EXPECT_NEAR(K(0, 1), -k * c * s, 1e-9);
      EXPECT_NEAR(K(1, 1), k * c * c, 1e-9);
    } else {  // z_l = x_l x y_l = global z, which the nodes cannot do
      EXPECT_NEAR(e[2], 1.0, 1e-15);
      EXPECT_NEAR(K.norm(), 0.0, 1e-12);
    }
  }
}

TEST(ComgenSpring, LocalFrameIsOrthonormalAndRightHanded) {
  const auto f = spring_local_frame({1, 2, 3}, {-1, 0.5, 2}, {4, -3, 1}, card(1));
  Eigen::Matrix3d a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = f[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  EXPECT_TRUE((a * a.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-14));
  EXPECT_NEAR(a.determinant(), 1.0, 1e-14);
  // NR lies on the +y_l side: (rr - r2) . y_l > 0 and has no z_l component.
  Eigen::Vector3d v(5, -3.5, -1);
  EXPECT_GT(a.row(1).dot(v), 0.0);
  EXPECT_NEAR(a.row(2).dot(v), 0.0, 1e-13);
}

TEST(ComgenRigidBody, OffsetMassesGiveMassCentreAndProductsOfInertia) {
  // Free master at the origin with all six p; two slaves carrying mass and inertia.
  deck::ComgenInput in = empty_model(3);
  in.control.nrig = 1;
  in.control.nmas = 2;
  add_node(in, 1, 0, 0, 0, {}, {1, 2, 3, 4, 5, 6});
  add_node(in, 2, 1.0, 2.0, -0.5, {}, {});
  add_node(in, 3, -3.0, 0.5, 1.5, {}, {});
  in.rigid_bodies.push_back({1, 1, 2, {2, 3}, card(50)});
  const double m2 = 10, m3 = 4;
  in.masses.push_back({2, {m2, m2, m2, 1, 2, 3}, false, card(51)});
  in.masses.push_back({3, {m3, m3, m3, 0, 0, 0}, false, card(52)});
  Diagnostics d;
  const Mat M = build_comgen(base(0, 0, 6), in, d).model.mass;
  const double mt = m2 + m3;
  const Eigen::Vector3d r2(1, 2, -0.5), r3(-3, 0.5, 1.5), rc = (m2 * r2 + m3 * r3) / mt;
  EXPECT_TRUE(M.topLeftCorner(3, 3).isApprox(mt * Eigen::Matrix3d::Identity()));
  // Coupling block: force from angular acceleration = -m_t [r_c]x.
  Eigen::Matrix3d rcx;
  rcx << 0, -rc.z(), rc.y(), rc.z(), 0, -rc.x(), -rc.y(), rc.x(), 0;
  EXPECT_TRUE(M.topRightCorner(3, 3).isApprox(-mt * rcx, 1e-13));
  // Inertia about the master: sum m (|r|^2 I - r r^T) + the nodal inertias.
  Eigen::Matrix3d J = Eigen::Vector3d(1, 2, 3).asDiagonal();
  for (auto [m, r] : {std::pair{m2, r2}, std::pair{m3, r3}})
    J += m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  EXPECT_TRUE(M.bottomRightCorner(3, 3).isApprox(J, 1e-13));
  EXPECT_NEAR(M(3, 4), -(m2 * 1 * 2 + m3 * -3 * 0.5), 1e-12);  // product of inertia -sum m x y
  EXPECT_TRUE(M.isApprox(M.transpose()));
}

TEST(ComgenRigidBody, HingedBodySituation2) {
  // Nodes 1..3 a rigid body in the x-z plane; master node 2 hinged (x, z fixed), p1 = theta-y.
  deck::ComgenInput in = empty_model(3);
  in.control.nrig = 1;
  in.control.nsprn = 2;
  in.control.nmas = 1;
  const std::array<int, 6> plane = {0, 1, 0, 1, 0, 1};
  add_node(in, 1, 0, 0, 2.0, plane, {}, {1, 0, 0, 0, 0, 0});
  add_node(in, 2, 0, 0, 0, {1, 1, 1, 1, 0, 1}, {0, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 3, 0});
  add_node(in, 3, 3.0, 0, 0, plane, {}, {0, 0, 2, 0, 0, 0});
  in.rigid_bodies.push_back({1, 2, 2, {1, 3}, card(50)});
  in.springs.push_back({1, 1, 0, 0, 1, 100.0, 1.0, false, card(51)});  // node 1 to ground in x
  in.springs.push_back({2, 0, 2, 0, 5, 30.0, 0.0, false, card(52)});   // torsion at the hinge
  in.masses.push_back({3, {5, 5, 5, 0, 0, 0}, false, card(53)});
  Diagnostics d;
  const ComponentModel m = build_comgen(base(3, 1, 0), in, d).model;
  ASSERT_EQ(m.n(), 1);
  // x1 = theta * 2, z3 = -theta * 3.
  EXPECT_DOUBLE_EQ(m.stiffness(0, 0), 100.0 * 4 + 30.0);
  EXPECT_DOUBLE_EQ(m.damping(0, 0), 4.0);
  EXPECT_DOUBLE_EQ(m.mass(0, 0), 5.0 * 9);  // the x mass at node 3 sees no motion
  EXPECT_DOUBLE_EQ(m.phi(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(m.phi(1, 0), -3.0);
  EXPECT_DOUBLE_EQ(m.phi(2, 0), 1.0);
}

TEST(ComgenFlexible, CantileverWithTwoModesSituation1) {
  // Vertical cantilever, nodes 1..3 on z, lateral dx and theta-y on two modes (p1, p2), a tip mass.
  deck::ComgenInput in = empty_model(3);
  in.control.nmod = 2;
  in.control.nmas = 1;
  const std::array<int, 6> lateral = {0, 1, 1, 1, 0, 1};
  add_node(in, 1, 0, 0, 10, lateral, {}, {1, 0, 0, 0, 2, 0});
  add_node(in, 2, 0, 0, 5, lateral, {}, {3, 0, 0, 0, 0, 0});
  add_node(in, 3, 0, 0, 0, {1, 1, 1, 1, 1, 1}, {});
  in.modal_p = {{1, 1, card(50)}, {2, 2, card(51)}};
  const double s1[3][2] = {{1.0, 0.15}, {0.34, 0.11}, {0, 0}}, s2[3][2] = {{1.0, -0.4}, {-0.7, 0.05}, {0, 0}};
  deck::FlexibleMode f1{1, 3, 2.0, 0.1, 50.0, {}, card(52)}, f2{2, 3, 3.0, 0.2, 900.0, {}, card(56)};
  for (int i = 0; i < 3; ++i) {
    f1.shapes.push_back({i + 1, {s1[i][0], 0, 0, 0, s1[i][1], 0}, card(53 + i)});
    f2.shapes.push_back({i + 1, {s2[i][0], 0, 0, 0, s2[i][1], 0}, card(57 + i)});
  }
  in.modes = {f1, f2};
  in.masses.push_back({1, {0.5, 0, 0, 0, 0.2, 0}, false, card(60)});
  Diagnostics d;
  const ComponentModel m = build_comgen(base(3, 0, 2), in, d).model;
  Eigen::Matrix2d M, K;
  // Modal masses on the diagonal plus the tip mass through the tip shapes.
  M << 2.0 + 0.5 * 1 * 1 + 0.2 * 0.15 * 0.15, 0.5 * 1 * 1 + 0.2 * 0.15 * -0.4,  //
      0.5 * 1 * 1 + 0.2 * 0.15 * -0.4, 3.0 + 0.5 + 0.2 * 0.16;
  K << 50.0, 0, 0, 900.0;
  EXPECT_TRUE(m.mass.isApprox(M, 1e-14));
  EXPECT_TRUE(m.stiffness.isApprox(K));
  EXPECT_DOUBLE_EQ(m.damping(1, 1), 0.2);
  Eigen::Matrix<double, 3, 2> phi;
  phi << 1.0, 1.0, 0.15, -0.4, 0.34, -0.7;
  EXPECT_TRUE(m.phi.isApprox(phi));
}

TEST(ComgenWheelset, OnASlaveNodeTransformsThroughLeverArm) {
  deck::ComgenInput in = empty_model(2);
  in.control.nrig = 1;
  in.control.nwl = 1;
  const std::array<int, 6> yaw = {1, 0, 1, 1, 1, 0};
  add_node(in, 1, 0, 0, 0, yaw, {0, 1, 0, 0, 0, 2});
  add_node(in, 2, 3.0, 0, 0, yaw, {});
  in.rigid_bodies.push_back({1, 1, 1, {2}, card(50)});
  in.wheelsets.push_back({2, 4.0, 0.5, 0.05, 1000.0, 20.0, false, card(51)});
  Diagnostics d;
  const ComponentModel m = build_comgen(base(0, 2, 0), in, d).model;
  const WheelsetTerms w = wheelset_terms(4.0, 0.5, 0.05, 1000.0, 20.0);
  // y_w = p1 + 3 p2, psi_w = p2.
  Eigen::Matrix2d C, K;
  C << w.c_yy, 3 * w.c_yy, 3 * w.c_yy, 9 * w.c_yy + w.c_psipsi;
  K << 0, w.k_ypsi, w.k_psiy, 3 * (w.k_ypsi + w.k_psiy);
  EXPECT_TRUE(m.damping.isApprox(C));
  EXPECT_TRUE(m.stiffness.isApprox(K));
}

TEST(ComgenWheelset, TermsClosedForm) {
  const WheelsetTerms t = wheelset_terms(5.0, 1.33333333, .025, 3.0E+06, 4.5E+02);
  EXPECT_DOUBLE_EQ(t.c_yy, 6.0E6 / 450);
  EXPECT_DOUBLE_EQ(t.c_psipsi, 6.0E6 * 6.25 / 450);
  EXPECT_DOUBLE_EQ(t.k_ypsi, -6.0E6);
  EXPECT_DOUBLE_EQ(t.k_psiy, 6.0E6 * .025 * 2.5 / 1.33333333);
}

TEST(ComgenKinematics, UnassignedFreeDofWarns) {
  // x has p1, y is free but tied to nothing: held fixed, with a warning at its p field.
  deck::ComgenInput in = empty_model(1);
  add_node(in, 1, 0, 0, 0, {0, 0, 1, 1, 1, 1}, {1, 0, 0, 0, 0, 0});
  Diagnostics d;
  const ComgenResult r = build_comgen(base(0, 0, 1), in, d);
  ASSERT_EQ(d.warning_count(), 1u);
  EXPECT_EQ(d.items()[0].loc.card, 31);
  EXPECT_EQ(d.items()[0].loc.column, 11);
  EXPECT_EQ(r.nodal_map.row(1).norm(), 0.0);
  EXPECT_EQ(r.nodal_map(0, 0), 1.0);
}

// ---- model errors: each names the card (and column) ----

struct ErrorCase {
  const char* name;
  void (*mutate)(deck::ComgenInput&, GeneratedBase&);
  int card, column;
  const char* message;  // a substring of what()
};

const ErrorCase kErrors[] = {
    {"ncon_nfree_too_small", [](deck::ComgenInput&, GeneratedBase& b) { b.ncon = 7; }, 75, 31,
     "p-coordinate 8 at node 6 theta-z exceeds NCON+NFREE = 7"},
    {"ncon_nfree_too_large", [](deck::ComgenInput&, GeneratedBase& b) { b.ncon = 9; }, 56, 1, "p-coordinate 9 is never assigned"},
    {"nu_mismatch", [](deck::ComgenInput&, GeneratedBase& b) { b.nu = 9; }, 56, 1, "u-coordinate 9 is never assigned"},
    {"p_twice", [](deck::ComgenInput& c, GeneratedBase&) { c.p_coordinates[5].dof[5] = 7; }, 75, 31,
     "p-coordinate 7 is used twice (node 6 y and node 6 theta-z)"},
    {"p_skipped", [](deck::ComgenInput& c, GeneratedBase&) { c.p_coordinates[5].dof[5] = 0; }, 56, 1,
     "p-coordinate 8 is never assigned"},
    {"u_twice", [](deck::ComgenInput& c, GeneratedBase&) { c.u_coordinates[1].dof[1] = 1; }, 89, 11,
     "u-coordinate 1 is used twice"},
    {"p_on_constrained", [](deck::ComgenInput& c, GeneratedBase&) { c.constraints[4].dof[1] = 1; }, 74, 11,
     "p-coordinate 3 is assigned to node 5 y, which is physically constrained"},
    {"u_on_constrained",
     [](deck::ComgenInput& c, GeneratedBase&) {
       c.u_coordinates[2].dof[0] = 9;
       c.u_coordinates[0].dof[1] = 0;
     },
     90, 6, "u-coordinate 9 is assigned to node 3 x, which is physically constrained"},
    {"p_on_slave", [](deck::ComgenInput& c, GeneratedBase&) { std::swap(c.p_coordinates[1].dof, c.p_coordinates[2].dof); },
     72, 11, "node 3 is a slave of rigid body 1"},
    {"node_in_two_bodies",
     [](deck::ComgenInput& c, GeneratedBase&) {
       c.control.nrig = 2;
       c.rigid_bodies.push_back({2, 5, 1, {4}, card(77)});
     },
     77, 16, "node 4 is in rigid body 1 and rigid body 2"},
    {"wheelset_constrained",
     [](deck::ComgenInput& c, GeneratedBase&) {
       c.constraints[3].dof[5] = 1;  // node 4 (a slave, no p) fixed in yaw
       c.wheelsets[1].node = 4;
     },
     78, 1, "wheelset node 4 is constrained in theta-z"},
    {"spring_node_undefined", [](deck::ComgenInput& c, GeneratedBase&) { c.springs[4].n1 = 8; }, 83, 6,
     "node 8 is not defined"},
    {"mass_node_undefined", [](deck::ComgenInput& c, GeneratedBase&) { c.masses[2].node = 7; }, 87, 1,
     "nodal mass node 7 is not defined"},
    {"slave_undefined", [](deck::ComgenInput& c, GeneratedBase&) { c.rigid_bodies[0].slaves[1] = 9; }, 76, 21,
     "slave node 9 of rigid body 1 is not defined"},
    {"node_order", [](deck::ComgenInput& c, GeneratedBase&) { std::swap(c.constraints[2], c.constraints[3]); }, 67, 1,
     "nodal constraint card for node 4 where node 3 was expected"},
    {"geometry_order", [](deck::ComgenInput& c, GeneratedBase&) { std::swap(c.geometry[2], c.geometry[3]); }, 60, 1,
     "node 3 follows node 4"},
    {"colinear_reference",
     [](deck::ComgenInput& c, GeneratedBase&) {
       c.springs[2].n1 = 2;  // frame centre, front and rear frame points all lie on x
       c.springs[2].n2 = 3;
       c.springs[2].nr = 4;
     },
     81, 16, "nodes N1, N2 and NR are co-linear"},
    {"ndir_out_of_range", [](deck::ComgenInput& c, GeneratedBase&) { c.springs[1].ndir = 7; }, 80, 21,
     "NDIR must be 1 to 6"},
};

TEST(ComgenErrors, EachNamesItsCard) {
  for (const auto& e : kErrors) {
    SCOPED_TRACE(e.name);
    deck::ComgenInput cards = testing::sp1_truck_cards();
    GeneratedBase b = testing::sp1_truck_base();
    e.mutate(cards, b);
    Diagnostics d;
    try {
      build_comgen(b, cards, d);
      ADD_FAILURE() << "no error";
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(e.message), std::string::npos) << err.what();
      EXPECT_EQ(err.loc().card, e.card) << err.what();
      EXPECT_EQ(err.loc().column, e.column) << err.what();
    }
  }
}

TEST(ComgenErrors, SlaveAlsoOnFlexibleBody) {
  deck::ComgenInput in = testing::sp1_car_cards();
  in.control.nrig = 1;
  in.rigid_bodies.push_back({1, 1, 1, {2}, card(60)});
  Diagnostics d;
  try {
    build_comgen(testing::sp1_car_base(), in, d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("node 2 is a slave of rigid body 1 and cannot also be on flexible mode 1"),
              std::string::npos)
        << err.what();
    EXPECT_EQ(err.loc().card, 28);  // mode 1's shape card for node 2
  }
}

// ---- through namelist COMPO / UPDATE ----

class GroupBuilder {
 public:
  explicit GroupBuilder(const std::string& group) : g_(group, SourceLoc{"sp1.dat", 3, 2}) {}
  GroupBuilder& set(const std::string& name, double v, long i = 1, long j = 1) {
    const deck::VarSpec* spec = deck::find_variable(g_.group(), name);
    EXPECT_NE(spec, nullptr) << name;
    auto& arr = g_.array(*spec);
    SourceLoc loc{"sp1.dat", 3 + card_++ / 3, 7};
    if (arr.elements.empty()) arr.first = loc;
    arr.elements[{i, j}] = deck::Element{v, loc};
    return *this;
  }
  const deck::GroupValues& get() const { return g_; }

 private:
  deck::GroupValues g_;
  int card_ = 0;
};

GroupBuilder sp1_car_compo() {
  GroupBuilder g("COMPO");
  g.set("COMNAM", 1.0).set("NU", 7).set("NCON", 4).set("NFREE", 0).set("IGEN", 1);
  g.set("AMASS", 1082.25, 1, 3).set("AMASS", 1082.25, 3, 1).set("AMASS", 541.13, 2, 4).set("AMASS", 541.13, 4, 2);
  return g;
}

TEST(ComgenCompo, CouplingTermsFromCompoAreKept) {
  Diagnostics d;
  const ComponentModel viaCompo = build_comgen(sp1_car_compo().get(), testing::sp1_car_cards(), nullptr, d).model;
  const ComponentModel direct = build_comgen(testing::sp1_car_base(), testing::sp1_car_cards(), d).model;
  EXPECT_DOUBLE_EQ(viaCompo.name, 1.0);
  EXPECT_EQ(viaCompo.nu, 7);
  EXPECT_TRUE(viaCompo.mass.isApprox(direct.mass));
  EXPECT_DOUBLE_EQ(viaCompo.mass(2, 0), 1082.25);
  EXPECT_DOUBLE_EQ(viaCompo.mass(2, 2), 850.0);
  EXPECT_TRUE(viaCompo.updates.empty());
}

TEST(ComgenCompo, UpdateReplacesACompoTermBeforeTheElementsAreAdded) {
  GroupBuilder up("UPDATE");
  up.set("AMASS", 1100.0, 1, 3);
  Diagnostics d;
  const ComponentModel m = build_comgen(sp1_car_compo().get(), testing::sp1_car_cards(), &up.get(), d).model;
  ASSERT_EQ(m.updates.size(), 1u);
  EXPECT_EQ(m.updates[0].matrix, 'M');
  EXPECT_EQ(m.updates[0].row, 1);
  EXPECT_EQ(m.updates[0].col, 3);
  EXPECT_DOUBLE_EQ(m.updates[0].old_value, 1082.25);
  EXPECT_DOUBLE_EQ(m.mass(0, 2), 1100.0);
  EXPECT_DOUBLE_EQ(m.mass(2, 0), 1082.25);
}

TEST(ComgenCompo, CompoTermBeyondTheOrderIsAnError) {
  GroupBuilder g = sp1_car_compo();
  g.set("STIFF", 1.0, 5, 1);
  Diagnostics d;
  try {
    build_comgen(g.get(), testing::sp1_car_cards(), nullptr, d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "STIFF(5,1) is beyond NCON+NFREE = 4");
    EXPECT_EQ(e.loc().card, 6);
  }
}

TEST(ComgenCompo, NuMismatchPointsAtNu) {
  GroupBuilder g("COMPO");
  g.set("COMNAM", 1.0).set("NCON", 4).set("NFREE", 0).set("NU", 6);
  Diagnostics d;
  try {
    build_comgen(g.get(), testing::sp1_car_cards(), nullptr, d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("u-coordinate 7 at node 5 theta-z exceeds NU = 6"), std::string::npos)
        << e.what();
  }
}

TEST(TrainCompo, ReadsSizesFromCompo) {
  GroupBuilder g("COMPO");
  g.set("COMNAM", 2.0).set("NU", 8).set("NCON", 2).set("NFREE", 6).set("IGEN", 2);
  Diagnostics d;
  const ComponentModel m = build_train(g.get(), testing::sp1_train_truck(), d);
  EXPECT_EQ(m.ncon, 2);
  EXPECT_EQ(m.nfree, 6);
  EXPECT_DOUBLE_EQ(m.damping(0, 0), 1.55E3);
}

}  // namespace
}  // namespace dynalist::model
