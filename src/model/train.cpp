// TRAIN (IGEN=2 truck, IGEN=3 car): the preprogrammed lateral models of Section 3.5, assembled
// directly in p-coordinates (ordering in docs/train-models.md). PHI = identity.
#include <string>

#include "dynalist/model/comgen.hpp"

namespace dynalist::model {
namespace {

constexpr int kTruckDof = 8;
constexpr int kCarDof = 14;

using Row = Eigen::RowVectorXd;

Row unit(Eigen::Index n, Eigen::Index i) {
  Row e = Row::Zero(n);
  e(i) = 1.0;
  return e;
}

// A spring-damper acting on the relative motion g p.
void add_element(Mat& damp, Mat& stiff, const Row& g, double k, double c) {
  stiff += k * g.transpose() * g;
  damp += c * g.transpose() * g;
}

// One truck whose coordinates start at p index o (front wheelset y, yaw; frame y, yaw; rear
// wheelset y, yaw), hung from an attachment point moving as attach_y p (lateral) and
// attach_psi p (yaw).
void add_truck(const deck::TrainInput& in, const WheelsetTerms& w, const Row& attach_y, const Row& attach_psi,
               Eigen::Index o, Mat& mass, Mat& damp, Mat& stiff) {
  const Eigen::Index n = mass.rows();
  const double a = 0.5 * in.truck_wheel_base.value;
  const Eigen::Index front_y = o, front_psi = o + 1, frame_y = o + 2, frame_psi = o + 3, rear_y = o + 4,
                     rear_psi = o + 5;
  // Secondary suspension: attachment point to frame centre.
  add_element(damp, stiff, attach_y - unit(n, frame_y), in.truck_lateral_stiffness.value, in.truck_lateral_damping.value);
  add_element(damp, stiff, attach_psi - unit(n, frame_psi), in.truck_yaw_stiffness.value, in.truck_yaw_damping.value);
  // Primary suspension: frame at +/- a to each wheelset.
  const double sides[2] = {a, -a};
  const Eigen::Index wy[2] = {front_y, rear_y}, wpsi[2] = {front_psi, rear_psi};
  for (int s = 0; s < 2; ++s) {
    add_element(damp, stiff, unit(n, frame_y) + sides[s] * unit(n, frame_psi) - unit(n, wy[s]),
                in.wheelset_lateral_stiffness.value, in.wheelset_lateral_damping.value);
    add_element(damp, stiff, unit(n, frame_psi) - unit(n, wpsi[s]), in.wheelset_yaw_stiffness.value,
                in.wheelset_yaw_damping.value);
    // Creep forces at the wheelset (docs/theory.md).
    damp(wy[s], wy[s]) += w.c_yy;
    damp(wpsi[s], wpsi[s]) += w.c_psipsi;
    stiff(wy[s], wpsi[s]) += w.k_ypsi;
    stiff(wpsi[s], wy[s]) += w.k_psiy;
    mass(wy[s], wy[s]) += in.wheelset_mass.value;
    mass(wpsi[s], wpsi[s]) += in.wheelset_inertia.value;
  }
  mass(frame_y, frame_y) += in.truck_mass.value;
  mass(frame_psi, frame_psi) += in.truck_inertia.value;
}

Mat start_matrix(const Mat& given, int n) { return given.size() == 0 ? Mat::Zero(n, n) : given; }

const deck::TrainParameter& car_parameter(const std::optional<deck::TrainParameter>& p, const char* what,
                                          const SourceLoc& loc) {
  if (!p) throw InputError(loc, std::string("IGEN=3 needs the ") + what + " card");
  return *p;
}

}  // namespace

ComponentModel build_train(const GeneratedBase& base, const deck::TrainInput& in, Diagnostics& /*diags*/) {
  const int n = in.car ? kCarDof : kTruckDof;
  const char* model = in.car ? "the IGEN=3 car model" : "the IGEN=2 truck model";
  const SourceLoc n_loc = base.n_loc.card ? base.n_loc : base.loc;
  const SourceLoc nu_loc = base.nu_loc.card ? base.nu_loc : base.loc;
  if (base.ncon < 0 || base.nfree < 0 || base.ncon + base.nfree != n)
    throw InputError(n_loc, std::string(model) + " has " + std::to_string(n) + " p-coordinates but NCON+NFREE = " +
                                std::to_string(base.ncon + base.nfree));
  if (base.nu != n)
    throw InputError(nu_loc, std::string(model) + " has " + std::to_string(n) + " u-coordinates (PHI = identity) but NU = " +
                                 std::to_string(base.nu));
  for (const Mat* m : {&base.mass, &base.damping, &base.stiffness})
    if (m->size() != 0 && (m->rows() != n || m->cols() != n))
      throw InputError(base.loc, "COMPO matrices must be " + std::to_string(n) + " x " + std::to_string(n) + " for " + model);
  const auto& w = in.wheelset;
  if (w.velocity == 0.0) throw InputError(SourceLoc{w.loc.deck, w.loc.card, 46}, "wheelset velocity must not be zero");
  if (w.radius == 0.0) throw InputError(SourceLoc{w.loc.deck, w.loc.card, 16}, "wheelset radius must not be zero");
  const WheelsetTerms creep = wheelset_terms(w.gauge, w.radius, w.cone_angle, w.creep, w.velocity);

  ComponentModel cm;
  cm.name = base.name;
  cm.nu = base.nu;
  cm.ncon = base.ncon;
  cm.nfree = base.nfree;
  cm.mass = start_matrix(base.mass, n);
  cm.damping = start_matrix(base.damping, n);
  cm.stiffness = start_matrix(base.stiffness, n);
  cm.phi = Mat::Identity(n, n);
  if (!in.car) {
    add_truck(in, creep, unit(n, 0), unit(n, 1), 2, cm.mass, cm.damping, cm.stiffness);
    return cm;
  }
  const double b = 0.5 * car_parameter(in.car_wheel_base, "car wheel base", base.loc).value;
  cm.mass(0, 0) += car_parameter(in.car_mass, "car mass", base.loc).value;
  cm.mass(1, 1) += car_parameter(in.car_inertia, "car inertia", base.loc).value;
  // Trucks hang from the rigid car at x = +b (front, p3..p8) and x = -b (rear, p9..p14).
  add_truck(in, creep, unit(n, 0) + b * unit(n, 1), unit(n, 1), 2, cm.mass, cm.damping, cm.stiffness);
  add_truck(in, creep, unit(n, 0) - b * unit(n, 1), unit(n, 1), 8, cm.mass, cm.damping, cm.stiffness);
  return cm;
}

}  // namespace dynalist::model
