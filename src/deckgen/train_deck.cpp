// The N-car train deck (see train_deck.hpp for the layout and the coordinate numbering).
#include "dynalist/deckgen/train_deck.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "namelist_cards.hpp"

namespace dynalist::deckgen {
namespace {

// Per car block (truck, car, truck, coupler): sizes of Sample Problem 1's components.
constexpr int kTruckU = 8, kCarU = 7, kCarP = 4, kCouplerU = 2;
constexpr int kBlockU = 2 * kTruckU + kCarU + kCouplerU;  // 25
constexpr int kBlockP = 2 * kTruckU + kCarP + kCouplerU;  // 22 (truck p = truck u, coupler p = u)
// Offsets inside a block (1-based u).
constexpr int kCarFirstU = kTruckU + 1;                   // car u1 = block u9
constexpr int kRearTruckFirstU = kTruckU + kCarU + 1;     // rear truck u1 = block u16
constexpr int kCouplerFirstU = 2 * kTruckU + kCarU + 1;   // block u24
// SP1's wheelset force coordinates (LAXLE 4, 8, 19, 23) and their distances from the car's first axle.
constexpr std::array<int, 4> kAxleU = {4, 8, 19, 23};
constexpr std::array<double, 4> kAxleDistance = {0, 8, 83, 91};
// SP1's LOOK: car centre (car u2), rear end (car u3), rear truck frame (rear truck u5).
constexpr std::array<int, 3> kLookU = {10, 11, 20};
// SP1's wheelset force card values after the coordinate: gauge, radius, cone, creep, velocity.
constexpr const char* kWheelsetValues = "       5.01.33333333      .025   3.0E+06   4.5E+02";

void validate(const TrainDeckOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("train deck: " + what); };
  if (o.cars < 1) fail("cars must be at least 1, not " + std::to_string(o.cars));
  if (o.cars > 10000) fail("cars must be at most 10000, not " + std::to_string(o.cars));
  if (!std::isfinite(o.coupler_stiffness) || o.coupler_stiffness < 0) fail("coupler stiffness must be finite and >= 0");
  if (!std::isfinite(o.coupler_damping) || o.coupler_damping < 0) fail("coupler damping must be finite and >= 0");
  if (!std::isfinite(o.car_length) || o.car_length < kAxleDistance.back())
    fail("car length must be at least 91 ft (the car's axle spread)");
  if (o.nfreq < 1) fail("NFREQ must be at least 1, not " + std::to_string(o.nfreq));
  if (!std::isfinite(o.omin) || !std::isfinite(o.omax) || !(o.omin > 0) || !(o.omax > o.omin))
    fail("frequencies need 0 < OMIN < OMAX");
  if (o.look_per_car < 1 || o.look_per_car > static_cast<int>(kLookU.size()))
    fail("LOOK per car must be 1, 2 or 3, not " + std::to_string(o.look_per_car));
  if (o.max_look < 1) fail("the NLOOK cap must be at least 1");
}

std::string integer(int v) { return std::to_string(v); }

std::vector<int> look_coordinates(const TrainDeckOptions& o) {
  std::vector<int> look;
  for (int car = 0; car < o.cars && static_cast<int>(look.size()) < o.max_look; ++car)
    for (int k = 0; k < o.look_per_car && static_cast<int>(look.size()) < o.max_look; ++k)
      look.push_back(car * kBlockU + kLookU[static_cast<std::size_t>(k)]);
  return look;
}

std::string coupler_component(const TrainDeckOptions& o) {
  const std::string k = fortran_real(o.coupler_stiffness), mk = fortran_real(-o.coupler_stiffness);
  const std::string c = fortran_real(o.coupler_damping), mc = fortran_real(-o.coupler_damping);
  NamelistCards compo("COMPO");
  compo.scalar("COMNAM", "3.00");
  compo.scalar("IGEN", "0");
  compo.scalar("NU", "2");
  compo.scalar("NCON", "2");
  compo.scalar("NFREE", "0");
  compo.item("PHI(1,1)=1.,PHI(2,2)=1.,");
  // Column by column: the 2x2 [k -k; -k k] spring and [c -c; -c c] damper.
  compo.item("STIFF(1,1)=" + k + "," + mk + ",");
  compo.item("STIFF(1,2)=" + mk + "," + k + ",");
  compo.item("DAMP(1,1)=" + c + "," + mc + ",");
  compo.item("DAMP(1,2)=" + mc + "," + c + ",");
  return " $START NTYPE=1,NEWTAP=1,$END\n" + compo.text();
}

std::string synthesis(const TrainDeckOptions& o) {
  const TrainSizes s = train_sizes(o);
  std::vector<std::string> names, kdep;
  NamelistCards g_cards("SYN");
  for (int car = 0; car < o.cars; ++car) {
    for (const char* n : {"2.", "1.", "2."}) names.emplace_back(n);
    if (car + 1 < o.cars) names.emplace_back("3.");
  }
  g_cards.scalar("NCOMP", integer(s.components));
  g_cards.list("PRENAM", names);
  g_cards.scalar("NROWG", integer(s.nrowg));
  int row = 0;
  std::vector<std::string> g_items;
  auto tie = [&](int dependent_u, int car_u) {  // G row: u(dependent) - u(car) = 0
    ++row;
    g_items.push_back("G(" + integer(row) + "," + integer(dependent_u) + ")=1.,");
    g_items.push_back("G(" + integer(row) + "," + integer(car_u) + ")=-1.,");
  };
  for (int car = 0; car < o.cars; ++car) {
    const int bu = car * kBlockU, bp = car * kBlockP;
    const int car_u = bu + kCarFirstU - 1;  // car u_k = car_u + k
    // Trucks: attachment y/psi (truck u1, u2 = p1, p2) = car u4, u5 (front) and u6, u7 (rear).
    kdep.push_back(integer(bp + 1));
    kdep.push_back(integer(bp + 2));
    kdep.push_back(integer(bp + kTruckU + kCarP + 1));
    kdep.push_back(integer(bp + kTruckU + kCarP + 2));
    tie(bu + 1, car_u + 4);
    tie(bu + 2, car_u + 5);
    tie(bu + kRearTruckFirstU, car_u + 6);
    tie(bu + kRearTruckFirstU + 1, car_u + 7);
    if (car + 1 < o.cars) {  // coupler: its u1 = this car's rear end u3, its u2 = next car's front end u1
      kdep.push_back(integer(bp + 2 * kTruckU + kCarP + 1));
      kdep.push_back(integer(bp + 2 * kTruckU + kCarP + 2));
      tie(bu + kCouplerFirstU, car_u + 3);
      tie(bu + kCouplerFirstU + 1, car_u + kBlockU + 1);
    }
  }
  g_cards.list("KDEP", kdep);
  // Two G rows (four terms) a card, each row's terms side by side.
  for (std::size_t i = 0; i < g_items.size(); ++i) {
    if (i % 4 == 0) g_cards.new_card();
    g_cards.item(g_items[i]);
  }
  std::string start = " $START NTYPE=3,";
  if (!o.vectors) start += "INOVEC=1,";
  if (!o.g_matrix) start += "IMATX=1,";
  return start + "$END\n" + g_cards.text();
}

std::string response(const TrainDeckOptions& o) {
  const TrainSizes s = train_sizes(o);
  const std::vector<int> look = look_coordinates(o);
  std::vector<std::string> laxle, look_text, nplot;
  for (int car = 0; car < o.cars; ++car)
    for (int u : kAxleU) laxle.push_back(integer(car * kBlockU + u));
  for (int u : look) look_text.push_back(integer(u));
  NamelistCards shake("SHAKE");
  shake.scalar("NAXLE", integer(s.naxle));
  shake.scalar("NWHEEL", integer(s.naxle));
  shake.scalar("NLOOK", integer(static_cast<int>(look.size())));
  shake.list("LAXLE", laxle);
  shake.list("LOOK", look_text);
  if (o.plots) shake.list("NPLOT", std::vector<std::string>(look.size(), "1"));
  shake.scalar("OMIN", fortran_real(o.omin));
  shake.scalar("OMAX", fortran_real(o.omax));
  shake.scalar("NFREQ", integer(o.nfreq));
  if (o.periodic) {  // SP1's periodic input: a 0.02 ft triangular bump every 0.2 s
    shake.scalar("NFOUR", "25");
    shake.scalar("PERIOD", ".2");
    shake.scalar("NTIME", "3");
    shake.list("WAVE", {"0.", ".02", "0."});
    shake.list("TIME", {"0.", ".1", ".2"});
  }
  std::string out = o.plots ? " $START NTYPE=4,IPLOT=1,SIZE=10.,$END\n" : " $START NTYPE=4,$END\n";
  out += shake.text();
  // Wheelset force cards (I5,6F10.0): coordinate, SP1's wheelset, distance from the first axle.
  for (int car = 0; car < o.cars; ++car)
    for (std::size_t a = 0; a < kAxleU.size(); ++a)
      out += right(integer(car * kBlockU + kAxleU[a]), 5) + kWheelsetValues +
             right(fortran_real(o.car_length * car + kAxleDistance[a]), 10) + "\n";
  return out;
}

}  // namespace

