// The COMGEN / TRAIN listing pages for Sample Problem 1 (Appendix C phrases and formats).
#include "dynalist/report/comgen_listing.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "dynalist/model/comgen.hpp"
#include "unit/model/comgen_sp1.hpp"

namespace dynalist::report {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
bool has_line(const std::vector<std::string>& v, const std::string& l) {
  for (const auto& x : v)
    if (x == l) return true;
  return false;
}
// The first line starting with `prefix`.
std::string line_starting(const std::vector<std::string>& v, const std::string& prefix) {
  for (const auto& x : v)
    if (x.rfind(prefix, 0) == 0) return x;
  return "";
}

// The first line starting with `prefix` after the line `heading`.
std::string line_after(const std::vector<std::string>& v, const std::string& heading, const std::string& prefix) {
  std::size_t i = 0;
  while (i < v.size() && v[i] != heading) ++i;
  for (; i < v.size(); ++i)
    if (v[i].rfind(prefix, 0) == 0) return v[i];
  return "";
}

std::string print(const deck::ComgenInput& cards, const model::GeneratedBase& base, PrintFlags flags = {}) {
  Diagnostics d;
  const model::ComgenResult r = model::build_comgen(base, cards, d);
  std::ostringstream os;
  Listing out(os);
  print_comgen(out, cards, r, flags);
  return os.str();
}

TEST(ComgenNumber, FormatsAsAppendixC) {
  EXPECT_EQ(comgen_number(0.0, 10), "        .0");
  EXPECT_EQ(comgen_number(1700.0, 10), "  1700.000");
  EXPECT_EQ(comgen_number(17500.0, 10), "  17500.00");
  EXPECT_EQ(comgen_number(450.0, 10), "  450.0000");
  EXPECT_EQ(comgen_number(0.025, 14), "  2.500000E-02");
  EXPECT_EQ(comgen_number(3E7, 14), "  3.000000E+07");
  EXPECT_EQ(comgen_number(-0.031416, 13, 6), " -3.14160E-02");
  EXPECT_EQ(comgen_number(1.0, 13, 6), "      1.00000");
  EXPECT_EQ(comgen_number(9.99999999, 10), "  10.00000");  // rounding carries a digit
}

TEST(ComgenListing, Sp1TruckPage) {
  const auto v = lines_of(print(testing::sp1_truck_cards(), testing::sp1_truck_base()));
  EXPECT_EQ(v.at(1), " DYNALIST II COMPONENT MATRIX GENERATOR FOR RAIL VEHICLES  COMPONENT 2.00");
  for (const char* l : {" THE NUMBER OF NODES = 6", " THE NUMBER OF FLEXIBLE BODY MODES = 0",
                        " THE NUMBER OF RIGID BODY ELEMENTS = 1", " THE NUMBER OF LATERAL WHEELSET ELEMENTS = 2",
                        " THE NUMBER OF SPRING-DAMPER ELEMENTS = 6", " THE NUMBER OF NODAL MASSES = 3",
                        " THERE ARE 8 P-COORDINATES",
                        " P-COORDINATES 1 THROUGH 8 ARE CONSTRAINED IN THE COMPONENT EIGENVALUE SOLUTION",
                        " THERE ARE NO FREE P-COORDINATES", " THERE ARE 8 U-COORDINATES", " RIGID BODY ELEMENTS",
                        "    1            2      3    4"})
    EXPECT_TRUE(has_line(v, l)) << l;
  EXPECT_TRUE(has_line(v, " THE TRAIN IS ASSUMED TO MOVE IN THE PLUS X DIRECTION. THE WHEELSET MOVES LATERALLY IN"
                          " THE Y DIRECTION AND ROTATES ABOUT THE Z DIRECTION."));
  // Node 3 geometry and constraints; node 6's p-coordinates.
  EXPECT_TRUE(has_line(v, "    3        4.00000             .0        2.00000    1    0    1    1    1    0"));
  EXPECT_TRUE(has_line(v, "    6    0    7    0    0    0    8"));
  // Wheelset 1 at node 5 and the first two spring-dampers.
  EXPECT_EQ(line_starting(v, "        1    5"),
            "        1    5       5.000000       1.333333   2.500000E-02       3000000.       450.0000");
  EXPECT_EQ(line_starting(v, "       1      1       2        0"),
            "       1      1       2        0        17500.00       1550.000   GLOBAL Y");
  EXPECT_EQ(line_starting(v, "       4      3       5        0"),
            "       4      3       5        0    3.000000E+07             .0   GLOBAL R-Z");
  EXPECT_EQ(line_after(v, " NODAL MASSES AND MASS MOMENTS OF INERTIA", "    2 "),
            "    2             .0       250.0000             .0             .0             .0       2800.000");
}

TEST(ComgenListing, Sp1CarModesAndShapes) {
  const auto v = lines_of(print(testing::sp1_car_cards(), testing::sp1_car_base()));
  EXPECT_TRUE(has_line(v, " FLEXIBLE BODY (MODAL) DEGREES OF FREEDOM"));
  EXPECT_TRUE(has_line(v, " MODE            1    2    3    4"));
  EXPECT_TRUE(has_line(v, " P-COORDINATE    1    2    3    4"));
  EXPECT_TRUE(has_line(v, " MODE 1 HAS MASS = 1700.000 DAMPING = .0 AND STIFFNESS = .0"));
  EXPECT_TRUE(has_line(v, " MODE 2 HAS MASS = 566.6667 DAMPING = .0 AND STIFFNESS = .0"));
  EXPECT_TRUE(has_line(v, " MODE 3 HAS MASS = 850.0000 DAMPING = 232.4500 AND STIFFNESS = 158916.6"));
  EXPECT_TRUE(has_line(v, " P-COORDINATES 1 THROUGH 4 ARE CONSTRAINED IN THE COMPONENT EIGENVALUE SOLUTION"));
  EXPECT_TRUE(has_line(v, " THERE ARE 7 U-COORDINATES"));
  // Mode 2 at node 1: y = 0, theta-z = .02.
  EXPECT_TRUE(has_line(v, "    1           .0           .0           .0           .0           .0  2.00000E-02"));
  EXPECT_TRUE(line_starting(v, " RIGID BODY").empty());  // sections with no elements are left out
  EXPECT_TRUE(line_starting(v, " SPRING AND DAMPER").empty());
}

TEST(ComgenListing, FreeCoordinatesUpdatesAndLocalCosines) {
  deck::ComgenInput c = testing::sp1_truck_cards();
  model::GeneratedBase b = testing::sp1_truck_base();
  b.ncon = 2;
  b.nfree = 6;
  c.springs[2].update = true;
  c.masses[1].update = true;
  c.springs[0].nr = 3;  // N1 (0,0,3), N2 (0,0,2), NR (4,0,2): x_l = +z, y_l = +x, z_l = +y
  c.springs[0].ndir = 3;
  const auto v = lines_of(print(c, b));
  EXPECT_TRUE(has_line(v, " P-COORDINATES 1 THROUGH 2 ARE CONSTRAINED IN THE COMPONENT EIGENVALUE SOLUTION"));
  EXPECT_TRUE(has_line(v, " P-COORDINATES 3 THROUGH 8 ARE FREE"));
  const std::string s3 = line_starting(v, "       3      3       5");
  EXPECT_EQ(s3.substr(s3.size() - 6), "UPDATE");
  const std::string m5 = line_after(v, " NODAL MASSES AND MASS MOMENTS OF INERTIA", "    5 ");
  EXPECT_EQ(m5.substr(m5.size() - 6), "UPDATE");
  EXPECT_EQ(line_starting(v, "       1      1       2        3"),
            "       1      1       2        3        17500.00       1550.000      0.000000   1.000000   0.000000");
}

TEST(ComgenListing, ImatxSuppressesEverything) {
  PrintFlags f;
  f.imatx = 1;
  EXPECT_EQ(print(testing::sp1_truck_cards(), testing::sp1_truck_base(), f), "");
}

TEST(TrainListing, ParametersWithUpdateMarks) {
  deck::TrainInput t = testing::sp1_train_truck();
  t.truck_yaw_stiffness.update = true;
  Diagnostics d;
  model::GeneratedBase b = testing::sp1_truck_base();
  const model::ComponentModel m = model::build_train(b, t, d);
  std::ostringstream os;
  Listing out(os);
  print_train(out, t, m, PrintFlags{});
  const auto v = lines_of(os.str());
  EXPECT_TRUE(has_line(v, " THE LATERAL TRUCK MODEL (IGEN=2) HAS 8 DEGREES OF FREEDOM"));
  EXPECT_TRUE(has_line(v, " TRUCK WHEEL BASE               =        8.000000"));
  EXPECT_TRUE(has_line(v, " TRUCK YAW STIFFNESS            =        5000000.   UPDATE"));
  EXPECT_TRUE(has_line(v, " TRUCK LATERAL DAMPING          =        1550.000"));
  EXPECT_TRUE(line_starting(v, " CAR").empty());
  EXPECT_TRUE(has_line(v, "       5.000000       1.333333   2.500000E-02       3000000.       450.0000"));
}

TEST(TrainListing, CarParametersComeFirst) {
  deck::TrainInput t = testing::sp1_train_truck();
  t.car = true;
  t.car_wheel_base = deck::TrainParameter{83.0, true, testing::card(4)};
  t.car_mass = deck::TrainParameter{1700.0, false, testing::card(6)};
  t.car_inertia = deck::TrainParameter{9.5E5, false, testing::card(7)};
  model::GeneratedBase b = testing::sp1_truck_base();
  b.nu = b.ncon = 14;
  Diagnostics d;
  std::ostringstream os;
  Listing out(os);
  print_train(out, t, model::build_train(b, t, d), PrintFlags{});
  const auto v = lines_of(os.str());
  EXPECT_TRUE(has_line(v, " THE LATERAL CAR MODEL (IGEN=3) HAS 14 DEGREES OF FREEDOM"));
  EXPECT_TRUE(has_line(v, " CAR WHEEL BASE                 =        83.00000   UPDATE"));
  EXPECT_TRUE(has_line(v, " CAR YAW INERTIA                =        950000.0"));
  EXPECT_TRUE(has_line(v, " THERE ARE 14 P-COORDINATES AND 14 U-COORDINATES (PHI IS THE IDENTITY)"));
  PrintFlags quiet;
  quiet.imatx = 1;
  std::ostringstream none;
  Listing silent(none);
  print_train(silent, t, model::build_train(b, t, d), quiet);
  EXPECT_EQ(none.str(), "");
}

}  // namespace
}  // namespace dynalist::report
