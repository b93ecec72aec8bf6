// COMGEN / TRAIN pages of the listing, reconstructed from the damaged Appendix C (manual lines
// ~1780-2090): headings and phrases as printed there, numbers in fixed Fortran-like formats.
#include "dynalist/report/comgen_listing.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#include "dynalist/model/component.hpp"
#include "dynalist/report/fortran_format.hpp"

namespace dynalist::report {
namespace {

const char* const kDofHeads = "    X    Y    Z  R-X  R-Y  R-Z";
const char* const kUpdate = "   UPDATE";

std::string count_line(const char* what, long n) { return " THE NUMBER OF " + std::string(what) + " = " + std::to_string(n); }

std::string dof_ints(const std::array<int, 6>& v) {
  std::string s;
  for (int x : v) s += fmt_i(x, 5);
  return s;
}

std::string number_list(const std::vector<int>& v, std::size_t from, std::size_t count) {
  std::string s;
  for (std::size_t i = from; i < from + count && i < v.size(); ++i) s += fmt_i(v[i], 5);
  return s;
}

void banner(Listing& out, const char* title, double name) {
  out.blank();
  out.line(" DYNALIST II " + std::string(title) + "  COMPONENT " + model::component_name(name));
  out.blank();
}

void size_lines(Listing& out, const model::ComponentModel& m) {
  // Appendix C's order: the dynamic counts before the physical one.
  out.line(count_line("CONSTRAINED DYNAMIC DOF (NCON)", m.ncon));
  out.line(count_line("UNCONSTRAINED DYNAMIC DOF (NFREE)", m.nfree));
  out.line(count_line("PHYSICAL RESPONSE COORDINATES (NU)", m.nu));
}

void node_tables(Listing& out, const deck::ComgenInput& c) {
  out.blank();
  out.line(" NODE" + pad_right("           NODAL GEOMETRY", 45) + "PHYSICAL CONSTRAINTS");
  out.line("     " + pad_left("X", 15) + pad_left("Y", 15) + pad_left("Z", 15) + kDofHeads);
  for (std::size_t i = 0; i < c.geometry.size(); ++i) {
    const auto& g = c.geometry[i];
    std::string row = fmt_i(g.node, 5);
    for (double v : {g.x, g.y, g.z}) row += zero_as_dot0(v, 15, fmt_f(v, 15, 5));
    if (i < c.constraints.size()) row += dof_ints(c.constraints[i].dof);
    out.line(row);
  }
  out.blank();
  out.line(" COMPONENT P-COORDINATE SYSTEM     DYNAMIC DEGREES OF FREEDOM");
  out.line(" NODE" + std::string(kDofHeads));
  for (const auto& p : c.p_coordinates) out.line(fmt_i(p.node, 5) + dof_ints(p.dof));
}

void coordinate_summary(Listing& out, const model::ComponentModel& m) {
  out.blank();
  out.line(" THERE ARE " + std::to_string(m.n()) + " P-COORDINATES");
  if (m.ncon > 0)
    out.line(" P-COORDINATES 1 THROUGH " + std::to_string(m.ncon) +
             " ARE CONSTRAINED IN THE COMPONENT EIGENVALUE SOLUTION");
  else
    out.line(" THERE ARE NO CONSTRAINED P-COORDINATES");
  if (m.nfree > 0)
    out.line(" P-COORDINATES " + std::to_string(m.ncon + 1) + " THROUGH " + std::to_string(m.n()) + " ARE FREE");
  else
    out.line(" THERE ARE NO FREE P-COORDINATES");
}

void modal_coordinates(Listing& out, const deck::ComgenInput& c) {
  if (c.modal_p.empty()) return;
  std::vector<int> modes, ps;
  for (const auto& mp : c.modal_p) {
    modes.push_back(mp.mode);
    ps.push_back(mp.p);
  }
  out.blank();
  out.line(" FLEXIBLE BODY (MODAL) DEGREES OF FREEDOM");
  for (std::size_t from = 0; from < modes.size(); from += 10) {
    out.line(" MODE        " + number_list(modes, from, 10));
    out.line(" P-COORDINATE" + number_list(ps, from, 10));
  }
}

void flexible_modes(Listing& out, const deck::ComgenInput& c) {
  if (c.modes.empty()) return;
  out.blank();
  out.line(" FLEXIBLE BODY MODES");
  for (const auto& m : c.modes) {
    out.blank();
    auto trim = [](const std::string& s) { return s.substr(s.find_first_not_of(' ')); };
    out.line(" MODE " + std::to_string(m.mode) + " HAS MASS = " + trim(comgen_number(m.mass, 15)) +
             " DAMPING = " + trim(comgen_number(m.damping, 15)) + " AND STIFFNESS = " +
             trim(comgen_number(m.stiffness, 15)));
    out.blank();
    out.line(" ITS MODE SHAPE HAS THE FORM");
    out.line(" NODE" + pad_left("X", 13) + pad_left("Y", 13) + pad_left("Z", 13) + pad_left("R-X", 13) +
             pad_left("R-Y", 13) + pad_left("R-Z", 13));
    for (const auto& s : m.shapes) {
      std::string row = fmt_i(s.node, 5);
      for (double v : s.value) row += comgen_number(v, 13, 6);
      out.line(row);
    }
  }
}

void rigid_bodies(Listing& out, const deck::ComgenInput& c) {
  if (c.rigid_bodies.empty()) return;
  out.blank();
  out.line(" RIGID BODY ELEMENTS");
  out.line(" BODY  MASTER NODE  SLAVE NODES");
  for (const auto& rb : c.rigid_bodies) {
    std::string head = fmt_i(rb.body, 5) + fmt_i(rb.master, 13) + "  ";
    for (std::size_t from = 0; from == 0 || from < rb.slaves.size(); from += 10) {
      out.line(head + number_list(rb.slaves, from, 10));
      head = std::string(20, ' ');
    }
  }
}

std::string wheelset_values(const deck::WheelsetElement& w) {
  return comgen_number(w.gauge, 15) + comgen_number(w.radius, 15) + comgen_number(w.cone_angle, 15) +
         comgen_number(w.creep, 15) + comgen_number(w.velocity, 15) + (w.update ? kUpdate : "");
}
const std::string kWheelsetHeads = pad_left("GAUGE", 15) + pad_left("RADIUS", 15) + pad_left("CONE ANGLE", 15) +
                                   pad_left("CREEP", 15) + pad_left("VELOCITY", 15);
const char* const kTrainDirection =
    " THE TRAIN IS ASSUMED TO MOVE IN THE PLUS X DIRECTION. THE WHEELSET MOVES LATERALLY IN THE Y"
    " DIRECTION AND ROTATES ABOUT THE Z DIRECTION.";

void wheelsets(Listing& out, const deck::ComgenInput& c) {
  if (c.wheelsets.empty()) return;
  out.blank();
  out.line(" LATERAL WHEELSET ELEMENTS");
  out.line(" WHEELSET NODE" + kWheelsetHeads);
  for (std::size_t i = 0; i < c.wheelsets.size(); ++i)
    out.line(fmt_i(static_cast<long>(i + 1), 9) + fmt_i(c.wheelsets[i].node, 5) + wheelset_values(c.wheelsets[i]));
  out.blank();
  out.line(kTrainDirection);
}

std::string direction(const deck::SpringDamper& s, const model::SpringFrame* f) {
  static const char* const global[6] = {"GLOBAL X", "GLOBAL Y", "GLOBAL Z", "GLOBAL R-X", "GLOBAL R-Y", "GLOBAL R-Z"};
  if (s.nr == 0 || !f) return s.ndir >= 1 && s.ndir <= 6 ? std::string("   ") + global[s.ndir - 1] : "";
  std::string cos = s.ndir <= 3 ? "   " : " R ";  // R: rotation about the axis with these cosines
  for (double v : f->cosines) cos += fmt_f(v, 11, 6);
  return cos;
}

void springs(Listing& out, const deck::ComgenInput& c, const std::vector<model::SpringFrame>& frames) {
  if (c.springs.empty()) return;
  out.blank();
  out.line(" SPRING AND DAMPER ELEMENTS");
  out.line(" ELEMENT  FIRST   SECOND  REFERENCE" + pad_left("STIFFNESS", 15) + pad_left("DAMPING", 15) +
           "   ELEMENT DIRECTION COSINES");
  out.line("           NODE    NODE     NODE" + std::string(33, ' ') + pad_left("X", 11) + pad_left("Y", 11) +
           pad_left("Z", 11));
  for (std::size_t i = 0; i < c.springs.size(); ++i) {
    const auto& s = c.springs[i];
    const model::SpringFrame* f = i < frames.size() ? &frames[i] : nullptr;
    out.line(fmt_i(s.element, 8) + fmt_i(s.n1, 7) + fmt_i(s.n2, 8) + fmt_i(s.nr, 9) + " " +
             comgen_number(s.stiffness, 15) + comgen_number(s.damping, 15) + direction(s, f) + (s.update ? kUpdate : ""));
  }
}

void masses(Listing& out, const deck::ComgenInput& c) {
  if (c.masses.empty()) return;
  out.blank();
  out.line(" NODAL MASSES AND MASS MOMENTS OF INERTIA");
  out.line(" NODE" + pad_left("M-X", 15) + pad_left("M-Y", 15) + pad_left("M-Z", 15) + pad_left("I-XX", 15) +
           pad_left("I-YY", 15) + pad_left("I-ZZ", 15));
  for (const auto& m : c.masses) {
    std::string row = fmt_i(m.node, 5);
    for (double v : m.value) row += comgen_number(v, 15);
    out.line(row + (m.update ? kUpdate : ""));
  }
}

void u_table(Listing& out, const deck::ComgenInput& c, const model::ComponentModel& m) {
  out.blank();
  out.line(" COMPONENT U-COORDINATE SYSTEM     PHYSICAL RESPONSE COORDINATES");
  out.line(" NODE" + std::string(kDofHeads));
  for (const auto& u : c.u_coordinates) out.line(fmt_i(u.node, 5) + dof_ints(u.dof));
  out.blank();
  out.line(" THERE ARE " + std::to_string(m.nu) + " U-COORDINATES");
}

}  // namespace

std::string comgen_number(double value, int w, int sig) {
  // Decide F or E on the value rounded to `sig` digits, so 9.9999999 prints as 10.00000.
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", sig - 1, std::fabs(value));
  const double r = std::strtod(buf, nullptr);
  std::string printed = fmt_1pe(value, w, sig - 1);
  if (r >= 0.1 && r < std::pow(10.0, sig)) {
    const int before = std::max(0, static_cast<int>(std::floor(std::log10(r))) + 1);
    printed = fmt_f(value, w, sig - before);
  }
  return zero_as_dot0(value, static_cast<std::size_t>(w), std::move(printed));
}

void print_comgen(Listing& out, const deck::ComgenInput& cards, const model::ComgenResult& result,
                  const PrintFlags& flags) {
  if (flags.imatx == 1) return;
  const model::ComponentModel& m = result.model;
  banner(out, "COMPONENT MATRIX GENERATOR FOR RAIL VEHICLES", m.name);
  size_lines(out, m);
  const auto& k = cards.control;
  out.line(count_line("NODES", k.nnod));
  out.line(count_line("FLEXIBLE BODY MODES", k.nmod));
  out.line(count_line("RIGID BODY ELEMENTS", k.nrig));
  out.line(count_line("LATERAL WHEELSET ELEMENTS", k.nwl));
  out.line(count_line("SPRING-DAMPER ELEMENTS", k.nsprn));
  out.line(count_line("NODAL MASSES", k.nmas));
  node_tables(out, cards);
  modal_coordinates(out, cards);
  coordinate_summary(out, m);
  flexible_modes(out, cards);
  rigid_bodies(out, cards);
  wheelsets(out, cards);
  springs(out, cards, result.spring_frames);
  masses(out, cards);
  u_table(out, cards, m);
}

void print_train(Listing& out, const deck::TrainInput& in, const model::ComponentModel& m, const PrintFlags& flags) {
  if (flags.imatx == 1) return;
  banner(out, "TRUCK AND CAR MATRIX GENERATOR (TRAIN) FOR RAIL VEHICLES", m.name);
  out.line(in.car ? " THE LATERAL CAR MODEL (IGEN=3) HAS 14 DEGREES OF FREEDOM"
                  : " THE LATERAL TRUCK MODEL (IGEN=2) HAS 8 DEGREES OF FREEDOM");
  size_lines(out, m);
  out.blank();
  auto par = [&out](const char* what, const deck::TrainParameter& p) {
    out.line(" " + pad_right(what, 30) + " = " + comgen_number(p.value, 15) + (p.update ? kUpdate : ""));
  };
  if (in.car && in.car_wheel_base) par("CAR WHEEL BASE", *in.car_wheel_base);
  par("TRUCK WHEEL BASE", in.truck_wheel_base);
  if (in.car && in.car_mass) par("CAR MASS", *in.car_mass);
  if (in.car && in.car_inertia) par("CAR YAW INERTIA", *in.car_inertia);
  par("TRUCK MASS", in.truck_mass);
  par("TRUCK YAW INERTIA", in.truck_inertia);
  par("WHEELSET MASS", in.wheelset_mass);
  par("WHEELSET YAW INERTIA", in.wheelset_inertia);
  par("TRUCK LATERAL STIFFNESS", in.truck_lateral_stiffness);
  par("TRUCK YAW STIFFNESS", in.truck_yaw_stiffness);
  par("TRUCK LATERAL DAMPING", in.truck_lateral_damping);
  par("TRUCK YAW DAMPING", in.truck_yaw_damping);
  par("WHEELSET LATERAL STIFFNESS", in.wheelset_lateral_stiffness);
  par("WHEELSET YAW STIFFNESS", in.wheelset_yaw_stiffness);
  par("WHEELSET LATERAL DAMPING", in.wheelset_lateral_damping);
  par("WHEELSET YAW DAMPING", in.wheelset_yaw_damping);
  out.blank();
  out.line(" WHEELSET PARAMETERS");
  out.line(std::string(1, ' ') + kWheelsetHeads.substr(1));
  out.line(wheelset_values(in.wheelset));
  out.blank();
  out.line(kTrainDirection);
  out.blank();
  out.line(" THERE ARE " + std::to_string(m.n()) + " P-COORDINATES AND " + std::to_string(m.nu) +
           " U-COORDINATES (PHI IS THE IDENTITY)");
}

}  // namespace dynalist::report