TrainSizes train_sizes(const TrainDeckOptions& options) {
  validate(options);
  const int n = options.cars, couplers = n - 1;
  TrainSizes s;
  s.components = 3 * n + couplers;
  s.nuncot = (2 * kTruckU + kCarU) * n + kCouplerU * couplers;
  s.nctots = (2 * kTruckU + kCarP) * n + kCouplerU * couplers;
  s.nrowg = 4 * n + 2 * couplers;
  s.nindep = s.nctots - s.nrowg;
  s.naxle = static_cast<int>(kAxleU.size()) * n;
  return s;
}

std::string train_deck(const TrainDeckOptions& options) {
  validate(options);
  std::string out = options.cars == 1 ? " 4-DOF FLEXIBLE CAR COUPLED WITH TWO TRUCKS\n"
                                      : " TRAIN OF " + integer(options.cars) +
                                            " 4-DOF FLEXIBLE CARS, TWO TRUCKS EACH, LATERAL COUPLERS\n";
  out += " $START NTYPE=1,$END\n";
  out += sample1_car_cards();
  out += " $START NTYPE=1,NEWTAP=1,$END\n";
  out += sample1_truck_cards();
  if (options.cars > 1) out += coupler_component(options);
  out += synthesis(options);
  out += response(options);
  out += " $START NTYPE=5,$END\n";
  return out;
}

}  // namespace dynalist::deckgen
