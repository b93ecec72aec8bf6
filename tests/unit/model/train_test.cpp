// TRAIN (IGEN=2/3) against COMGEN's Sample Problem 1 truck, a hand-assembled car, and the
// rigid-body null vectors of the suspension.
#include <gtest/gtest.h>

#include <string>

#include "dynalist/model/builders.hpp"
#include "dynalist/model/comgen.hpp"
#include "unit/model/comgen_sp1.hpp"

namespace dynalist::model {
namespace {

using testing::card;

GeneratedBase train_base(int n) {
  GeneratedBase b;
  b.name = 4.0;
  b.nu = n;
  b.ncon = n;
  b.loc = card(3);
  return b;
}

deck::TrainInput sp1_car() {
  deck::TrainInput t = testing::sp1_train_truck();
  t.car = true;
  t.car_wheel_base = deck::TrainParameter{83.0, false, card(40)};
  t.car_mass = deck::TrainParameter{1700.0, false, card(41)};
  t.car_inertia = deck::TrainParameter{9.5E5, false, card(42)};
  return t;
}

TEST(TrainTruck, EqualsTheComgenTruckOfSampleProblem1) {
  Diagnostics d;
  const ComponentModel t = build_train(train_base(8), testing::sp1_train_truck(), d);
  const ComponentModel c = build_comgen(testing::sp1_truck_base(), testing::sp1_truck_cards(), d).model;
  EXPECT_TRUE(t.mass.isApprox(c.mass, 1e-14)) << t.mass << "\n\n" << c.mass;
  EXPECT_TRUE(t.damping.isApprox(c.damping, 1e-14)) << t.damping << "\n\n" << c.damping;
  EXPECT_TRUE(t.stiffness.isApprox(c.stiffness, 1e-14)) << t.stiffness << "\n\n" << c.stiffness;
  EXPECT_TRUE(t.phi.isApprox(Mat::Identity(8, 8)));
  EXPECT_EQ(t.nu, 8);
}

// Car by hand: p_truck = A p_car, the attachment point riding on the car at x = +/- b.
Mat truck_in_car(double b, bool front) {
  Mat a = Mat::Zero(8, 14);
  a(0, 0) = 1.0;
  a(0, 1) = front ? b : -b;
  a(1, 1) = 1.0;
  a.block(2, front ? 2 : 8, 6, 6).setIdentity();
  return a;
}

TEST(TrainCar, EqualsTwoTrucksWithTheAttachmentEliminatedByHand) {
  Diagnostics d;
  const deck::TrainInput in = sp1_car();
  const ComponentModel truck = build_train(train_base(8), testing::sp1_train_truck(), d);
  const ComponentModel car = build_train(train_base(14), in, d);
  const double b = 83.0 / 2;
  const Mat af = truck_in_car(b, true), ar = truck_in_car(b, false);
  Mat m = af.transpose() * truck.mass * af + ar.transpose() * truck.mass * ar;
  m(0, 0) += 1700.0;
  m(1, 1) += 9.5E5;
  const Mat c = af.transpose() * truck.damping * af + ar.transpose() * truck.damping * ar;
  const Mat k = af.transpose() * truck.stiffness * af + ar.transpose() * truck.stiffness * ar;
  EXPECT_TRUE(car.mass.isApprox(m, 1e-14));
  EXPECT_TRUE(car.damping.isApprox(c, 1e-14));
  EXPECT_TRUE(car.stiffness.isApprox(k, 1e-14));
  EXPECT_TRUE(car.phi.isApprox(Mat::Identity(14, 14)));
  // Spot values: car lateral stiffness is the two secondary springs; yaw adds them at b.
  EXPECT_DOUBLE_EQ(car.stiffness(0, 0), 2 * 1.75E4);
  EXPECT_DOUBLE_EQ(car.stiffness(1, 1), 2 * 5E6 + 2 * 1.75E4 * b * b);
  EXPECT_DOUBLE_EQ(car.damping(0, 4), -1.55E3);   // car y against front frame y
  EXPECT_DOUBLE_EQ(car.damping(1, 10), 1.55E3 * b);  // car yaw against rear frame y
}

// Without creep the suspension resists no rigid motion: lateral shift and yaw about the origin.
TEST(TrainCar, RigidMotionsAreInTheNullSpaceWithoutCreep) {
  deck::TrainInput in = sp1_car();
  in.wheelset.creep = 0.0;
  Diagnostics d;
  const ComponentModel car = build_train(train_base(14), in, d);
  const double a = 4.0, b = 41.5;
  Vec shift = Vec::Zero(14), yaw = Vec::Zero(14);
  for (int i = 0; i < 14; i += 2) shift(i) = 1.0;
  yaw(1) = 1.0;
  const double x[6] = {b + a, b, b - a, -b + a, -b, -b - a};  // wheelset, frame, wheelset per truck
  for (int i = 0; i < 6; ++i) {
    yaw(2 + 2 * i) = x[i];
    yaw(3 + 2 * i) = 1.0;
  }
  EXPECT_LT((car.stiffness * shift).norm(), 1e-9 * car.stiffness.norm());
  EXPECT_LT((car.stiffness * yaw).norm(), 1e-9 * car.stiffness.norm() * yaw.norm());
  EXPECT_LT((car.damping * yaw).norm(), 1e-9 * car.damping.norm() * yaw.norm());
  // With creep the lateral shift is resisted only through the yaw rows (k_psiy).
  const ComponentModel creeping = build_train(train_base(14), sp1_car(), d);
  const Vec f = creeping.stiffness * shift;
  EXPECT_NEAR(f(3), 281250.0, 1e-3);
  EXPECT_NEAR(f(2), 0.0, 1e-6);
}

TEST(TrainErrors, SizesMustMatchTheModel) {
  Diagnostics d;
  GeneratedBase b = train_base(8);
  b.ncon = 6;
  b.nfree = 0;
  b.n_loc = card(3);
  b.n_loc.column = 30;
  try {
    build_train(b, testing::sp1_train_truck(), d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "the IGEN=2 truck model has 8 p-coordinates but NCON+NFREE = 6");
    EXPECT_EQ(e.loc().column, 30);
  }
  GeneratedBase c = train_base(14);
  c.nu = 8;
  EXPECT_THROW(build_train(c, sp1_car(), d), InputError);
  deck::TrainInput missing = sp1_car();
  missing.car_inertia.reset();
  EXPECT_THROW(build_train(train_base(14), missing, d), InputError);
  deck::TrainInput still = testing::sp1_train_truck();
  still.wheelset.velocity = 0.0;
  try {
    build_train(train_base(8), still, d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().card, still.wheelset.loc.card);
    EXPECT_EQ(e.loc().column, 46);
  }
}

}  // namespace
}  // namespace dynalist::model
