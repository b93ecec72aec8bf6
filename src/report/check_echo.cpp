// The --check echo (see check_echo.hpp).
#include "dynalist/report/check_echo.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace dynalist::report {

namespace {

using deck::GroupValues;

std::string num(double v) { return check_number(v, false); }
std::string inum(long v) { return std::to_string(v); }

void group_lines(const GroupValues& g, std::ostream& out) {
  // In the order of the variable table (Section 3.2), not alphabetically.
  for (const deck::VarSpec& spec : deck::variable_table()) {
    if (spec.group != g.group()) continue;
    const std::string name(spec.name);
    const auto found = g.arrays().find(name);
    if (found == g.arrays().end() || !found->second.spec) continue;
    const deck::ArrayValue& arr = found->second;
    const bool integer = arr.spec->type == deck::VarType::integer;
    const std::size_t ndims = arr.spec->dims.size();
    // Column-major order, as the elements sit in the Fortran array.
    std::vector<std::pair<std::pair<long, long>, const deck::Element*>> els;
    for (const auto& [ij, e] : arr.elements) els.push_back({ij, &e});
    std::sort(els.begin(), els.end(), [](const auto& a, const auto& b) {
      return a.first.second != b.first.second ? a.first.second < b.first.second : a.first.first < b.first.first;
    });
    for (const auto& [ij, e] : els) {
      std::string lhs = name;
      if (ndims == 1) lhs += "(" + std::to_string(ij.first) + ")";
      if (ndims == 2) lhs += "(" + std::to_string(ij.first) + "," + std::to_string(ij.second) + ")";
      out << g.group() << ' ' << lhs << " = " << check_number(e->value, integer) << "   [card " << e->loc.card
          << "]\n";
    }
  }
}

void card_line(std::ostream& out, const std::string& group, const std::string& kind, const SourceLoc& loc,
               const std::string& fields) {
  std::string label = kind;
  if (label.size() < 14) label.resize(14, ' ');
  out << group << ' ' << label << " card " << loc.card << ": " << fields << "\n";
}

std::string dofs(const deck::NodeDofs& d, const char* prefix) {
  static const char* axes[] = {"x", "y", "z", "thx", "thy", "thz"};
  std::string s = "N=" + inum(d.node);
  for (std::size_t k = 0; k < 6; ++k) s += std::string(" ") + prefix + axes[k] + "=" + inum(d.dof[k]);
  return s;
}

std::string six(const std::array<double, 6>& v, const char* const names[6]) {
  std::string s;
  for (std::size_t k = 0; k < 6; ++k) s += std::string(" ") + names[k] + "=" + num(v[k]);
  return s;
}

std::string wheelset(const deck::WheelsetElement& w) {
  return "gauge=" + num(w.gauge) + " radius=" + num(w.radius) + " cone=" + num(w.cone_angle) +
         " creep=" + num(w.creep) + " velocity=" + num(w.velocity) + " update=" + (w.update ? "1" : "0");
}

void comgen_lines(const deck::ComgenInput& g, std::ostream& out) {
  const std::string G = "COMGEN";
  const auto& c = g.control;
  card_line(out, G, "control", c.loc,
            "NNOD=" + inum(c.nnod) + " NMOD=" + inum(c.nmod) + " NRIG=" + inum(c.nrig) + " NWL=" + inum(c.nwl) +
                " NSPRN=" + inum(c.nsprn) + " NMAS=" + inum(c.nmas));
  for (const auto& n : g.geometry)
    card_line(out, G, "geometry", n.loc,
              "N=" + inum(n.node) + " x=" + num(n.x) + " y=" + num(n.y) + " z=" + num(n.z));
  for (const auto& d : g.constraints) card_line(out, G, "constraint", d.loc, dofs(d, "c-"));
  for (const auto& d : g.p_coordinates) card_line(out, G, "p-coordinate", d.loc, dofs(d, "p-"));
  for (const auto& m : g.modal_p)
    card_line(out, G, "modal-p", m.loc, "M=" + inum(m.mode) + " p=" + inum(m.p));
  static const char* shape_names[6] = {"dx", "dy", "dz", "thx", "thy", "thz"};
  for (const auto& m : g.modes) {
    card_line(out, G, "mode", m.loc,
              "M=" + inum(m.mode) + " NENOD=" + inum(m.nenod) + " mass=" + num(m.mass) + " damping=" +
                  num(m.damping) + " stiffness=" + num(m.stiffness));
    for (const auto& s : m.shapes) card_line(out, G, "mode-shape", s.loc, "N=" + inum(s.node) + six(s.value, shape_names));
  }
  for (const auto& r : g.rigid_bodies) {
    std::string s = "body=" + inum(r.body) + " master=" + inum(r.master) + " NENOD=" + inum(r.nenod) + " slaves=";
    for (std::size_t k = 0; k < r.slaves.size(); ++k) s += (k ? "," : "") + inum(r.slaves[k]);
    card_line(out, G, "rigid-body", r.loc, s);
  }
  for (const auto& w : g.wheelsets) card_line(out, G, "wheelset", w.loc, "N=" + inum(w.node) + " " + wheelset(w));
  for (const auto& s : g.springs)
    card_line(out, G, "spring-damper", s.loc,
              "element=" + inum(s.element) + " N1=" + inum(s.n1) + " N2=" + inum(s.n2) + " NR=" + inum(s.nr) +
                  " NDIR=" + inum(s.ndir) + " SP=" + num(s.stiffness) + " DA=" + num(s.damping) +
                  " update=" + (s.update ? "1" : "0"));
  static const char* mass_names[6] = {"Mx", "My", "Mz", "Ixx", "Iyy", "Izz"};
  for (const auto& m : g.masses)
    card_line(out, G, "nodal-mass", m.loc,
              "N=" + inum(m.node) + six(m.value, mass_names) + " update=" + (m.update ? "1" : "0"));
  for (const auto& d : g.u_coordinates) card_line(out, G, "u-coordinate", d.loc, dofs(d, "u-"));
}

void train_lines(const deck::TrainInput& t, std::ostream& out) {
  auto p = [&](const char* name, const deck::TrainParameter& v) {
    card_line(out, "TRAIN", name, v.loc, "value=" + num(v.value) + " update=" + (v.update ? "1" : "0"));
  };
  if (t.car_wheel_base) p("car-wheel-base", *t.car_wheel_base);
  p("truck-wheel-base", t.truck_wheel_base);
  if (t.car_mass) p("car-mass", *t.car_mass);
  if (t.car_inertia) p("car-inertia", *t.car_inertia);
  p("truck-mass", t.truck_mass);
  p("truck-yaw-inertia", t.truck_inertia);
  p("wheelset-mass", t.wheelset_mass);
  p("wheelset-yaw-inertia", t.wheelset_inertia);
  p("truck-lateral-stiffness", t.truck_lateral_stiffness);
  p("truck-yaw-stiffness", t.truck_yaw_stiffness);
  p("truck-lateral-damping", t.truck_lateral_damping);
  p("truck-yaw-damping", t.truck_yaw_damping);
  p("wheelset-lateral-stiffness", t.wheelset_lateral_stiffness);
  p("wheelset-yaw-stiffness", t.wheelset_yaw_stiffness);
  p("wheelset-lateral-damping", t.wheelset_lateral_damping);
  p("wheelset-yaw-damping", t.wheelset_yaw_damping);
  card_line(out, "TRAIN", "wheelset", t.wheelset.loc, wheelset(t.wheelset));
}

}  // namespace

