// TRAIN's 14-DOF car (IGEN=3) against the same car built from parts and synthesised:
// a rigid car body (IGEN=0, y and yaw, u = attachment points at +/- half the car wheel base)
// and two TRAIN trucks (IGEN=2) joined by G/KDEP. Same physics, two routes, same eigenvalues.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <fstream>

#include "run_support.hpp"

namespace dynalist::testing {
namespace {

std::string f15(const std::string& v) { return std::string(15 - v.size(), ' ') + v; }

// (5X,5F10.0): gauge, radius, cone angle, creep, velocity in columns 6-15, 16-25, ...
const char* kWheelset = "            5.01.33333333      .025   3.0E+06   4.5E+02";

std::string truck_cards() {
  std::string s;
  for (const char* v : {"8.", "250.", "2800.", "60.", "290.", "1.75E+04", "5.E6", "1550.", "0.", "5.E5", "3.E7", "0.", "0."})
    s += f15(v) + "\n";
  return s + kWheelset + "\n";
}

std::vector<std::complex<double>> eigenvalues(const nlohmann::json& c) {
  std::vector<std::complex<double>> out;
  for (const auto& e : c["eigenvalues"]) out.emplace_back(e[0].get<double>(), e[1].get<double>());
  return out;
}

TEST(TrainCar, EqualsRigidCarPlusTwoTrucksSynthesised) {
  TempFolder work("traincar");
  std::string car = " TRAIN CAR\n $START NTYPE=1,$END\n $COMPO COMNAM=3.00,IGEN=3,NU=14,NCON=0,NFREE=14,$END\n";
  car += f15("83.") + "\n" + f15("8.") + "\n" + f15("1700.") + "\n" + f15("1.4167E6") + "\n";
  {
    std::string t = truck_cards();
    car += t.substr(t.find('\n') + 1);  // the truck cards without their wheel base (given above)
  }
  car += " $START NTYPE=5,$END\n";
  std::string parts = " RIGID CAR AND TWO TRAIN TRUCKS\n $START NTYPE=1,$END\n";
  parts += " $COMPO COMNAM=1.00,IGEN=0,NU=4,NCON=2,NFREE=0,\n AMASS(1,1)=1700.,AMASS(2,2)=1.4167E6,\n";
  parts += " PHI(1,1)=1.,0.,1.,0.,PHI(1,2)=41.5,1.,-41.5,1.,$END\n";
  parts += " $START NTYPE=1,NEWTAP=1,$END\n $COMPO COMNAM=2.00,IGEN=2,NU=8,NCON=8,NFREE=0,$END\n" + truck_cards();
  parts += " $START NTYPE=3,$END\n $SYN NCOMP=3,PRENAM(1)=1.,2.,2.,NROWG=4,KDEP(1)=3,4,11,12,\n";
  parts += " G(1,5)=1.,G(1,1)=-1.,G(2,6)=1.,G(2,2)=-1.,\n G(3,13)=1.,G(3,3)=-1.,G(4,14)=1.,G(4,4)=-1.,$END\n";
  parts += " $START NTYPE=5,$END\n";
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(work.path() / name) << text;
    return (work.path() / name).string();
  };
  std::string car_deck = write("car.dat", car), parts_deck = write("parts.dat", parts);
  std::filesystem::create_directories(work.path() / "t1");
  std::filesystem::create_directories(work.path() / "t2");
  DeckRun a = run_deck(car_deck, work.path() / "t1", work.path());
  ASSERT_EQ(a.status, 0) << a.output;
  DeckRun b = run_deck(parts_deck, work.path() / "t2", work.path());
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_TRUE(a.json["diagnostics"].empty()) << a.json["diagnostics"].dump();
  EXPECT_TRUE(b.json["diagnostics"].empty()) << b.json["diagnostics"].dump();
  auto ea = eigenvalues(a.json["cases"][0]), eb = eigenvalues(b.json["cases"][2]);
  ASSERT_EQ(ea.size(), 28u);
  ASSERT_EQ(eb.size(), 28u);
  double scale = 0;
  for (auto v : ea) scale = std::max(scale, std::abs(v));
  // Compared as sets: the front and rear wheelset modes have magnitudes equal to ~1e-12, so
  // their order within the printed list is decided by rounding.
  for (std::size_t k = 0; k < ea.size(); ++k) {
    double best = 1e300;
    for (auto v : eb) best = std::min(best, std::abs(ea[k] - v));
    EXPECT_LT(best, 1e-9 * scale) << "eigenvalue " << k + 1 << ": " << ea[k];
  }
}

}  // namespace
}  // namespace dynalist::testing