std::string check_number(double value, bool integer) {
  if (value == 0.0) value = 0.0;  // never print -0
  if (integer) return std::to_string(static_cast<long long>(std::trunc(value)));
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

void print_check(const deck::Deck& d, std::ostream& out) {
  out << "TITLE " << d.title << "\n";
  int number = 0;
  for (const deck::Case& c : d.cases) {
    out << "CASE " << ++number << " NTYPE=" << c.ntype << "   [card " << c.loc.card << "]\n";
    group_lines(c.start_given, out);
    if (c.group) group_lines(*c.group, out);
    if (c.update) group_lines(*c.update, out);
    if (c.comgen) comgen_lines(*c.comgen, out);
    if (c.train) train_lines(*c.train, out);
    for (const auto& w : c.wheelsets)
      card_line(out, "SHAKE", "wheelset", w.loc,
                "u=" + inum(w.u) + " gauge=" + num(w.gauge) + " radius=" + num(w.radius) + " cone=" +
                    num(w.cone_angle) + " creep=" + num(w.creep) + " velocity=" + num(w.velocity) +
                    " distance=" + num(w.distance) + (w.lag_only ? " lag-only" : ""));
  }
  if (!d.ended) out << "END OF DECK WITHOUT NTYPE=5\n";
}

}  // namespace dynalist::report
